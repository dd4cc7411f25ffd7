#pragma once
// Closed-form hand-eye solutions of A X = X B (see handeye_motions.hpp for the frames) and the fixed pose W that
// follows from X.
#include <Eigen/Geometry>

#include <string>
#include <vector>

#include "gpipm_calibration/handeye_motions.hpp"

namespace gpipm::calibration {

enum class LinearMethod {
  tsai,       // Tsai-Lenz: modified Rodrigues vectors, then translation; on the selected motions
  park,       // Park-Martin: rotation as the Procrustes fit of the log rotations; on the selected motions
  daniilidis  // dual quaternions, OpenCV's calibrateHandEye on every view (it forms its own motions)
};
std::string to_string(LinearMethod method);
LinearMethod parse_linear_method(const std::string& name);

struct HandEyeEstimate {
  std::string method;
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();  // ee_T_camera or base_T_camera
  Eigen::Isometry3d W = Eigen::Isometry3d::Identity();  // base_T_target or ee_T_target
  double rms_px = 0;                                    // reprojection RMS of every corner through the chain
};

HandEyeEstimate solve_handeye_linear(const HandEyeObservations& observations, const MotionSelection& motions,
                                     LinearMethod method);

// W = average over views of G_i X C_i.
Eigen::Isometry3d estimate_fixed_pose(const HandEyeObservations& observations, const Eigen::Isometry3d& X);

// Corners of view i projected through C_i = X^-1 G_i^-1 W: per-view RMS (px), and the overall RMS.
std::vector<double> chain_view_rms(const HandEyeObservations& observations, const Eigen::Isometry3d& X,
                                   const Eigen::Isometry3d& W);
double chain_rms(const HandEyeObservations& observations, const Eigen::Isometry3d& X, const Eigen::Isometry3d& W);

}  // namespace gpipm::calibration
