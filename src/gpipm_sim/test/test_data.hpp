#pragma once
// Where the simulator tests find the shared data (GPIPM_DATA, else the workspace's ../shared/data) and put
// scratch files.
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace gpipm::sim::test {

inline std::string data_dir() {
  const char* d = std::getenv("GPIPM_DATA");
  return d && *d ? d : GPIPM_SIM_DEFAULT_DATA;
}

inline std::string ycb_dir() { return (std::filesystem::path(data_dir()) / "models" / "ycb").string(); }
inline bool have_ycb() { return std::filesystem::exists(std::filesystem::path(ycb_dir()) / "categories.csv"); }

inline std::filesystem::path temp_path(const std::string& name) {
  return std::filesystem::temp_directory_path() / ("gpipm_sim_test_" + std::to_string(::getpid()) + "_" + name);
}

}  // namespace gpipm::sim::test
