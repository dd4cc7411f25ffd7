#include "gpipm_calibration/pan_tilt_calibration.hpp"

#include <ceres/ceres.h>
#include <opencv2/calib3d.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "gpipm_calibration/calibration_error.hpp"
#include "gpipm_calibration/handeye_observations.hpp"
#include "gpipm_calibration/pose_conversions.hpp"
#include "pan_tilt_cost_function.hpp"

namespace gpipm::calibration {

namespace {

constexpr HeadCamera kCameras[] = {HeadCamera::left, HeadCamera::right};

struct ViewJoints {
  size_t view;
  double pan, tilt;
};

// The views that see the target, with their joint positions; every check of the input with a message naming it.
std::vector<ViewJoints> checked_views(const HeadObservations& obs, const PanTiltHead& head,
                                      const HeadCalibrationOptions& options) {
  if (obs.object_points.empty()) throw CalibrationError("pan/tilt head calibration: the target has no points");
  for (HeadCamera c : kCameras) {
    const CameraInfo& info = obs.camera(c);
    if (!(info.camera_matrix(0, 0) > 0) || !(info.camera_matrix(1, 1) > 0))
      throw CalibrationError("pan/tilt head calibration: " + to_string(c) + " camera has no valid intrinsics");
  }
  std::vector<ViewJoints> used;
  int seen[2] = {0, 0};
  for (size_t i = 0; i < obs.views.size(); ++i) {
    const HeadView& view = obs.views[i];
    std::pair<double, double> q;
    try {
      q = head.joint_positions(view.joints);
    } catch (const CalibrationError& e) {
      throw CalibrationError("pan/tilt head calibration: view '" + view.name + "': " + e.what());
    }
    bool any = false;
    for (HeadCamera c : kCameras) {
      const auto& points = view.points(c);
      if (points.empty()) continue;
      if (points.size() != obs.object_points.size())
        throw CalibrationError("pan/tilt head calibration: view '" + view.name + "': " + to_string(c) + " camera has " +
                               std::to_string(points.size()) + " image points, the target has " +
                               std::to_string(obs.object_points.size()));
      any = true;
      ++seen[c == HeadCamera::left ? 0 : 1];
    }
    if (any) used.push_back({i, q.first, q.second});
  }
  if (used.size() < 3)
    throw CalibrationError("pan/tilt head calibration needs at least 3 joint configurations that see the target, got " +
                           std::to_string(used.size()) + " (of " + std::to_string(obs.views.size()) + " views)");
  for (HeadCamera c : kCameras)
    if (seen[c == HeadCamera::left ? 0 : 1] == 0)
      throw CalibrationError("pan/tilt head calibration: the " + to_string(c) + " camera sees the target in no view");
  const auto range_deg = [&](auto member) {
    const auto [lo, hi] = std::minmax_element(used.begin(), used.end(),
                                              [&](const ViewJoints& a, const ViewJoints& b) { return a.*member < b.*member; });
    return ((*hi).*member - (*lo).*member) * 180.0 / M_PI;
  };
  const double pan_range = range_deg(&ViewJoints::pan), tilt_range = range_deg(&ViewJoints::tilt);
  const auto require_motion = [&](const HeadJoint& joint, double range) {
    if (range < options.min_joint_range_deg) {
      std::ostringstream m;
      m << "pan/tilt head calibration: joint '" << joint.name << "' moves only " << range
        << " deg over the views (need >= " << options.min_joint_range_deg << "): its axis is unobservable";
      throw CalibrationError(m.str());
    }
  };
  require_motion(head.pan, pan_range);
  require_motion(head.tilt, tilt_range);
  return used;
}

Eigen::Isometry3d initial_target_pose(const HeadObservations& obs, const PanTiltHead& head,
                                      const std::vector<ViewJoints>& used) {
  std::vector<Eigen::Isometry3d> estimates;
  for (const auto& u : used)
    for (HeadCamera c : kCameras) {
      const auto& points = obs.views[u.view].points(c);
      if (points.empty()) continue;
      estimates.push_back(head.camera_pose(c, u.pan, u.tilt) *
                          estimate_target_pose(obs.camera(c), obs.object_points, points));
    }
  return average_poses(estimates);
}

// Sum of squared pixel errors and the corner count of one camera in one view.
std::pair<double, size_t> squared_error(const HeadObservations& obs, const PanTiltHead& head,
                                        const Eigen::Isometry3d& base_T_target, HeadCamera c, double pan, double tilt,
                                        const std::vector<cv::Point2f>& points) {
  if (points.empty()) return {0.0, 0};
  const Eigen::Isometry3d camera_T_target = head.camera_pose(c, pan, tilt).inverse() * base_T_target;
  cv::Vec3d rvec, tvec;
  rvec_tvec_of(camera_T_target, rvec, tvec);
  std::vector<cv::Point2f> projected;
  const CameraInfo& info = obs.camera(c);
  cv::projectPoints(obs.object_points, rvec, tvec, info.camera_matrix, info.distortion_coefficients, projected);
  double sum = 0;
  for (size_t k = 0; k < points.size(); ++k) {
    const cv::Point2f d = projected[k] - points[k];
    sum += d.x * d.x + d.y * d.y;
  }
  return {sum, points.size()};
}

}  // namespace

Eigen::Isometry3d corrected_link(const Eigen::Isometry3d& nominal, const std::array<double, 6>& c) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = pose_from_theta_u(Eigen::Vector3d::Zero(), {c[0], c[1], c[2]}).linear() * nominal.linear();
  out.translation() = nominal.translation() + Eigen::Vector3d(c[3], c[4], c[5]);
  return out;
}

