#pragma once
// Where the perception tests find the shared data (GPIPM_DATA, default ../shared/data) and put scratch files.
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace gpipm::perception::test {

inline std::string data_dir() {
  const char* d = std::getenv("GPIPM_DATA");
  return d && *d ? d : "../shared/data";
}

inline std::filesystem::path data_file(const std::string& name) { return std::filesystem::path(data_dir()) / name; }

// A file name under the temporary directory that no other test process uses.
inline std::filesystem::path temp_path(const std::string& name) {
  return std::filesystem::temp_directory_path() / ("gpipm_test_" + std::to_string(::getpid()) + "_" + name);
}

}  // namespace gpipm::perception::test
