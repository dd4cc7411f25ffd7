#pragma once
// Solver settings of the hand-eye refinement, kept apart from the problem and the cost functions.
#include <ceres/ceres.h>

#include <string>

namespace gpipm::calibration {

enum class RobustLoss { none, huber, cauchy };
RobustLoss parse_robust_loss(const std::string& name);  // "none", "huber", "cauchy"
std::string to_string(RobustLoss loss);

struct RefinementOptions {
  RobustLoss loss = RobustLoss::huber;
  double loss_scale_px = 1.0;  // residuals beyond this many pixels are down-weighted
  int max_iterations = 200;
  // Robot pose noise (per axis, 1 sigma). > 0: each view's robot pose gets a correction with this Gaussian prior
  // (the maximum-likelihood form when the kinematics are not exact); 0: the robot poses are taken as exact.
  double robot_rotation_sigma_deg = 0.1;
  double robot_translation_sigma_mm = 1.0;
  double pixel_sigma_px = 0.5;  // expected corner noise, weighs the prior against the reprojection terms
  bool verbose = false;
};

ceres::Solver::Options make_solver_options(const RefinementOptions& options);
// Owned by the problem once added (nullptr for RobustLoss::none).
ceres::LossFunction* make_loss_function(const RefinementOptions& options);

}  // namespace gpipm::calibration
