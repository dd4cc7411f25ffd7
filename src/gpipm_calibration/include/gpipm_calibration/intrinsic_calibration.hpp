#pragma once
// Monocular calibration (pinhole + plumb_bob or rational distortion) with per-view reprojection errors and
// rejection of bad views over repeated rounds.
#include <opencv2/core.hpp>

#include <string>
#include <vector>

#include "gpipm_calibration/calibration_target.hpp"
#include "gpipm_calibration/camera_info.hpp"
#include "gpipm_calibration/target_views.hpp"
#include "gpipm_calibration/view_rejection.hpp"

namespace gpipm::calibration {

struct IntrinsicOptions {
  DistortionModel model = DistortionModel::plumb_bob;
  std::string camera_name = "camera";
  int max_rounds = 10;         // calibrate, drop the worst bad view, recalibrate ... at most this many times
  int min_views = 3;           // fewer views than this (before or after rejection) is an error / stops rejecting
  ViewRejection rejection;     // which views are outliers (the hand-eye calibration uses the same rule)
};

struct ViewError {
  std::string name;
  double rms = 0;           // px, under the final calibration (rejected views too)
  int rejected_round = 0;   // 0: used in the final calibration; k: dropped after round k
};

struct IntrinsicResult {
  CameraInfo camera;
  double rms = 0;                     // px, over every corner of the used views (OpenCV's figure)
  int rounds = 0;
  std::vector<ViewError> views;       // every input view, in input order
  std::vector<TargetView> used;       // the views of the final calibration
  std::vector<cv::Vec3d> rvecs, tvecs;  // board pose in the camera for each used view
};

IntrinsicResult calibrate_intrinsic(const TargetViews& views, const CalibrationTarget& target,
                                    const IntrinsicOptions& options = {});

// RMS (px) of one view's reprojection through a camera and a board pose.
double view_rms(const std::vector<cv::Point3f>& object_points, const std::vector<cv::Point2f>& image_points,
                const CameraInfo& camera, const cv::Vec3d& rvec, const cv::Vec3d& tvec);

// RMS of a view with its board pose estimated by PnP (for views not in the calibration).
double view_rms_pnp(const std::vector<cv::Point3f>& object_points, const std::vector<cv::Point2f>& image_points,
                    const CameraInfo& camera);

}  // namespace gpipm::calibration
