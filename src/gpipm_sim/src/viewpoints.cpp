#include "gpipm_sim/viewpoints.hpp"

#include <algorithm>
#include <cmath>

#include "gpipm_sim/camera.hpp"

namespace gpipm::sim {

Eigen::Isometry3d look_again_pose(const Eigen::Isometry3d& home, const Eigen::Vector3d& target, int k) {
  const Eigen::Vector3d from = home.translation() - target;
  const double distance = from.norm();
  const double azimuth = std::atan2(from.y(), from.x()) + (k % 2 == 0 ? 1.0 : -1.0) * M_PI / 3.0;
  const double elevation = std::min(std::asin(std::clamp(from.z() / distance, -1.0, 1.0)) + M_PI / 12.0, 1.4);
  const Eigen::Vector3d direction(std::cos(elevation) * std::cos(azimuth), std::cos(elevation) * std::sin(azimuth),
                                  std::sin(elevation));
  return look_at(target + 0.75 * distance * direction, target);
}

}  // namespace gpipm::sim
