#pragma once
// Synthetic pan/tilt head recordings with a known chain: a static chessboard seen by both cameras at random joint
// configurations, with Gaussian corner noise, and an initial (nominal) chain perturbed from the truth.
#include <Eigen/Geometry>

#include <cstdint>

#include "gpipm_calibration/calibration_target.hpp"
#include "gpipm_calibration/pan_tilt_calibration.hpp"

namespace gpipm::calibration {

struct SyntheticHeadOptions {
  int configurations = 24;
  double pixel_noise_px = 0.3;     // Gaussian sigma on every corner
  double pan_range_deg = 20;       // pan drawn uniformly in [-range, range]
  double tilt_range_deg = 14;
  CalibrationTarget target{TargetType::chessboard, 11, 8, 0.03};  // its corners are the observations
  double target_distance_m = 0.7;  // of the board centre from the pan axis, straight ahead
  double target_turn_deg = 25;     // the board faces the head turned by this angle
  double initial_error_deg = 3;    // per perturbed rotation component of the initial chain, uniform in [-e, e]
  double initial_error_mm = 20;    // per perturbed translation component
  // true: the initial chain differs from the truth also in the unobservable components (see
  // pan_tilt_calibration.hpp), so only gauge-free quantities can be compared with the truth.
  bool perturb_unobservable = false;
  std::uint32_t seed = 1;
};

struct SyntheticHead {
  HeadObservations observations;  // two 640x480 cameras with mild distortion
  PanTiltHead truth, initial;
  Eigen::Isometry3d base_T_target = Eigen::Isometry3d::Identity();
};

// Throws CalibrationError when it cannot place the requested configurations with the target in view.
SyntheticHead make_synthetic_head(const SyntheticHeadOptions& options);

}  // namespace gpipm::calibration
