#pragma once
// 3D evaluation of a stereo calibration: the board corners triangulated from each pair against the board's known
// geometry, after the best rigid fit (so only the reconstruction's shape error remains).
#include <Eigen/Core>

#include <vector>

#include "gpipm_calibration/calibration_target.hpp"
#include "gpipm_calibration/error_table.hpp"
#include "gpipm_calibration/stereo_calibration.hpp"

namespace gpipm::calibration {

// Corners of one pair triangulated in the left camera's (unrectified) frame, in the unit of the target.
std::vector<Eigen::Vector3d> triangulate_pair(const StereoResult& stereo, const StereoPair& pair);

// One row per pair: distances between the rigidly fitted board corners and the triangulated ones, in the target's
// unit ("units"), or in mm when square_size_mm > 0 gives the real size of one target unit step (square).
ErrorTable evaluate_stereo(const StereoResult& stereo, const CalibrationTarget& target,
                           const std::vector<StereoPair>& pairs, double square_size_mm = 0.0);

}  // namespace gpipm::calibration
