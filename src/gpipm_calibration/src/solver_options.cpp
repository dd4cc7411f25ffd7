#include "gpipm_calibration/solver_options.hpp"

#include "gpipm_calibration/calibration_error.hpp"

namespace gpipm::calibration {

RobustLoss parse_robust_loss(const std::string& name) {
  if (name == "none") return RobustLoss::none;
  if (name == "huber") return RobustLoss::huber;
  if (name == "cauchy") return RobustLoss::cauchy;
  throw CalibrationError("unknown robust loss '" + name + "' (expected none, huber or cauchy)");
}

std::string to_string(RobustLoss loss) {
  switch (loss) {
    case RobustLoss::none: return "none";
    case RobustLoss::huber: return "huber";
    case RobustLoss::cauchy: return "cauchy";
  }
  return "?";
}

ceres::Solver::Options make_solver_options(const RefinementOptions& options) {
  ceres::Solver::Options o;
  // 12 parameters and a few thousand residuals: dense QR is exact and fast.
  o.linear_solver_type = ceres::DENSE_QR;
  o.max_num_iterations = options.max_iterations;
  o.function_tolerance = 1e-12;
  o.gradient_tolerance = 1e-12;
  o.parameter_tolerance = 1e-12;
  o.num_threads = 1;
  o.minimizer_progress_to_stdout = options.verbose;
  o.logging_type = options.verbose ? ceres::PER_MINIMIZER_ITERATION : ceres::SILENT;
  return o;
}

ceres::LossFunction* make_loss_function(const RefinementOptions& options) {
  switch (options.loss) {
    case RobustLoss::none: return nullptr;
    case RobustLoss::huber: return new ceres::HuberLoss(options.loss_scale_px);
    case RobustLoss::cauchy: return new ceres::CauchyLoss(options.loss_scale_px);
  }
  return nullptr;
}

}  // namespace gpipm::calibration
