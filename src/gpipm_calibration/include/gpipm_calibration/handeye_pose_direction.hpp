#pragma once
// Robot poses given the wrong way round (ee_T_base where base_T_ee is expected) still pass the motion filters (a
// motion and its inverse rotate by the same angle), so they are caught by solving both ways.
#include "gpipm_calibration/handeye_linear.hpp"

namespace gpipm::calibration {

// The best (lowest chain RMS) of the linear methods on these views.
HandEyeEstimate best_linear_estimate(const HandEyeObservations& observations, const MotionSelection& motions,
                                     std::vector<HandEyeEstimate>* all = nullptr);

// Throws CalibrationError naming observations.source when the inverted poses explain the corners clearly better
// (chain RMS below ratio times that of the poses as given). given_rms_px: the best linear RMS as given.
void check_robot_pose_direction(const HandEyeObservations& observations, const MotionFilter& filter,
                                double given_rms_px, double ratio = 0.5);

}  // namespace gpipm::calibration
