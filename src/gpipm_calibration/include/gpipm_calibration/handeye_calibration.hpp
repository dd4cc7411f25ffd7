#pragma once
// The whole hand-eye calibration: per-view outlier rejection, motion selection, every linear method, a check of the
// robot pose direction, the Ceres refinement from the best of them, the better of start and refinement, and the
// result as YAML.
#include <string>
#include <vector>

#include "gpipm_calibration/handeye_linear.hpp"
#include "gpipm_calibration/handeye_refinement.hpp"
#include "gpipm_calibration/handeye_view_rejection.hpp"

namespace gpipm::calibration {

struct HandEyeResult {
  HandEyeSetup setup = HandEyeSetup::eye_in_hand;
  std::vector<RejectedView> rejected;   // views dropped by the per-view check, before anything else
  HandEyeObservations observations;     // the views used (the input without the rejected ones)
  MotionSelection motions;
  std::vector<HandEyeEstimate> linear;  // tsai, park, daniilidis
  HandEyeRefinement refined;            // started from the linear estimate with the lowest RMS
  std::string start_method;
  // The answer: the refinement, unless its chain RMS (robot taken as exact, the figure of every linear row) is
  // worse than its start's; then the start, and refinement_worse says so.
  HandEyeEstimate chosen;
  bool refinement_worse = false;
};

// Throws CalibrationError when the robot poses look inverted (see handeye_pose_direction.hpp).
HandEyeResult calibrate_handeye(const HandEyeObservations& observations, const MotionFilter& filter = {},
                                const RefinementOptions& options = {}, const ViewRejection& rejection = {});

// One line on which estimate was chosen and why, e.g. "ceres (6.21 px; start tsai 6.76 px)".
std::string choice_summary(const HandEyeResult& result);

// YAML: setup, frames, translation (m), quaternion [x, y, z, w], rotation_vector, covariance (6x6, theta-u rad and
// translation m), std in deg/mm, target pose, reprojection RMS, and each linear solution.
std::string handeye_result_to_yaml(const HandEyeResult& result);
void write_handeye_yaml(const std::string& path, const HandEyeResult& result);

// Reads back X and W (and the setup) from a file written by write_handeye_yaml.
struct HandEyeTransforms {
  HandEyeSetup setup = HandEyeSetup::eye_in_hand;
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity(), W = Eigen::Isometry3d::Identity();
};
HandEyeTransforms read_handeye_result_yaml(const std::string& path);

// Frame names of X and W for a setup: {parent, child}.
std::pair<std::string, std::string> x_frames(HandEyeSetup setup);
std::pair<std::string, std::string> w_frames(HandEyeSetup setup);

}  // namespace gpipm::calibration
