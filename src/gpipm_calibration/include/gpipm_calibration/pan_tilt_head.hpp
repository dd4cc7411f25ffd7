#pragma once
// The kinematic chain of a pan/tilt binocular head: base -> pan joint (rotation about its z axis) -> tilt joint
// (rotation about its y axis) -> left and right camera, each link a fixed rigid transform:
//
//   base_T_camera(pan, tilt) = base_T_pan * Rz(pan + pan_offset) * pan_T_tilt * Ry(tilt + tilt_offset) * tilt_T_camera
//
// Camera frames are optical frames (z forward, x right, y down), as OpenCV and ROS camera_info use them.
// Angles in radians, lengths in metres.
#include <Eigen/Geometry>

#include <map>
#include <string>
#include <vector>

namespace gpipm::calibration {

enum class HeadCamera { left, right };
std::string to_string(HeadCamera camera);

// Joint positions by joint name (radians), as a JointState carries them.
using JointPositions = std::map<std::string, double>;

struct HeadJoint {
  std::string name;
  double offset = 0.0;  // added to the measured position (encoder zero error)
};

struct PanTiltHead {
  std::string base_frame = "head_base";
  std::string left_camera_frame = "left_camera";
  std::string right_camera_frame = "right_camera";
  HeadJoint pan{"head_pan", 0.0};
  HeadJoint tilt{"head_tilt", 0.0};
  Eigen::Isometry3d base_T_pan = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d pan_T_tilt = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d tilt_T_left = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d tilt_T_right = Eigen::Isometry3d::Identity();

  const Eigen::Isometry3d& tilt_T_camera(HeadCamera camera) const;
  Eigen::Isometry3d& tilt_T_camera(HeadCamera camera);
  const std::string& camera_frame(HeadCamera camera) const;

  // base_T_camera at the given measured joint positions (radians).
  Eigen::Isometry3d camera_pose(HeadCamera camera, double pan_position, double tilt_position) const;
  // Same, the positions looked up by joint name; throws CalibrationError naming a missing or non-finite joint.
  Eigen::Isometry3d camera_pose(HeadCamera camera, const JointPositions& joints) const;
  // {pan, tilt} from a joint map; throws CalibrationError "joint 'x' missing (have: a, b)".
  std::pair<double, double> joint_positions(const JointPositions& joints) const;
  // The same from the parallel name/position arrays of a JointState; throws on a size mismatch too.
  std::pair<double, double> joint_positions(const std::vector<std::string>& names,
                                            const std::vector<double>& positions) const;
};

// YAML layout (see write_pan_tilt_head_yaml): frames, joints {name, offset}, and the four links, each
// {translation: [x, y, z], quaternion: [x, y, z, w]}; an optional `calibration` block is ignored when reading.
std::string pan_tilt_head_to_yaml(const PanTiltHead& head, const std::string& calibration_block = "");
void write_pan_tilt_head_yaml(const std::string& path, const PanTiltHead& head,
                              const std::string& calibration_block = "");
// Throws CalibrationError naming the file and the missing or bad key.
PanTiltHead read_pan_tilt_head_yaml(const std::string& path);
PanTiltHead parse_pan_tilt_head_yaml(const std::string& text, const std::string& source);

}  // namespace gpipm::calibration
