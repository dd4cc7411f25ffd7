#pragma once
// Synthetic hand-eye recordings with known X and W and controlled pixel and robot-pose noise (the benchmark's data).
#include <Eigen/Geometry>

#include <cstdint>

#include "gpipm_calibration/handeye_observations.hpp"

namespace gpipm::calibration {

struct SyntheticHandEyeOptions {
  HandEyeSetup setup = HandEyeSetup::eye_in_hand;
  int views = 12;
  double pixel_noise_px = 0.2;         // Gaussian sigma on every corner
  double robot_rotation_noise_deg = 0; // Gaussian sigma per axis on the reported robot pose
  double robot_translation_noise_mm = 0;
  std::uint32_t seed = 1;
};

struct SyntheticHandEye {
  HandEyeObservations observations;  // 9x6 chessboard, 25 mm squares, 640x480 camera with mild distortion
  Eigen::Isometry3d X_true, W_true;
};

SyntheticHandEye make_synthetic_handeye(const SyntheticHandEyeOptions& options);

}  // namespace gpipm::calibration
