#pragma once
// 3D evaluation of a hand-eye result: per view, the target's corners mapped through the calibrated chain
// (G_i X C_i, with C_i the view's own PnP pose) against the same corners placed by the fixed pose W, in mm.
#include <Eigen/Geometry>

#include "gpipm_calibration/error_table.hpp"
#include "gpipm_calibration/handeye_observations.hpp"

namespace gpipm::calibration {

ErrorTable evaluate_handeye(const HandEyeObservations& observations, const Eigen::Isometry3d& X,
                            const Eigen::Isometry3d& W);

// Spread of the per-view target poses G_i X C_i around their mean: the consistency of the calibration. The RMS is
// the figure other tools print; the mean distance is lower for the same poses.
struct TargetSpread {
  double mean_translation_mm = 0, rms_translation_mm = 0, max_translation_mm = 0;
  double mean_rotation_deg = 0, rms_rotation_deg = 0, max_rotation_deg = 0;
};
TargetSpread target_pose_spread(const HandEyeObservations& observations, const Eigen::Isometry3d& X);

}  // namespace gpipm::calibration
