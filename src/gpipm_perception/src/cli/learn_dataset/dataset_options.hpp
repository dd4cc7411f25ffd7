#pragma once
// The options of `gpipm learn dataset` (lib/gpipm_perception/gpipm-learn-dataset) and its usage text.
#include <string>
#include <vector>

#include "capture_source.hpp"

namespace gpipm::perception::dataset {

extern const char* const kUsage;

struct Options {
  std::vector<std::string> inputs;
  std::string output, codebook, params, label, labels_file, group = "capture", picture_dir;
  bool interactive = false, largest = false, skip_bad = false;
  CaptureOptions capture;
};

// Throws gpipm::command_line::UsageError naming the option for anything missing, unknown or malformed.
Options parse_options(const std::vector<std::string>& args);

}  // namespace gpipm::perception::dataset
