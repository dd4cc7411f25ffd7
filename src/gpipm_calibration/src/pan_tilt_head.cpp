#include "gpipm_calibration/pan_tilt_head.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "gpipm_calibration/calibration_error.hpp"

namespace gpipm::calibration {

std::string to_string(HeadCamera camera) { return camera == HeadCamera::left ? "left" : "right"; }

const Eigen::Isometry3d& PanTiltHead::tilt_T_camera(HeadCamera camera) const {
  return camera == HeadCamera::left ? tilt_T_left : tilt_T_right;
}

Eigen::Isometry3d& PanTiltHead::tilt_T_camera(HeadCamera camera) {
  return camera == HeadCamera::left ? tilt_T_left : tilt_T_right;
}

const std::string& PanTiltHead::camera_frame(HeadCamera camera) const {
  return camera == HeadCamera::left ? left_camera_frame : right_camera_frame;
}

Eigen::Isometry3d PanTiltHead::camera_pose(HeadCamera camera, double pan_position, double tilt_position) const {
  const Eigen::AngleAxisd pan_rotation(pan_position + pan.offset, Eigen::Vector3d::UnitZ());
  const Eigen::AngleAxisd tilt_rotation(tilt_position + tilt.offset, Eigen::Vector3d::UnitY());
  return base_T_pan * pan_rotation * pan_T_tilt * tilt_rotation * tilt_T_camera(camera);
}

Eigen::Isometry3d PanTiltHead::camera_pose(HeadCamera camera, const JointPositions& joints) const {
  const auto [p, t] = joint_positions(joints);
  return camera_pose(camera, p, t);
}

namespace {

std::string joint_list(const std::vector<std::string>& names) {
  if (names.empty()) return "none";
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

double find_joint(const std::string& joint, const std::vector<std::string>& names, const std::vector<double>& positions) {
  for (size_t i = 0; i < names.size(); ++i) {
    if (names[i] != joint) continue;
    if (!std::isfinite(positions[i]))
      throw CalibrationError("joint '" + joint + "' has a non-finite position");
    return positions[i];
  }
  throw CalibrationError("joint '" + joint + "' missing (have: " + joint_list(names) + ")");
}

}  // namespace

std::pair<double, double> PanTiltHead::joint_positions(const std::vector<std::string>& names,
                                                       const std::vector<double>& positions) const {
  if (names.size() != positions.size())
    throw CalibrationError("joint state has " + std::to_string(names.size()) + " names but " +
                           std::to_string(positions.size()) + " positions");
  return {find_joint(pan.name, names, positions), find_joint(tilt.name, names, positions)};
}

std::pair<double, double> PanTiltHead::joint_positions(const JointPositions& joints) const {
  std::vector<std::string> names;
  std::vector<double> positions;
  for (const auto& [name, position] : joints) {
    names.push_back(name);
    positions.push_back(position);
  }
  return joint_positions(names, positions);
}

namespace {

void write_link(std::ostream& out, const std::string& key, const Eigen::Isometry3d& pose) {
  const Eigen::Quaterniond q(pose.linear());
  const Eigen::Vector3d t = pose.translation();
  out << key << ":\n  translation: [" << t.x() << ", " << t.y() << ", " << t.z() << "]\n  quaternion: [" << q.x()
      << ", " << q.y() << ", " << q.z() << ", " << q.w() << "]  # x y z w\n";
}

// The node under `key`, or a CalibrationError naming the source and the key.
YAML::Node require(const YAML::Node& parent, const std::string& key, const std::string& where) {
  const YAML::Node node = parent[key];
  if (!node) throw CalibrationError(where + ": missing key '" + key + "'");
  return node;
}

Eigen::Isometry3d read_link(const YAML::Node& root, const std::string& key, const std::string& source) {
  const std::string where = source + ": " + key;
  const YAML::Node link = require(root, key, source);
  const YAML::Node t = require(link, "translation", where), q = require(link, "quaternion", where);
  if (!t.IsSequence() || t.size() != 3) throw CalibrationError(where + ": 'translation' must be [x, y, z]");
  if (!q.IsSequence() || q.size() != 4) throw CalibrationError(where + ": 'quaternion' must be [x, y, z, w]");
  const Eigen::Vector3d translation(t[0].as<double>(), t[1].as<double>(), t[2].as<double>());
  const Eigen::Quaterniond rotation(q[3].as<double>(), q[0].as<double>(), q[1].as<double>(), q[2].as<double>());
  if (!translation.allFinite() || !rotation.coeffs().allFinite() || rotation.norm() < 1e-9)
    throw CalibrationError(where + ": non-finite translation or zero quaternion");
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = rotation.normalized().toRotationMatrix();
  pose.translation() = translation;
  return pose;
}

HeadJoint read_joint(const YAML::Node& root, const std::string& key, const std::string& source) {
  const YAML::Node joint = require(root, key, source);
  HeadJoint out;
  out.name = require(joint, "name", source + ": " + key).as<std::string>();
  if (out.name.empty()) throw CalibrationError(source + ": " + key + ": empty joint name");
  if (joint["offset"]) out.offset = joint["offset"].as<double>();
  if (!std::isfinite(out.offset)) throw CalibrationError(source + ": " + key + ": non-finite offset");
  return out;
}

}  // namespace

std::string pan_tilt_head_to_yaml(const PanTiltHead& head, const std::string& calibration_block) {
  std::ostringstream out;
  out << std::setprecision(12);
  out << "# Pan/tilt head: base_T_camera = base_T_pan * Rz(pan + offset) * pan_T_tilt * Ry(tilt + offset) * "
         "tilt_T_camera\n# metres, radians; camera frames are optical (z forward, x right, y down)\n"
      << "base_frame: " << head.base_frame << "\nleft_camera_frame: " << head.left_camera_frame
      << "\nright_camera_frame: " << head.right_camera_frame << "\n"
      << "pan_joint: {name: " << head.pan.name << ", offset: " << head.pan.offset << "}\n"
      << "tilt_joint: {name: " << head.tilt.name << ", offset: " << head.tilt.offset << "}\n";
  write_link(out, "base_T_pan", head.base_T_pan);
  write_link(out, "pan_T_tilt", head.pan_T_tilt);
  write_link(out, "tilt_T_left", head.tilt_T_left);
  write_link(out, "tilt_T_right", head.tilt_T_right);
  if (!calibration_block.empty()) out << calibration_block;
  return out.str();
}

void write_pan_tilt_head_yaml(const std::string& path, const PanTiltHead& head, const std::string& calibration_block) {
  std::ofstream out(path);
  if (!out) throw CalibrationError(path + ": cannot write pan/tilt head chain");
  out << pan_tilt_head_to_yaml(head, calibration_block);
  if (!out) throw CalibrationError(path + ": write failed");
}

PanTiltHead parse_pan_tilt_head_yaml(const std::string& text, const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw CalibrationError(source + ": not valid YAML (line " + std::to_string(e.mark.line + 1) + "): " + e.msg);
  }
  if (!root.IsMap()) throw CalibrationError(source + ": expected a mapping of the pan/tilt head chain");
  try {
    PanTiltHead head;
    head.base_frame = require(root, "base_frame", source).as<std::string>();
    head.left_camera_frame = require(root, "left_camera_frame", source).as<std::string>();
    head.right_camera_frame = require(root, "right_camera_frame", source).as<std::string>();
    head.pan = read_joint(root, "pan_joint", source);
    head.tilt = read_joint(root, "tilt_joint", source);
    if (head.pan.name == head.tilt.name)
      throw CalibrationError(source + ": pan_joint and tilt_joint have the same name '" + head.pan.name + "'");
    head.base_T_pan = read_link(root, "base_T_pan", source);
    head.pan_T_tilt = read_link(root, "pan_T_tilt", source);
    head.tilt_T_left = read_link(root, "tilt_T_left", source);
    head.tilt_T_right = read_link(root, "tilt_T_right", source);
    return head;
  } catch (const YAML::Exception& e) {
    throw CalibrationError(source + ": bad value (line " + std::to_string(e.mark.line + 1) + "): " + e.msg);
  }
}

PanTiltHead read_pan_tilt_head_yaml(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw CalibrationError(path + ": cannot open pan/tilt head chain");
  std::stringstream text;
  text << in.rdbuf();
  return parse_pan_tilt_head_yaml(text.str(), path);
}

}  // namespace gpipm::calibration
