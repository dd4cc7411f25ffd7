#include "gpipm_calibration/handeye_evaluation.hpp"

#include <algorithm>
#include <cmath>

#include "gpipm_calibration/handeye_motions.hpp"
#include "gpipm_calibration/pose_conversions.hpp"

namespace gpipm::calibration {

ErrorTable evaluate_handeye(const HandEyeObservations& obs, const Eigen::Isometry3d& X, const Eigen::Isometry3d& W) {
  ErrorTable table;
  table.unit = "mm";
  for (const auto& v : obs.views) {
    const Eigen::Isometry3d chain = chain_pose(obs.setup, v.base_T_ee) * X * v.camera_T_target;
    std::vector<double> errors;
    for (const auto& p : v.object_points) {
      const Eigen::Vector3d q(p.x, p.y, p.z);
      errors.push_back((chain * q - W * q).norm() * 1000.0);
    }
    table.add(v.name, errors);
  }
  return table;
}

TargetSpread target_pose_spread(const HandEyeObservations& obs, const Eigen::Isometry3d& X) {
  std::vector<Eigen::Isometry3d> poses;
  for (const auto& v : obs.views) poses.push_back(chain_pose(obs.setup, v.base_T_ee) * X * v.camera_T_target);
  TargetSpread s;
  if (poses.empty()) return s;
  const Eigen::Isometry3d mean = average_poses(poses);
  const double n = static_cast<double>(poses.size());
  for (const auto& p : poses) {
    const double t = translation_difference(p, mean) * 1000.0, r = rotation_difference_deg(p, mean);
    s.mean_translation_mm += t / n;
    s.mean_rotation_deg += r / n;
    s.rms_translation_mm += t * t / n;
    s.rms_rotation_deg += r * r / n;
    s.max_translation_mm = std::max(s.max_translation_mm, t);
    s.max_rotation_deg = std::max(s.max_rotation_deg, r);
  }
  s.rms_translation_mm = std::sqrt(s.rms_translation_mm);
  s.rms_rotation_deg = std::sqrt(s.rms_rotation_deg);
  return s;
}

}  // namespace gpipm::calibration
