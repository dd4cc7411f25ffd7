#pragma once
// Least-squares rigid transform between two point sets (Kabsch / Umeyama without scale).
#include <Eigen/Geometry>

#include <vector>

namespace gpipm::calibration {

// T minimising sum |T * source_i - target_i|^2; throws CalibrationError for < 3 points or mismatched sizes.
Eigen::Isometry3d fit_rigid_transform(const std::vector<Eigen::Vector3d>& source,
                                      const std::vector<Eigen::Vector3d>& target);

}  // namespace gpipm::calibration
