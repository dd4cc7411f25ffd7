#include "gpipm_calibration/handeye_calibration.hpp"

#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "gpipm_calibration/calibration_error.hpp"
#include "gpipm_calibration/handeye_pose_direction.hpp"
#include "gpipm_calibration/pose_conversions.hpp"

namespace gpipm::calibration {

HandEyeResult calibrate_handeye(const HandEyeObservations& input, const MotionFilter& filter,
                                const RefinementOptions& options, const ViewRejection& rejection) {
  HandEyeResult result;
  result.setup = input.setup;
  ViewScreening screening = reject_handeye_views(input, rejection);
  result.rejected = std::move(screening.rejected);
  result.observations = std::move(screening.kept);
  const HandEyeObservations& obs = result.observations;
  result.motions = select_motions(obs, filter);
  const HandEyeEstimate start = best_linear_estimate(obs, result.motions, &result.linear);
  check_robot_pose_direction(obs, filter, start.rms_px);
  result.start_method = start.method;
  result.refined = refine_handeye(obs, start, options);
  // Never report a refinement that fits the corners worse than where it started.
  result.refinement_worse = result.refined.estimate.rms_px > start.rms_px;
  result.chosen = result.refinement_worse ? start : result.refined.estimate;
  return result;
}

std::string choice_summary(const HandEyeResult& r) {
  char text[200];
  if (r.refinement_worse)
    std::snprintf(text, sizeof text, "%s (%.3f px): the Ceres refinement (%.3f px) is worse than its start, not used",
                  r.chosen.method.c_str(), r.chosen.rms_px, r.refined.estimate.rms_px);
  else
    std::snprintf(text, sizeof text, "ceres (%.3f px; its start %s %.3f px)", r.chosen.rms_px,
                  r.start_method.c_str(), r.refined.initial_rms_px);
  return text;
}

std::pair<std::string, std::string> x_frames(HandEyeSetup setup) {
  return setup == HandEyeSetup::eye_in_hand ? std::pair<std::string, std::string>{"ee", "camera"}
                                            : std::pair<std::string, std::string>{"base", "camera"};
}

std::pair<std::string, std::string> w_frames(HandEyeSetup setup) {
  return setup == HandEyeSetup::eye_in_hand ? std::pair<std::string, std::string>{"base", "target"}
                                            : std::pair<std::string, std::string>{"ee", "target"};
}

namespace {

void write_pose(std::ostream& out, const std::string& indent, const Eigen::Isometry3d& pose) {
  const Eigen::Quaterniond q(pose.linear());
  const Eigen::Vector3d r = theta_u_of(pose.linear());
  const Eigen::Vector3d t = pose.translation();
  out << indent << "translation: [" << t.x() << ", " << t.y() << ", " << t.z() << "]\n"
      << indent << "quaternion: [" << q.x() << ", " << q.y() << ", " << q.z() << ", " << q.w() << "]  # x y z w\n"
      << indent << "rotation_vector: [" << r.x() << ", " << r.y() << ", " << r.z() << "]\n";
}

}  // namespace

std::string handeye_result_to_yaml(const HandEyeResult& result) {
  std::ostringstream out;
  out << std::setprecision(12);
  const auto [xp, xc] = x_frames(result.setup);
  const auto [wp, wc] = w_frames(result.setup);
  const auto& r = result.refined;
  out << "setup: " << to_string(result.setup) << "\n"
      << "method: " << result.chosen.method << "  # " << choice_summary(result) << "\n"
      << "refinement_worse_than_start: " << (result.refinement_worse ? "true" : "false") << "\n"
      << "parent_frame: " << xp << "\nchild_frame: " << xc << "\n";
  write_pose(out, "", result.chosen.X);
  out << "reprojection_rms_px: " << result.chosen.rms_px << "\nrefined_rms_px: " << r.estimate.rms_px
      << "\ninitial_rms_px: " << r.initial_rms_px
      << "\ncorrected_rms_px: " << r.corrected_rms_px << "  # with the estimated robot pose corrections\n"
      << "max_robot_correction: {mm: " << r.max_correction_mm << ", deg: " << r.max_correction_deg << "}\n";
  out << "covariance:  # of the Ceres refinement, 6x6 row-major, [theta-u rad (3), translation m (3)], scaled by sigma^2\n"
      << "  available: " << (r.has_covariance ? "true" : "false") << "\n  sigma_px: " << r.sigma_px << "\n  data: [";
  for (int i = 0; i < 36; ++i) out << (i ? ", " : "") << r.covariance_x(i / 6, i % 6);
  out << "]\n";
  const Eigen::Vector3d sr = rotation_std_deg(r.covariance_x), st = translation_std_mm(r.covariance_x);
  out << "  std_rotation_deg: [" << sr.x() << ", " << sr.y() << ", " << sr.z() << "]\n"
      << "  std_translation_mm: [" << st.x() << ", " << st.y() << ", " << st.z() << "]\n";
  out << "target:\n  parent_frame: " << wp << "\n  child_frame: " << wc << "\n";
  write_pose(out, "  ", result.chosen.W);
  out << "rejected_views:";
  if (result.rejected.empty()) out << " []";
  for (const auto& v : result.rejected) out << "\n  - {name: \"" << v.name << "\", rms_px: " << v.rms_px << "}";
  out << "\nmotions: {used: " << result.motions.used.size() << ", dropped: " << result.motions.dropped.size()
      << ", axis_spread_deg: " << result.motions.axis_spread_deg << "}\n";
  out << "linear:\n";
  for (const auto& e : result.linear) {
    out << "  - method: " << e.method << "\n    reprojection_rms_px: " << e.rms_px << "\n";
    write_pose(out, "    ", e.X);
  }
  return out.str();
}

void write_handeye_yaml(const std::string& path, const HandEyeResult& result) {
  std::ofstream out(path);
  if (!out) throw CalibrationError(path + ": cannot write hand-eye result");
  out << handeye_result_to_yaml(result);
  if (!out) throw CalibrationError(path + ": write failed");
}

namespace {

Eigen::Isometry3d read_pose(const YAML::Node& node, const std::string& where) {
  const YAML::Node t = node["translation"], q = node["quaternion"];
  if (!t || !t.IsSequence() || t.size() != 3) throw CalibrationError(where + ": missing or bad 'translation' [x, y, z]");
  if (!q || !q.IsSequence() || q.size() != 4) throw CalibrationError(where + ": missing or bad 'quaternion' [x, y, z, w]");
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = Eigen::Quaterniond(q[3].as<double>(), q[0].as<double>(), q[1].as<double>(), q[2].as<double>())
                      .normalized()
                      .toRotationMatrix();
  pose.translation() = Eigen::Vector3d(t[0].as<double>(), t[1].as<double>(), t[2].as<double>());
  return pose;
}

}  // namespace

HandEyeTransforms read_handeye_result_yaml(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw CalibrationError(path + ": cannot open hand-eye result");
  } catch (const YAML::Exception& e) {
    throw CalibrationError(path + ": not valid YAML (line " + std::to_string(e.mark.line + 1) + "): " + e.msg);
  }
  try {
    HandEyeTransforms out;
    if (!root["setup"]) throw CalibrationError(path + ": missing key 'setup'");
    out.setup = parse_handeye_setup(root["setup"].as<std::string>());
    out.X = read_pose(root, path);
    if (!root["target"]) throw CalibrationError(path + ": missing key 'target'");
    out.W = read_pose(root["target"], path + ": target");
    return out;
  } catch (const YAML::Exception& e) {
    throw CalibrationError(path + ": bad value (line " + std::to_string(e.mark.line + 1) + "): " + e.msg);
  }
}

}  // namespace gpipm::calibration
