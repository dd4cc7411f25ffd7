#pragma once
// Joint non-linear refinement of X and W from a linear start, with the covariance of the result.
#include <Eigen/Core>

#include <string>

#include "gpipm_calibration/handeye_linear.hpp"
#include "gpipm_calibration/solver_options.hpp"

namespace gpipm::calibration {

struct HandEyeRefinement {
  HandEyeEstimate estimate;        // method "ceres"
  double initial_rms_px = 0;
  // RMS with the estimated robot pose corrections applied (equals estimate.rms_px when the robot is exact), and
  // the corrections' size: how far the model moved the reported robot poses.
  double corrected_rms_px = 0;
  double max_correction_mm = 0, max_correction_deg = 0;
  // Covariance of [theta-u (rad), translation (m)] of X and of W, scaled by the residual variance
  // (sigma^2 = sum r^2 / (m - 12)); has_covariance is false when Ceres found the problem rank deficient.
  Eigen::Matrix<double, 6, 6> covariance_x = Eigen::Matrix<double, 6, 6>::Zero();
  Eigen::Matrix<double, 6, 6> covariance_w = Eigen::Matrix<double, 6, 6>::Zero();
  bool has_covariance = false;
  double sigma_px = 0;
  int iterations = 0;
  std::string summary;             // Ceres' one-line report
};

HandEyeRefinement refine_handeye(const HandEyeObservations& observations, const HandEyeEstimate& start,
                                 const RefinementOptions& options = {});

// Standard deviations from a covariance block: rotation (deg) and translation (mm) per axis.
Eigen::Vector3d rotation_std_deg(const Eigen::Matrix<double, 6, 6>& covariance);
Eigen::Vector3d translation_std_mm(const Eigen::Matrix<double, 6, 6>& covariance);

}  // namespace gpipm::calibration
