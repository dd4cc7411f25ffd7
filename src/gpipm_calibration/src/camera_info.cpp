#include "gpipm_calibration/camera_info.hpp"

#include "gpipm_calibration/calibration_error.hpp"

namespace gpipm::calibration {

std::string to_string(DistortionModel model) {
  return model == DistortionModel::plumb_bob ? "plumb_bob" : "rational_polynomial";
}

DistortionModel parse_distortion_model(const std::string& name) {
  if (name == "plumb_bob") return DistortionModel::plumb_bob;
  if (name == "rational_polynomial" || name == "rational") return DistortionModel::rational_polynomial;
  throw CalibrationError("unknown distortion model '" + name + "' (expected plumb_bob or rational_polynomial)");
}

int coefficient_count(DistortionModel model) { return model == DistortionModel::plumb_bob ? 5 : 8; }

void CameraInfo::set_monocular_projection() {
  projection_matrix = cv::Matx34d::zeros();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) projection_matrix(r, c) = camera_matrix(r, c);
}

}  // namespace gpipm::calibration
