#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "gpipm_calibration/calibration_error.hpp"
#include "gpipm_calibration/handeye_dataset.hpp"
#include "gpipm_calibration/pose_conversions.hpp"

namespace gpipm::calibration {

namespace fs = std::filesystem;

namespace {

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw CalibrationError(path + ": cannot open");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

// Text of the first <tag>...</tag> inside the camera's <model> (or anywhere): ViSP's XML is flat enough for this.
std::string xml_value(const std::string& xml, const std::string& tag, const std::string& path) {
  const std::regex re("<" + tag + ">\\s*([^<]*?)\\s*</" + tag + ">");
  std::smatch m;
  if (!std::regex_search(xml, m, re)) throw CalibrationError(path + ": missing <" + tag + ">");
  return m[1].str();
}

double xml_number(const std::string& xml, const std::string& tag, const std::string& path) {
  const std::string text = xml_value(xml, tag, path);
  try {
    size_t used = 0;
    const double v = std::stod(text, &used);
    if (used != text.size()) throw std::invalid_argument(text);
    return v;
  } catch (const std::exception&) {
    throw CalibrationError(path + ": <" + tag + "> is not a number: '" + text + "'");
  }
}

}  // namespace

Eigen::Isometry3d read_visp_pose(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw CalibrationError(path + ": cannot open pose file");
  } catch (const YAML::Exception& e) {
    throw CalibrationError(path + ": not valid YAML (line " + std::to_string(e.mark.line + 1) + "): " + e.msg);
  }
  try {
    const YAML::Node data = root["data"];
    if (!root["rows"] || root["rows"].as<int>() != 6 || !data || !data.IsSequence() || data.size() != 6)
      throw CalibrationError(path + ": expected 'rows: 6' and 6 values under 'data' (tx ty tz in m, theta-u in rad)");
    double v[6];
    for (size_t i = 0; i < 6; ++i) v[i] = data[i].IsSequence() ? data[i][0].as<double>() : data[i].as<double>();
    return pose_from_theta_u({v[0], v[1], v[2]}, {v[3], v[4], v[5]});
  } catch (const YAML::Exception& e) {
    throw CalibrationError(path + ": bad value (line " + std::to_string(e.mark.line + 1) + "): " + e.msg);
  }
}

CameraInfo read_visp_camera_xml(const std::string& path) {
  const std::string xml = read_text(path);
  CameraInfo info;
  info.camera_name = xml_value(xml, "name", path);
  info.image_width = static_cast<int>(xml_number(xml, "image_width", path));
  info.image_height = static_cast<int>(xml_number(xml, "image_height", path));
  const double px = xml_number(xml, "px", path), py = xml_number(xml, "py", path);
  const double u0 = xml_number(xml, "u0", path), v0 = xml_number(xml, "v0", path);
  info.camera_matrix = cv::Matx33d(px, 0, u0, 0, py, v0, 0, 0, 1);
  info.distortion_model = DistortionModel::plumb_bob;
  info.distortion_coefficients = cv::Mat::zeros(1, 5, CV_64F);
  // ViSP's perspectiveProjWithDistortion: u = u0 + px * x * (1 + kud * r^2), i.e. plumb_bob with k1 = kud.
  if (xml.find("<kud>") != std::string::npos) info.distortion_coefficients.at<double>(0, 0) = xml_number(xml, "kud", path);
  info.set_monocular_projection();
  return info;
}

HandEyeDataset read_visp_dataset(const std::string& folder) {
  if (!fs::is_directory(folder)) throw CalibrationError(folder + ": not a folder");
  HandEyeDataset data;
  data.source = folder;
  const fs::path dir(folder);
  data.camera = read_visp_camera_xml((dir / "franka_camera.xml").string());
  if (fs::exists(dir / "chessboard-data.txt")) {
    // "Chessboard\n9 x 6\nsquare size: 0.0236 m"
    const std::string path = (dir / "chessboard-data.txt").string();
    const std::string text = read_text(path);
    std::smatch grid, square;
    if (!std::regex_search(text, grid, std::regex("(\\d+)\\s*x\\s*(\\d+)")) ||
        !std::regex_search(text, square, std::regex("square size:\\s*([0-9.eE+-]+)\\s*m")))
      throw CalibrationError(path + ": expected 'C x R' and 'square size: S m'");
    data.setup = HandEyeSetup::eye_in_hand;
    data.target.board = CalibrationTarget{TargetType::chessboard, std::stoi(grid[1]), std::stoi(grid[2]),
                                          std::stod(square[1])};
  } else if (fs::exists(dir / "apriltag-data.txt")) {
    // "36h11 Ariltag\nsize: 0.048 m"
    const std::string path = (dir / "apriltag-data.txt").string();
    const std::string text = read_text(path);
    std::smatch family, size;
    if (!std::regex_search(text, family, std::regex("(\\d+h\\d+)")) ||
        !std::regex_search(text, size, std::regex("size:\\s*([0-9.eE+-]+)\\s*m")))
      throw CalibrationError(path + ": expected a tag family like '36h11' and 'size: S m'");
    data.setup = HandEyeSetup::eye_to_hand;
    data.target.apriltag = AprilTagTarget{"tag" + family[1].str(), std::stod(size[1]), -1};
  } else {
    throw CalibrationError(folder + ": neither chessboard-data.txt nor apriltag-data.txt");
  }
  std::vector<std::pair<int, fs::path>> poses;
  const std::regex pose_name("franka_pose_rPe_(\\d+)\\.yaml");
  for (const auto& entry : fs::directory_iterator(dir)) {
    std::smatch m;
    const std::string name = entry.path().filename().string();
    if (std::regex_match(name, m, pose_name)) poses.emplace_back(std::stoi(m[1]), entry.path());
  }
  std::sort(poses.begin(), poses.end());
  if (poses.empty()) throw CalibrationError(folder + ": no franka_pose_rPe_<i>.yaml files");
  for (const auto& [index, path] : poses) {
    const fs::path image = dir / ("franka_image-" + std::to_string(index) + ".png");
    if (!fs::exists(image)) throw CalibrationError(path.string() + ": its image " + image.string() + " does not exist");
    data.views.push_back({path.filename().string(), image.string(), read_visp_pose(path.string())});
  }
  return data;
}

}  // namespace gpipm::calibration
