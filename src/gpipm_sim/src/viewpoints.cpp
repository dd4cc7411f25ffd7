#include "gpipm_sim/viewpoints.hpp"

#include <cmath>

#include "gpipm_sim/camera.hpp"

namespace gpipm::sim {

Eigen::Isometry3d look_again_pose(const Eigen::Isometry3d& home, const Eigen::Vector3d& target, int k, double range,
                                  double elevation_degrees) {
  const Eigen::Vector3d from = home.translation() - target;
  const double azimuth = std::atan2(from.y(), from.x()) + (k % 2 == 0 ? 1.0 : -1.0) * M_PI / 3.0;
  const double elevation = elevation_degrees * M_PI / 180.0;
  const Eigen::Vector3d direction(std::cos(elevation) * std::cos(azimuth), std::cos(elevation) * std::sin(azimuth),
                                  std::sin(elevation));
  return look_at(target + range * direction, target);
}

}  // namespace gpipm::sim
