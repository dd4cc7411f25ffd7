#include "gpipm_calibration/camera_info_yaml.hpp"

#include <yaml-cpp/yaml.h>

#include <fstream>
#include <iomanip>
#include <sstream>

#include "gpipm_calibration/calibration_error.hpp"

namespace gpipm::calibration {

namespace {

YAML::Node require(const YAML::Node& parent, const std::string& key, const std::string& where) {
  const YAML::Node node = parent[key];
  if (!node) throw CalibrationError(where + ": missing key '" + key + "'");
  return node;
}

// rows/cols/data block; checks its declared shape against the expected one (cols == -1: any).
std::vector<double> read_matrix(const YAML::Node& parent, const std::string& key, int rows, int cols,
                                const std::string& where) {
  const YAML::Node m = require(parent, key, where);
  const std::string at = where + ": " + key;
  const int r = require(m, "rows", at).as<int>();
  const int c = require(m, "cols", at).as<int>();
  if (r != rows || (cols >= 0 && c != cols))
    throw CalibrationError(at + ": shape " + std::to_string(r) + "x" + std::to_string(c) + ", expected " +
                           std::to_string(rows) + "x" + (cols >= 0 ? std::to_string(cols) : std::string("N")));
  const YAML::Node data = require(m, "data", at);
  if (!data.IsSequence() || data.size() != static_cast<size_t>(r * c))
    throw CalibrationError(at + ": data has " + std::to_string(data.IsSequence() ? data.size() : 0) +
                           " values, expected " + std::to_string(r * c));
  std::vector<double> values;
  for (const auto& v : data) values.push_back(v.as<double>());
  return values;
}

void write_matrix(std::ostream& out, const std::string& key, int rows, int cols, const double* data) {
  out << key << ":\n  rows: " << rows << "\n  cols: " << cols << "\n  data: [";
  for (int i = 0; i < rows * cols; ++i) out << (i ? ", " : "") << data[i];
  out << "]\n";
}

}  // namespace

CameraInfo parse_camera_info_yaml(const std::string& text, const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw CalibrationError(source + ": not valid YAML (line " + std::to_string(e.mark.line + 1) + "): " + e.msg);
  }
  if (!root.IsMap()) throw CalibrationError(source + ": expected a camera_info mapping at the top level");
  try {
    CameraInfo info;
    info.image_width = require(root, "image_width", source).as<int>();
    info.image_height = require(root, "image_height", source).as<int>();
    if (info.image_width <= 0 || info.image_height <= 0)
      throw CalibrationError(source + ": image size " + std::to_string(info.image_width) + "x" +
                             std::to_string(info.image_height) + " must be positive");
    if (root["camera_name"]) info.camera_name = root["camera_name"].as<std::string>();
    const auto k = read_matrix(root, "camera_matrix", 3, 3, source);
    for (int i = 0; i < 9; ++i) info.camera_matrix.val[i] = k[static_cast<size_t>(i)];
    info.distortion_model = parse_distortion_model(require(root, "distortion_model", source).as<std::string>());
    const auto d = read_matrix(root, "distortion_coefficients", 1, -1, source);
    if (static_cast<int>(d.size()) != coefficient_count(info.distortion_model))
      throw CalibrationError(source + ": distortion_coefficients has " + std::to_string(d.size()) +
                             " values, model " + to_string(info.distortion_model) + " needs " +
                             std::to_string(coefficient_count(info.distortion_model)));
    info.distortion_coefficients = cv::Mat(d, true).reshape(1, 1);
    if (root["rectification_matrix"]) {
      const auto r = read_matrix(root, "rectification_matrix", 3, 3, source);
      for (int i = 0; i < 9; ++i) info.rectification_matrix.val[i] = r[static_cast<size_t>(i)];
    }
    if (root["projection_matrix"]) {
      const auto p = read_matrix(root, "projection_matrix", 3, 4, source);
      for (int i = 0; i < 12; ++i) info.projection_matrix.val[i] = p[static_cast<size_t>(i)];
    } else {
      info.set_monocular_projection();
    }
    return info;
  } catch (const YAML::Exception& e) {
    throw CalibrationError(source + ": bad value (line " + std::to_string(e.mark.line + 1) + "): " + e.msg);
  }
}

CameraInfo read_camera_info_yaml(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw CalibrationError(path + ": cannot open camera_info file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return parse_camera_info_yaml(buffer.str(), path);
}

std::string camera_info_to_yaml(const CameraInfo& info) {
  std::ostringstream out;
  out << std::setprecision(17);
  out << "image_width: " << info.image_width << "\nimage_height: " << info.image_height
      << "\ncamera_name: " << info.camera_name << "\n";
  write_matrix(out, "camera_matrix", 3, 3, info.camera_matrix.val);
  out << "distortion_model: " << to_string(info.distortion_model) << "\n";
  cv::Mat d;
  info.distortion_coefficients.convertTo(d, CV_64F);
  d = d.reshape(1, 1).clone();
  write_matrix(out, "distortion_coefficients", 1, d.cols, d.ptr<double>());
  write_matrix(out, "rectification_matrix", 3, 3, info.rectification_matrix.val);
  write_matrix(out, "projection_matrix", 3, 4, info.projection_matrix.val);
  return out.str();
}

void write_camera_info_yaml(const std::string& path, const CameraInfo& info) {
  std::ofstream out(path);
  if (!out) throw CalibrationError(path + ": cannot write camera_info file");
  out << camera_info_to_yaml(info);
  if (!out) throw CalibrationError(path + ": write failed");
}

}  // namespace gpipm::calibration
