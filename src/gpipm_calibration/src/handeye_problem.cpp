#include "gpipm_calibration/handeye_problem.hpp"

#include <cmath>

#include "gpipm_calibration/handeye_cost_functions.hpp"
#include "gpipm_calibration/handeye_motions.hpp"
#include "gpipm_calibration/pose_conversions.hpp"

namespace gpipm::calibration {

PoseBlock to_pose_block(const Eigen::Isometry3d& pose) {
  const Eigen::Vector3d r = theta_u_of(pose.linear());
  return {r.x(), r.y(), r.z(), pose.translation().x(), pose.translation().y(), pose.translation().z()};
}

Eigen::Isometry3d from_pose_block(const PoseBlock& b) { return pose_from_theta_u({b[3], b[4], b[5]}, {b[0], b[1], b[2]}); }

HandEyeProblem::HandEyeProblem(const HandEyeObservations& obs, const Eigen::Isometry3d& x0,
                               const Eigen::Isometry3d& w0, const RefinementOptions& options)
    : x_(to_pose_block(x0)), w_(to_pose_block(w0)), problem_(std::make_unique<ceres::Problem>()) {
  const bool robot_noise = options.robot_rotation_sigma_deg > 0 && options.robot_translation_sigma_mm > 0;
  corrections_.assign(obs.views.size(), PoseBlock{0, 0, 0, 0, 0, 0});  // fixed size: blocks must not move
  for (size_t i = 0; i < obs.views.size(); ++i) {
    const auto& view = obs.views[i];
    const Eigen::Isometry3d h = chain_pose(obs.setup, view.base_T_ee).inverse();
    for (size_t k = 0; k < view.object_points.size(); ++k) {
      problem_->AddResidualBlock(
          ChainReprojectionCost::create(h, view.object_points[k], view.image_points[k], obs.camera),
          make_loss_function(options), x_.data(), w_.data(), corrections_[i].data());
      residuals_ += 2;
    }
    if (robot_noise) {
      problem_->AddResidualBlock(
          RobotPosePrior::create(options.pixel_sigma_px / (options.robot_rotation_sigma_deg * M_PI / 180.0),
                                 options.pixel_sigma_px / (options.robot_translation_sigma_mm / 1000.0)),
          nullptr, corrections_[i].data());
    } else {
      problem_->SetParameterBlockConstant(corrections_[i].data());
    }
  }
}

}  // namespace gpipm::calibration
