#pragma once

#include "gpipm_learning/gp_classifier.hpp"

#include <string>

namespace gpipm::learning {

// Version written by save_model and the only one load_model accepts.
constexpr int kModelFormatVersion = 1;

// Writes a self-describing text file: the magic line "gpipm_learning gp_classifier", "format_version 1",
// the kernel, theta, jitter, class names, standardiser, and every training example with its label and
// latent mode. Doubles are written with 17 significant digits, so loading reproduces predictions exactly.
// Throws FileFormatError if the file cannot be written or a class name contains a line break.
void save_model(const GpClassifier& model, const std::string& path);

// Reads a file written by save_model. Throws FileFormatError naming the file, line and problem for a
// missing file, another format or version, a truncated file or an unreadable value.
GpClassifier load_model(const std::string& path);

}  // namespace gpipm::learning
