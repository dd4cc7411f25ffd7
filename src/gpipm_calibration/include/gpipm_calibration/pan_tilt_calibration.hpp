#pragma once
// Calibration of a pan/tilt head's fixed links from views of a static planar target at several joint
// configurations: one Ceres problem over the reprojection error of every corner in both cameras, the target's pose
// in the base frame also unknown, with a robust loss.
//
// What views of a target of unknown pose cannot observe is held at the initial (nominal, e.g. CAD) chain:
//  - base_T_pan: the whole base frame (it moves together with the unknown target pose);
//  - the joint offsets, the rotation of pan_T_tilt about the pan axis and its shift along it (they only turn and
//    shift the head together with the target);
//  - the rotation of the cameras about the tilt axis and their shift along it (shared by both cameras; equivalent
//    to a tilt offset): held on tilt_T_left, tilt_T_right is free.
// Everything else (16 link parameters and the 6 of the target) is estimated. Relative camera motions between any
// two joint configurations and the left-right camera pose do not depend on those conventions.
#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include <array>
#include <string>
#include <vector>

#include "gpipm_calibration/camera_info.hpp"
#include "gpipm_calibration/pan_tilt_head.hpp"
#include "gpipm_calibration/solver_options.hpp"

namespace gpipm::calibration {

// One joint configuration: the measured joints and the target corners each camera saw (empty: not seen).
struct HeadView {
  std::string name;
  JointPositions joints;
  std::vector<cv::Point2f> left_points, right_points;  // px, distorted (as detected), in object_points order

  const std::vector<cv::Point2f>& points(HeadCamera camera) const {
    return camera == HeadCamera::left ? left_points : right_points;
  }
};

struct HeadObservations {
  CameraInfo left_camera, right_camera;    // intrinsics, known
  std::vector<cv::Point3f> object_points;  // target frame, metres
  std::vector<HeadView> views;

  const CameraInfo& camera(HeadCamera c) const { return c == HeadCamera::left ? left_camera : right_camera; }
};

struct HeadCalibrationOptions {
  RobustLoss loss = RobustLoss::huber;
  double loss_scale_px = 1.0;
  int max_iterations = 200;
  double min_joint_range_deg = 5.0;  // each joint must move at least this much over the views
  bool verbose = false;
};

struct HeadViewError {
  std::string name;
  double left_rms_px = -1, right_rms_px = -1;  // -1: the camera did not see the target
};

struct HeadCalibrationResult {
  PanTiltHead head;
  Eigen::Isometry3d base_T_target = Eigen::Isometry3d::Identity();
  double initial_rms_px = 0, rms_px = 0;  // over every corner of every camera
  std::vector<HeadViewError> views;
  int iterations = 0;
  bool converged = false;
};

// Throws CalibrationError for fewer than 3 views that see the target, a view missing a joint, a camera that never
// sees the target, a view whose point count differs from object_points, or a joint that does not move.
HeadCalibrationResult calibrate_pan_tilt_head(const HeadObservations& observations, const PanTiltHead& initial,
                                              const HeadCalibrationOptions& options = {});

// The `calibration:` block for write_pan_tilt_head_yaml: RMS, views, target pose.
std::string head_calibration_yaml_block(const HeadCalibrationResult& result);

// A link corrected in its parent frame, (Exp(w) R0, t0 + v) for correction = [w (theta-u), v]: the form in which
// the calibration estimates pan_T_tilt and the camera links.
Eigen::Isometry3d corrected_link(const Eigen::Isometry3d& nominal, const std::array<double, 6>& correction);

// RMS reprojection error of a chain and target pose over the observations (every corner, both cameras).
double head_reprojection_rms(const HeadObservations& observations, const PanTiltHead& head,
                             const Eigen::Isometry3d& base_T_target);

}  // namespace gpipm::calibration
