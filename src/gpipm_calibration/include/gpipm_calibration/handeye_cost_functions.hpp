#pragma once
// Ceres cost function of the joint hand-eye refinement: the reprojection error of one target point in one view,
// through C_i = X^-1 D_i H_i W with H_i = G_i^-1 known (robot), X, W the unknowns and D_i a small correction of
// the robot pose of view i (held at identity when the robot is taken as exact). Each pose parameter block is
// [theta-u (3), translation (3)].
#include <ceres/ceres.h>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "gpipm_calibration/camera_info.hpp"
#include "gpipm_calibration/camera_projection.hpp"

namespace gpipm::calibration {

struct ChainReprojectionCost {
  ChainReprojectionCost(const Eigen::Isometry3d& h, const cv::Point3f& target_point, const cv::Point2f& observed,
                        const CameraInfo& camera);

  template <typename T>
  bool operator()(const T* x, const T* w, const T* d, T* residual) const;

  static ceres::CostFunction* create(const Eigen::Isometry3d& h, const cv::Point3f& target_point,
                                     const cv::Point2f& observed, const CameraInfo& camera);

  double h_rotation[3], h_translation[3];  // H_i as theta-u + translation
  double point[3];
  double observed[2];
  CameraProjection projection;
};

// Gaussian prior on a robot pose correction D_i: residual = D_i / sigma * pixel_sigma, so that it weighs like a
// pixel residual of the reprojection terms.
struct RobotPosePrior {
  double rotation_weight, translation_weight;  // pixel_sigma / sigma_rotation (rad), pixel_sigma / sigma_t (m)
  template <typename T>
  bool operator()(const T* d, T* residual) const {
    for (int i = 0; i < 3; ++i) {
      residual[i] = T(rotation_weight) * d[i];
      residual[3 + i] = T(translation_weight) * d[3 + i];
    }
    return true;
  }
  static ceres::CostFunction* create(double rotation_weight, double translation_weight) {
    return new ceres::AutoDiffCostFunction<RobotPosePrior, 6, 6>(new RobotPosePrior{rotation_weight, translation_weight});
  }
};

}  // namespace gpipm::calibration
