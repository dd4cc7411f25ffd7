#pragma once
// The target seen in each hand-eye view: its 2D points, their 3D positions in the target frame, the robot pose, and
// the target's pose in the camera from PnP.
#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include <string>
#include <vector>

#include "gpipm_calibration/handeye_dataset.hpp"

namespace gpipm::calibration {

struct HandEyeObservation {
  std::string name;
  Eigen::Isometry3d base_T_ee;              // robot pose (metres)
  std::vector<cv::Point3f> object_points;   // target frame, metres
  std::vector<cv::Point2f> image_points;    // px, distorted (as detected)
  Eigen::Isometry3d camera_T_target;        // PnP
};

struct HandEyeObservations {
  std::string source;  // the dataset file or folder (HandEyeDataset::source)
  HandEyeSetup setup = HandEyeSetup::eye_in_hand;
  CameraInfo camera;
  std::vector<HandEyeObservation> views;
  std::vector<std::string> without_target;  // views whose image did not show the target
};

// Detects the target in every view's image and estimates its pose by PnP. Throws naming the image when it is
// missing or its size differs from the camera's.
HandEyeObservations detect_handeye_observations(const HandEyeDataset& dataset);

// PnP pose of the target in the camera for one view (iterative, from the planar homography).
Eigen::Isometry3d estimate_target_pose(const CameraInfo& camera, const std::vector<cv::Point3f>& object_points,
                                       const std::vector<cv::Point2f>& image_points);

}  // namespace gpipm::calibration
