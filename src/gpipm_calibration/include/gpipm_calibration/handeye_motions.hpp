#pragma once
// Relative motions between pairs of hand-eye views, A X = X B, and their selection for the linear solvers.
//
// Both setups share one chain: G_i X C_i = W for every view i, with C_i = camera_T_target and
//   eye_in_hand: G_i = base_T_ee,    X = ee_T_camera,   W = base_T_target
//   eye_to_hand: G_i = ee_T_base,    X = base_T_camera, W = ee_T_target
// so that for views i, j: A = G_j^-1 G_i and B = C_j C_i^-1 satisfy A X = X B.
#include <Eigen/Geometry>

#include <string>
#include <vector>

#include "gpipm_calibration/handeye_observations.hpp"

namespace gpipm::calibration {

Eigen::Isometry3d chain_pose(HandEyeSetup setup, const Eigen::Isometry3d& base_T_ee);  // G_i

struct HandEyeMotion {
  size_t i = 0, j = 0;
  Eigen::Isometry3d A, B;
  double angle_a_deg = 0, angle_b_deg = 0;
};

struct MotionFilter {
  double min_rotation_deg = 5.0;        // smaller rotations carry mostly noise about the axis
  double max_angle_mismatch_deg = 2.0;  // |angle(A) - angle(B)| must vanish (conjugate rotations): else bad data
  double min_axis_spread_deg = 10.0;    // the kept rotation axes must span more than this, else X is unobservable
};

struct MotionSelection {
  std::vector<HandEyeMotion> used;
  std::vector<std::string> dropped;  // "view a -> view b: reason"
  double axis_spread_deg = 0;        // largest angle between two kept rotation axes
};

// Every pair i < j, filtered. Throws CalibrationError ("degenerate motions") when fewer than two motions remain or
// all kept rotation axes are nearly parallel (e.g. every rotation about one axis).
MotionSelection select_motions(const HandEyeObservations& observations, const MotionFilter& filter = {});

}  // namespace gpipm::calibration