double head_reprojection_rms(const HeadObservations& obs, const PanTiltHead& head,
                             const Eigen::Isometry3d& base_T_target) {
  double sum = 0;
  size_t count = 0;
  for (const auto& view : obs.views) {
    const auto [pan, tilt] = head.joint_positions(view.joints);
    for (HeadCamera c : kCameras) {
      const auto [s, n] = squared_error(obs, head, base_T_target, c, pan, tilt, view.points(c));
      sum += s;
      count += n;
    }
  }
  return count ? std::sqrt(sum / static_cast<double>(count)) : 0.0;
}

namespace {

// The solver's parameter blocks: the target pose (theta-u, translation) and the corrections of the pan-tilt link
// and of each camera.
struct HeadParameters {
  std::array<double, 6> target{}, pan_tilt{}, left{}, right{};
};

// One reprojection residual per observed corner of every used view and camera; the gauge (see the header): rotation
// about / shift along the pan axis of pan_T_tilt, and about / along the tilt axis of the left camera.
void add_residuals(ceres::Problem& problem, const HeadObservations& obs, const PanTiltHead& initial,
                   const std::vector<ViewJoints>& used, const HeadCalibrationOptions& options, HeadParameters& x) {
  RefinementOptions loss_options;
  loss_options.loss = options.loss;
  loss_options.loss_scale_px = options.loss_scale_px;
  const Eigen::Isometry3d base_to_pan = initial.base_T_pan.inverse();
  for (const auto& u : used) {
    const Eigen::Isometry3d pan_frame_T_base =
        Eigen::Isometry3d(Eigen::AngleAxisd(-(u.pan + initial.pan.offset), Eigen::Vector3d::UnitZ())) * base_to_pan;
    const Eigen::Isometry3d tilt_frame_T_tilt(
        Eigen::AngleAxisd(-(u.tilt + initial.tilt.offset), Eigen::Vector3d::UnitY()));
    for (HeadCamera c : kCameras) {
      const auto& points = obs.views[u.view].points(c);
      double* correction = c == HeadCamera::left ? x.left.data() : x.right.data();
      for (size_t k = 0; k < points.size(); ++k) {
        const detail::HeadReprojectionCost cost(pan_frame_T_base, initial.pan_T_tilt, tilt_frame_T_tilt,
                                                initial.tilt_T_camera(c), obs.object_points[k], points[k],
                                                obs.camera(c));
        problem.AddResidualBlock(detail::HeadReprojectionCost::create(cost), make_loss_function(loss_options),
                                 x.target.data(), x.pan_tilt.data(), correction);
      }
    }
  }
  problem.SetManifold(x.pan_tilt.data(), new ceres::SubsetManifold(6, {2, 5}));
  problem.SetManifold(x.left.data(), new ceres::SubsetManifold(6, {1, 4}));
}

ceres::Solver::Summary solve(ceres::Problem& problem, const HeadCalibrationOptions& options) {
  ceres::Solver::Options solver;
  solver.linear_solver_type = ceres::DENSE_QR;  // 22 free parameters
  solver.max_num_iterations = options.max_iterations;
  solver.function_tolerance = 1e-12;
  solver.gradient_tolerance = 1e-12;
  solver.parameter_tolerance = 1e-12;
  solver.num_threads = 1;
  solver.minimizer_progress_to_stdout = options.verbose;
  solver.logging_type = options.verbose ? ceres::PER_MINIMIZER_ITERATION : ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(solver, &problem, &summary);
  if (summary.termination_type == ceres::FAILURE)
    throw CalibrationError("pan/tilt head calibration: the solver failed: " + summary.message);
  return summary;
}

// Each used view's RMS per camera after the fit, and the RMS over all of them before and after.
void report_errors(const HeadObservations& obs, const PanTiltHead& initial, const Eigen::Isometry3d& target0,
                   const std::vector<ViewJoints>& used, HeadCalibrationResult& result) {
  double sum0 = 0, sum = 0;
  size_t count = 0;
  for (const auto& u : used) {
    HeadViewError e;
    e.name = obs.views[u.view].name;
    for (HeadCamera c : kCameras) {
      const auto& points = obs.views[u.view].points(c);
      const auto [s0, n] = squared_error(obs, initial, target0, c, u.pan, u.tilt, points);
      const auto [s, n1] = squared_error(obs, result.head, result.base_T_target, c, u.pan, u.tilt, points);
      (void)n1;
      sum0 += s0;
      sum += s;
      count += n;
      const double rms = n ? std::sqrt(s / static_cast<double>(n)) : -1.0;
      (c == HeadCamera::left ? e.left_rms_px : e.right_rms_px) = rms;
    }
    result.views.push_back(e);
  }
  result.initial_rms_px = std::sqrt(sum0 / static_cast<double>(count));
  result.rms_px = std::sqrt(sum / static_cast<double>(count));
}

}  // namespace

