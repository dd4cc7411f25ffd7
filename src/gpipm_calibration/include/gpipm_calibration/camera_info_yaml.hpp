#pragma once
// Read and write CameraInfo as the ROS camera_info YAML file (camera_calibration_parsers layout).
#include <string>

#include "gpipm_calibration/camera_info.hpp"

namespace gpipm::calibration {

CameraInfo read_camera_info_yaml(const std::string& path);  // throws CalibrationError naming the file and key
CameraInfo parse_camera_info_yaml(const std::string& text, const std::string& source = "<string>");
std::string camera_info_to_yaml(const CameraInfo& info);
void write_camera_info_yaml(const std::string& path, const CameraInfo& info);

}  // namespace gpipm::calibration
