#pragma once
// Where the calibration tests find the shared data (GPIPM_DATA, else the workspace's ../shared/data) and put
// scratch files.
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "gpipm_calibration/calibration_error.hpp"

namespace gpipm::calibration::test {

inline std::filesystem::path data_dir() {
  const char* d = std::getenv("GPIPM_DATA");
  return d && *d ? d : GPIPM_CALIBRATION_DEFAULT_DATA;
}

inline std::filesystem::path stereo_dir() { return data_dir() / "calib" / "stereo_chessboard"; }
inline std::filesystem::path eye_in_hand_dir() { return data_dir() / "calib" / "handeye" / "visp" / "data-eye-in-hand"; }
inline std::filesystem::path eye_to_hand_dir() { return data_dir() / "calib" / "handeye" / "visp" / "data-eye-to-hand"; }

// The 13 pairs of OpenCV's stereo_calib sample (there is no pair 10).
inline std::vector<std::string> stereo_images(const std::string& side) {
  std::vector<std::string> paths;
  for (int i : {1, 2, 3, 4, 5, 6, 7, 8, 9, 11, 12, 13, 14}) {
    char name[32];
    std::snprintf(name, sizeof name, "%s%02d.jpg", side.c_str(), i);
    paths.push_back((stereo_dir() / name).string());
  }
  return paths;
}

// The message of the CalibrationError f throws, or "" when it throws none.
inline std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const CalibrationError& e) {
    return e.what();
  }
  return "";
}

inline std::filesystem::path temp_path(const std::string& name) {
  return std::filesystem::temp_directory_path() / ("gpipm_calibration_test_" + std::to_string(::getpid()) + "_" + name);
}

}  // namespace gpipm::calibration::test

#define GPIPM_REQUIRE_DATA(dir)                                                                              \
  if (!std::filesystem::is_directory(dir))                                                                   \
  GTEST_SKIP() << "calibration data not found at " << (dir).string()                                         \
               << " (set GPIPM_DATA to the shared data folder)"
