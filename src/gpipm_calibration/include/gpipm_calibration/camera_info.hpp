#pragma once
// Intrinsics of one camera in the layout of ROS's sensor_msgs/CameraInfo and its YAML file (camera_info).
#include <opencv2/core.hpp>

#include <string>

namespace gpipm::calibration {

enum class DistortionModel { plumb_bob, rational_polynomial };  // 5 coefficients (k1 k2 p1 p2 k3) or 8

std::string to_string(DistortionModel model);
DistortionModel parse_distortion_model(const std::string& name);  // "plumb_bob" or "rational_polynomial"
int coefficient_count(DistortionModel model);

struct CameraInfo {
  int image_width = 0;
  int image_height = 0;
  std::string camera_name = "camera";
  cv::Matx33d camera_matrix = cv::Matx33d::eye();  // K
  DistortionModel distortion_model = DistortionModel::plumb_bob;
  cv::Mat distortion_coefficients = cv::Mat::zeros(1, 5, CV_64F);  // 1 x coefficient_count, CV_64F
  cv::Matx33d rectification_matrix = cv::Matx33d::eye();            // R
  cv::Matx34d projection_matrix = cv::Matx34d::zeros();             // P

  cv::Size image_size() const { return {image_width, image_height}; }
  // P = [K | 0] as ROS writes it for a monocular camera.
  void set_monocular_projection();
};

}  // namespace gpipm::calibration
