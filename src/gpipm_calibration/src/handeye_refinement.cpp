#include "gpipm_calibration/handeye_refinement.hpp"

#include <algorithm>
#include <cmath>

#include "gpipm_calibration/handeye_motions.hpp"

#include "gpipm_calibration/calibration_error.hpp"
#include "gpipm_calibration/handeye_problem.hpp"
#include "gpipm_calibration/handeye_observations.hpp"

namespace gpipm::calibration {

HandEyeRefinement refine_handeye(const HandEyeObservations& obs, const HandEyeEstimate& start,
                                 const RefinementOptions& options) {
  if (obs.views.empty()) throw CalibrationError("hand-eye refinement: no views");
  HandEyeRefinement out;
  out.initial_rms_px = chain_rms(obs, start.X, start.W);
  HandEyeProblem problem(obs, start.X, start.W, options);
  ceres::Solver::Summary summary;
  ceres::Solve(make_solver_options(options), &problem.problem(), &summary);
  if (!summary.IsSolutionUsable()) throw CalibrationError("hand-eye refinement failed: " + summary.BriefReport());
  out.summary = summary.BriefReport();
  out.iterations = static_cast<int>(summary.iterations.size());
  out.estimate.method = "ceres";
  out.estimate.X = from_pose_block(problem.x());
  out.estimate.W = from_pose_block(problem.w());
  out.estimate.rms_px = chain_rms(obs, out.estimate.X, out.estimate.W);
  HandEyeObservations corrected = obs;
  for (size_t i = 0; i < obs.views.size(); ++i) {
    // C = X^-1 D H W: the corrected chain pose is G' = (D H)^-1.
    const Eigen::Isometry3d d = from_pose_block(problem.corrections()[i]);
    const Eigen::Isometry3d g = (d * chain_pose(obs.setup, obs.views[i].base_T_ee).inverse()).inverse();
    corrected.views[i].base_T_ee = obs.setup == HandEyeSetup::eye_in_hand ? g : g.inverse();
    out.max_correction_mm = std::max(out.max_correction_mm, d.translation().norm() * 1000.0);
    out.max_correction_deg = std::max(out.max_correction_deg, Eigen::AngleAxisd(d.linear()).angle() * 180.0 / M_PI);
  }
  out.corrected_rms_px = chain_rms(corrected, out.estimate.X, out.estimate.W);

  // Residual variance from the plain squared residuals (the robust loss only reweights the fit).
  const double dof = static_cast<double>(problem.residual_count()) - 12.0;
  double sum = 0;
  size_t n = 0;
  for (const auto& v : obs.views) n += v.image_points.size();
  sum = out.corrected_rms_px * out.corrected_rms_px * static_cast<double>(n);  // rms is over 2D distances
  const double sigma2 = dof > 0 ? sum / dof : 0.0;
  out.sigma_px = std::sqrt(sigma2);

  ceres::Covariance::Options covariance_options;
  covariance_options.algorithm_type = ceres::DENSE_SVD;  // tells a rank-deficient problem apart instead of failing
  covariance_options.null_space_rank = 0;
  ceres::Covariance covariance(covariance_options);
  const std::vector<std::pair<const double*, const double*>> blocks = {{problem.x().data(), problem.x().data()},
                                                                       {problem.w().data(), problem.w().data()}};
  if (covariance.Compute(blocks, &problem.problem())) {
    double cx[36], cw[36];
    covariance.GetCovarianceBlock(problem.x().data(), problem.x().data(), cx);
    covariance.GetCovarianceBlock(problem.w().data(), problem.w().data(), cw);
    out.covariance_x = Eigen::Map<Eigen::Matrix<double, 6, 6, Eigen::RowMajor>>(cx) * sigma2;
    out.covariance_w = Eigen::Map<Eigen::Matrix<double, 6, 6, Eigen::RowMajor>>(cw) * sigma2;
    out.has_covariance = true;
  }
  return out;
}

Eigen::Vector3d rotation_std_deg(const Eigen::Matrix<double, 6, 6>& c) {
  return Eigen::Vector3d(c(0, 0), c(1, 1), c(2, 2)).cwiseSqrt() * 180.0 / M_PI;
}

Eigen::Vector3d translation_std_mm(const Eigen::Matrix<double, 6, 6>& c) {
  return Eigen::Vector3d(c(3, 3), c(4, 4), c(5, 5)).cwiseSqrt() * 1000.0;
}

}  // namespace gpipm::calibration
