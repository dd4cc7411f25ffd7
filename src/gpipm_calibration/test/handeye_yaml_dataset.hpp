#pragma once
// Writes a recording in our hand-eye YAML layout (with its camera_info file) from another dataset, optionally with
// every robot pose inverted or one extra key in the first view: the faults a user's file may have.
#include <filesystem>
#include <fstream>
#include <string>

#include "gpipm_calibration/camera_info_yaml.hpp"
#include "gpipm_calibration/handeye_dataset.hpp"
#include "gpipm_calibration/pose_conversions.hpp"

namespace gpipm::calibration::test {

struct YamlDatasetFaults {
  bool inverted_poses = false;
  std::string extra_view_line;  // e.g. "rotation_vectr: [0, 0, 0]", added to the first view
};

inline std::filesystem::path write_yaml_dataset(const HandEyeDataset& source, const std::filesystem::path& dir,
                                                const YamlDatasetFaults& faults = {}) {
  std::filesystem::create_directories(dir);
  write_camera_info_yaml((dir / "camera.yaml").string(), source.camera);
  const auto path = dir / "dataset.yaml";
  std::ofstream out(path);
  out << "setup: " << to_string(source.setup) << "\ncamera_info: camera.yaml\n"
      << "target: {type: chessboard, cols: 9, rows: 6, square_size: 0.0236}\nviews:\n";
  out.precision(17);
  for (size_t i = 0; i < source.views.size(); ++i) {
    const auto& v = source.views[i];
    const Eigen::Isometry3d pose = faults.inverted_poses ? v.base_T_ee.inverse() : v.base_T_ee;
    const Eigen::Vector3d t = pose.translation(), r = theta_u_of(pose.linear());
    out << "  - image: " << v.image_path << "\n    translation: [" << t.x() << ", " << t.y() << ", " << t.z()
        << "]\n    rotation_vector: [" << r.x() << ", " << r.y() << ", " << r.z() << "]\n";
    if (i == 0 && !faults.extra_view_line.empty()) out << "    " << faults.extra_view_line << "\n";
  }
  return path;
}

}  // namespace gpipm::calibration::test
