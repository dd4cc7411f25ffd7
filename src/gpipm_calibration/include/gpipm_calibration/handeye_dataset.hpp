#pragma once
// A hand-eye recording: the setup, the camera, the target, and per view an image (or its detected points) with the
// robot's end-effector pose in its base frame. Read from the ViSP layout or from our YAML layout (see
// read_handeye_yaml below for the format).
#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include <optional>
#include <string>
#include <vector>

#include "gpipm_calibration/calibration_target.hpp"
#include "gpipm_calibration/camera_info.hpp"

namespace gpipm::calibration {

enum class HandEyeSetup {
  eye_in_hand,  // camera on the end effector, target fixed in the world: solve ee_T_camera and base_T_target
  eye_to_hand   // camera fixed in the world, target on the end effector: solve base_T_camera and ee_T_target
};
std::string to_string(HandEyeSetup setup);
HandEyeSetup parse_handeye_setup(const std::string& name);  // "eye_in_hand" / "eye_to_hand"

struct AprilTagTarget {
  std::string family = "tag36h11";
  double size = 0;  // black border side, metres
  int id = -1;      // the tag to use; -1: the only/first one detected
};

struct HandEyeTarget {
  std::optional<CalibrationTarget> board;  // chessboard / circle grid / ChArUco (square size in metres)
  std::optional<AprilTagTarget> apriltag;  // or a single AprilTag
};

struct HandEyePoseView {
  std::string name;            // file the view came from
  std::string image_path;      // empty when the points are given directly
  Eigen::Isometry3d base_T_ee; // robot forward kinematics, metres
};

struct HandEyeDataset {
  std::string source;  // the dataset file or folder it was read from, for error messages
  HandEyeSetup setup = HandEyeSetup::eye_in_hand;
  CameraInfo camera;
  HandEyeTarget target;
  std::vector<HandEyePoseView> views;
};

// ViSP's calibration folders: franka_pose_rPe_<i>.yaml (rows: 6, data: tx ty tz in m, theta-u in rad),
// franka_image-<i>.png, franka_camera.xml (vpXmlParserCamera, perspectiveProjWithDistortion -> plumb_bob with
// k1 = kud), chessboard-data.txt or apriltag-data.txt. The setup is eye_to_hand when apriltag-data.txt is present.
HandEyeDataset read_visp_dataset(const std::string& folder);
Eigen::Isometry3d read_visp_pose(const std::string& path);    // one rPe file
CameraInfo read_visp_camera_xml(const std::string& path);

// Our layout (paths relative to the YAML file's folder):
//   setup: eye_in_hand | eye_to_hand
//   camera_info: camera.yaml            # ROS camera_info file
//   target: {type: chessboard, cols: 9, rows: 6, square_size: 0.0236}   # or circles / acircles / charuco
//   # target: {type: apriltag, family: tag36h11, size: 0.048, id: 0}
//   views:
//     - image: img1.png
//       translation: [x, y, z]          # base_T_ee, metres
//       rotation_vector: [rx, ry, rz]   # theta-u, rad   (or quaternion: [x, y, z, w])
HandEyeDataset read_handeye_yaml(const std::string& path);

// Object-frame corners of the target (metres) for the AprilTag: its four corners in the order of the detector.
std::vector<cv::Point3f> apriltag_object_points(const AprilTagTarget& tag);

}  // namespace gpipm::calibration