HeadCalibrationResult calibrate_pan_tilt_head(const HeadObservations& obs, const PanTiltHead& initial,
                                              const HeadCalibrationOptions& options) {
  const std::vector<ViewJoints> used = checked_views(obs, initial, options);
  const Eigen::Isometry3d target0 = initial_target_pose(obs, initial, used);
  HeadParameters x;
  const Eigen::Vector3d r0 = theta_u_of(target0.linear());
  for (int i = 0; i < 3; ++i) {
    x.target[i] = r0[i];
    x.target[3 + i] = target0.translation()[i];
  }
  ceres::Problem problem;
  add_residuals(problem, obs, initial, used, options, x);
  const ceres::Solver::Summary summary = solve(problem, options);
  HeadCalibrationResult result;
  result.head = initial;
  result.head.pan_T_tilt = corrected_link(initial.pan_T_tilt, x.pan_tilt);
  result.head.tilt_T_left = corrected_link(initial.tilt_T_left, x.left);
  result.head.tilt_T_right = corrected_link(initial.tilt_T_right, x.right);
  result.base_T_target =
      pose_from_theta_u({x.target[3], x.target[4], x.target[5]}, {x.target[0], x.target[1], x.target[2]});
  result.iterations = static_cast<int>(summary.iterations.size());
  result.converged = summary.termination_type == ceres::CONVERGENCE;
  report_errors(obs, initial, target0, used, result);
  return result;
}

std::string head_calibration_yaml_block(const HeadCalibrationResult& result) {
  std::ostringstream out;
  out << std::setprecision(9);
  const Eigen::Quaterniond q(result.base_T_target.linear());
  const Eigen::Vector3d t = result.base_T_target.translation();
  out << "calibration:\n  reprojection_rms_px: " << result.rms_px << "\n  initial_rms_px: " << result.initial_rms_px
      << "\n  iterations: " << result.iterations << "\n  converged: " << (result.converged ? "true" : "false")
      << "\n  base_T_target:\n    translation: [" << t.x() << ", " << t.y() << ", " << t.z()
      << "]\n    quaternion: [" << q.x() << ", " << q.y() << ", " << q.z() << ", " << q.w() << "]\n  views:\n";
  for (const auto& v : result.views)
    out << "    - {name: \"" << v.name << "\", left_rms_px: " << v.left_rms_px << ", right_rms_px: " << v.right_rms_px
        << "}\n";
  return out.str();
}

}  // namespace gpipm::calibration
