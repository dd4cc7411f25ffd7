#include "gpipm_calibration/handeye_dataset.hpp"

#include <yaml-cpp/yaml.h>

#include <filesystem>

#include "gpipm_calibration/calibration_error.hpp"
#include "gpipm_calibration/camera_info_yaml.hpp"
#include "gpipm_calibration/pose_conversions.hpp"
#include "yaml_keys.hpp"

namespace gpipm::calibration {

std::string to_string(HandEyeSetup setup) {
  return setup == HandEyeSetup::eye_in_hand ? "eye_in_hand" : "eye_to_hand";
}

HandEyeSetup parse_handeye_setup(const std::string& name) {
  if (name == "eye_in_hand") return HandEyeSetup::eye_in_hand;
  if (name == "eye_to_hand") return HandEyeSetup::eye_to_hand;
  throw CalibrationError("unknown hand-eye setup '" + name + "' (expected eye_in_hand or eye_to_hand)");
}

std::vector<cv::Point3f> apriltag_object_points(const AprilTagTarget& tag) {
  // The detector's corner order p[0..3] in the tag frame (x right, y down, z into the tag), as apriltag_pose uses.
  const auto h = static_cast<float>(tag.size / 2);
  return {{-h, h, 0}, {h, h, 0}, {h, -h, 0}, {-h, -h, 0}};
}

namespace {

YAML::Node require(const YAML::Node& parent, const std::string& key, const std::string& where) {
  const YAML::Node node = parent[key];
  if (!node) throw CalibrationError(where + ": missing key '" + key + "'");
  return node;
}

Eigen::Vector3d vector3(const YAML::Node& node, const std::string& where) {
  if (!node.IsSequence() || node.size() != 3) throw CalibrationError(where + ": expected a list of 3 numbers");
  return {node[0].as<double>(), node[1].as<double>(), node[2].as<double>()};
}

}  // namespace

HandEyeDataset read_handeye_yaml(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw CalibrationError(path + ": cannot open hand-eye file");
  } catch (const YAML::Exception& e) {
    throw CalibrationError(path + ": not valid YAML (line " + std::to_string(e.mark.line + 1) + "): " + e.msg);
  }
  const std::filesystem::path dir = std::filesystem::path(path).parent_path();
  auto resolve = [&](const std::string& p) {
    return std::filesystem::path(p).is_absolute() ? p : (dir / p).string();
  };
  try {
    HandEyeDataset data;
    data.source = path;
    reject_unknown_keys(root, {"setup", "camera_info", "target", "views"}, path);
    data.setup = parse_handeye_setup(require(root, "setup", path).as<std::string>());
    data.camera = read_camera_info_yaml(resolve(require(root, "camera_info", path).as<std::string>()));
    const YAML::Node target = require(root, "target", path);
    const std::string type = require(target, "type", path + ": target").as<std::string>();
    if (type == "apriltag") {
      reject_unknown_keys(target, {"type", "family", "size", "id"}, path + ": target");
      AprilTagTarget tag;
      if (target["family"]) tag.family = target["family"].as<std::string>();
      tag.size = require(target, "size", path + ": target").as<double>();
      if (target["id"]) tag.id = target["id"].as<int>();
      if (!(tag.size > 0)) throw CalibrationError(path + ": target size must be > 0");
      data.target.apriltag = tag;
    } else {
      reject_unknown_keys(target, {"type", "cols", "rows", "square_size", "marker_size", "dictionary"},
                          path + ": target");
      CalibrationTarget board;
      board.type = parse_target_type(type);
      board.cols = require(target, "cols", path + ": target").as<int>();
      board.rows = require(target, "rows", path + ": target").as<int>();
      board.square_size = require(target, "square_size", path + ": target").as<double>();
      if (target["marker_size"]) board.marker_size = target["marker_size"].as<double>();
      if (target["dictionary"]) board.aruco_dictionary = target["dictionary"].as<int>();
      board.object_points();  // validates the grid
      data.target.board = board;
    }
    const YAML::Node views = require(root, "views", path);
    if (!views.IsSequence()) throw CalibrationError(path + ": 'views' must be a list");
    for (size_t i = 0; i < views.size(); ++i) {
      const std::string where = path + ": views[" + std::to_string(i) + "]";
      const YAML::Node v = views[i];
      reject_unknown_keys(v, {"image", "translation", "rotation_vector", "quaternion"}, where);
      HandEyePoseView view;
      view.image_path = resolve(require(v, "image", where).as<std::string>());
      view.name = require(v, "image", where).as<std::string>();
      const Eigen::Vector3d t = vector3(require(v, "translation", where), where + ".translation");
      if (v["rotation_vector"]) {
        view.base_T_ee = pose_from_theta_u(t, vector3(v["rotation_vector"], where + ".rotation_vector"));
      } else if (v["quaternion"]) {
        const YAML::Node q = v["quaternion"];
        if (!q.IsSequence() || q.size() != 4) throw CalibrationError(where + ".quaternion: expected [x, y, z, w]");
        Eigen::Quaterniond quat(q[3].as<double>(), q[0].as<double>(), q[1].as<double>(), q[2].as<double>());
        if (std::abs(quat.norm() - 1.0) > 1e-3)
          throw CalibrationError(where + ".quaternion: norm " + std::to_string(quat.norm()) + " is not 1");
        view.base_T_ee = Eigen::Isometry3d::Identity();
        view.base_T_ee.linear() = quat.normalized().toRotationMatrix();
        view.base_T_ee.translation() = t;
      } else {
        throw CalibrationError(where + ": needs 'rotation_vector' or 'quaternion'");
      }
      data.views.push_back(view);
    }
    return data;
  } catch (const YAML::Exception& e) {
    throw CalibrationError(path + ": bad value (line " + std::to_string(e.mark.line + 1) + "): " + e.msg);
  }
}

}  // namespace gpipm::calibration
