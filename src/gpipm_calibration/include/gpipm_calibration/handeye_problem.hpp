#pragma once
// The Ceres problem of the joint hand-eye refinement: one residual block per target point per view, over the two
// pose blocks X and W (robot-world-hand-eye form, see handeye_motions.hpp for the frames).
#include <ceres/ceres.h>

#include <array>
#include <memory>
#include <vector>

#include "gpipm_calibration/handeye_observations.hpp"
#include "gpipm_calibration/solver_options.hpp"

namespace gpipm::calibration {

using PoseBlock = std::array<double, 6>;  // theta-u, translation
PoseBlock to_pose_block(const Eigen::Isometry3d& pose);
Eigen::Isometry3d from_pose_block(const PoseBlock& block);

class HandEyeProblem {
 public:
  HandEyeProblem(const HandEyeObservations& observations, const Eigen::Isometry3d& x0, const Eigen::Isometry3d& w0,
                 const RefinementOptions& options);

  ceres::Problem& problem() { return *problem_; }
  PoseBlock& x() { return x_; }
  PoseBlock& w() { return w_; }
  size_t residual_count() const { return residuals_; }  // reprojection residuals only
  std::vector<PoseBlock>& corrections() { return corrections_; }  // per view robot pose corrections D_i

 private:
  PoseBlock x_, w_;
  std::vector<PoseBlock> corrections_;
  std::unique_ptr<ceres::Problem> problem_;
  size_t residuals_ = 0;
};

}  // namespace gpipm::calibration
