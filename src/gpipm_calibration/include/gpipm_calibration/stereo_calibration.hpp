#pragma once
// Stereo calibration: relative pose of the right camera, essential and fundamental matrices, rectification.
#include <opencv2/core.hpp>

#include <optional>
#include <string>
#include <vector>

#include "gpipm_calibration/calibration_target.hpp"
#include "gpipm_calibration/camera_info.hpp"
#include "gpipm_calibration/intrinsic_calibration.hpp"

namespace gpipm::calibration {

struct StereoPair {
  std::string name;  // "left01.jpg|right01.jpg"
  std::vector<cv::Point2f> left, right;
};

struct StereoViews {
  cv::Size image_size;
  std::vector<StereoPair> pairs;            // pairs where both images show the whole target
  std::vector<std::string> without_target;  // images (either side) where it was not found
};

// Pairs the i-th left image with the i-th right image. Throws for unequal list lengths, missing images or
// inconsistent sizes (naming the file).
StereoViews detect_stereo_views(const std::vector<std::string>& left_images,
                                const std::vector<std::string>& right_images, const CalibrationTarget& target);

struct StereoOptions {
  IntrinsicOptions intrinsic;     // for each camera when no intrinsics are given (model, rejection)
  bool refine_intrinsics = false; // true: joint optimisation of both cameras' intrinsics with the pose
  double rectify_alpha = 0.0;     // stereoRectify's free scaling: 0 = only valid pixels, 1 = all pixels
};

struct StereoResult {
  CameraInfo left, right;  // intrinsics plus rectification R and projection P (ROS stereo convention)
  cv::Matx33d R;           // rotation left -> right: x_right = R x_left + T
  cv::Vec3d T;
  cv::Matx33d E, F;
  cv::Matx44d Q;           // disparity-to-depth
  double rms = 0;          // px, stereoCalibrate's reprojection RMS over both cameras
  std::vector<StereoPair> pairs;  // the pairs used
};

// Intrinsics: given ones are used as they are (or as the start of a joint refinement); missing ones are calibrated
// from that side's views first.
StereoResult calibrate_stereo(const StereoViews& views, const CalibrationTarget& target, const StereoOptions& options = {},
                              std::optional<CameraInfo> left = std::nullopt,
                              std::optional<CameraInfo> right = std::nullopt);

// Corners of a pair mapped into the rectified images (undistorted, rectified, re-projected by P1 / P2).
void rectify_pair_points(const StereoResult& stereo, const StereoPair& pair, std::vector<cv::Point2f>& left,
                         std::vector<cv::Point2f>& right);

// Mean |y_left - y_right| (px) of the rectified corners over every pair: the rectification's epipolar error.
double rectified_epipolar_error(const StereoResult& stereo, const std::vector<StereoPair>& pairs);

}  // namespace gpipm::calibration
