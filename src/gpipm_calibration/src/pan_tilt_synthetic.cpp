#include "gpipm_calibration/pan_tilt_synthetic.hpp"

#include <opencv2/calib3d.hpp>

#include <random>

#include "gpipm_calibration/calibration_error.hpp"
#include "gpipm_calibration/calibration_target.hpp"
#include "gpipm_calibration/pose_conversions.hpp"

namespace gpipm::calibration {

namespace {

constexpr double kDeg = M_PI / 180.0;

CameraInfo synthetic_camera(const std::string& name, double fx, double fy, double cx, double cy) {
  CameraInfo c;
  c.image_width = 640;
  c.image_height = 480;
  c.camera_name = name;
  c.camera_matrix = cv::Matx33d(fx, 0, cx, 0, fy, cy, 0, 0, 1);
  c.distortion_coefficients = (cv::Mat_<double>(1, 5) << -0.04, 0.01, 0.0, 0.0, 0.0);
  c.set_monocular_projection();
  return c;
}

// Projected corners, or empty when one of them falls outside the image (a detector needs the whole board).
std::vector<cv::Point2f> visible_projection(const CameraInfo& camera, const Eigen::Isometry3d& camera_T_target,
                                            const std::vector<cv::Point3f>& object) {
  for (const auto& p : object) {
    const Eigen::Vector3d pc = camera_T_target * Eigen::Vector3d(p.x, p.y, p.z);
    if (pc.z() < 0.1) return {};
  }
  cv::Vec3d rvec, tvec;
  rvec_tvec_of(camera_T_target, rvec, tvec);
  std::vector<cv::Point2f> image;
  cv::projectPoints(object, rvec, tvec, camera.camera_matrix, camera.distortion_coefficients, image);
  const float margin = 15.0f;
  for (const auto& p : image)
    if (p.x < margin || p.y < margin || p.x > camera.image_width - margin || p.y > camera.image_height - margin)
      return {};
  return image;
}

}  // namespace

SyntheticHead make_synthetic_head(const SyntheticHeadOptions& o) {
  std::mt19937 rng(o.seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  SyntheticHead s;
  PanTiltHead& truth = s.truth;
  truth.base_T_pan = pose_from_theta_u({0.05, 0.0, 0.40}, {0.0, 0.0, 0.02});
  truth.pan_T_tilt = pose_from_theta_u({0.03, 0.004, 0.08}, {0.01, -0.015, 0.02});
  // Optical frames: z_camera = x_tilt (forward), x_camera = -y_tilt (right), y_camera = -z_tilt (down).
  Eigen::Matrix3d optical;
  optical << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  Eigen::Isometry3d left = Eigen::Isometry3d::Identity(), right = Eigen::Isometry3d::Identity();
  left.linear() = Eigen::AngleAxisd(0.01, Eigen::Vector3d(0.3, 1, 0.2).normalized()).toRotationMatrix() * optical;
  left.translation() = Eigen::Vector3d(0.06, 0.062, 0.05);
  right.linear() = Eigen::AngleAxisd(0.015, Eigen::Vector3d(-0.2, 1, 0.4).normalized()).toRotationMatrix() * optical;
  right.translation() = Eigen::Vector3d(0.058, -0.058, 0.052);
  truth.tilt_T_left = left;
  truth.tilt_T_right = right;

  auto& obs = s.observations;
  obs.left_camera = synthetic_camera("left", 600, 601, 322, 238);
  obs.right_camera = synthetic_camera("right", 605, 603, 318, 243);
  obs.object_points = o.target.object_points();
  // The board ahead of the head facing it (board x = -y_base, y = -z_base), turned a little.
  Eigen::Matrix3d board;
  board << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  board = Eigen::AngleAxisd(o.target_turn_deg * kDeg, Eigen::Vector3d(0.2, 1, 0.5).normalized()).toRotationMatrix() * board;
  s.base_T_target.linear() = board;
  s.base_T_target.translation() = Eigen::Vector3d(truth.base_T_pan.translation().x() + o.target_distance_m, 0.0, 0.48) - board * Eigen::Vector3d(0.5 * (o.target.cols - 1) * o.target.square_size,
                                        0.5 * (o.target.rows - 1) * o.target.square_size, 0.0);

  const int max_attempts = 200 * o.configurations;
  for (int attempt = 0; attempt < max_attempts && static_cast<int>(obs.views.size()) < o.configurations; ++attempt) {
    const double pan = o.pan_range_deg * kDeg * uniform(rng), tilt = o.tilt_range_deg * kDeg * uniform(rng);
    HeadView view;
    view.name = "config_" + std::to_string(obs.views.size() + 1);
    view.joints = {{truth.pan.name, pan}, {truth.tilt.name, tilt}};
    for (HeadCamera c : {HeadCamera::left, HeadCamera::right}) {
      const Eigen::Isometry3d camera_T_target = truth.camera_pose(c, pan, tilt).inverse() * s.base_T_target;
      auto points = visible_projection(obs.camera(c), camera_T_target, obs.object_points);
      for (auto& p : points) {
        p.x += static_cast<float>(o.pixel_noise_px * gauss(rng));
        p.y += static_cast<float>(o.pixel_noise_px * gauss(rng));
      }
      (c == HeadCamera::left ? view.left_points : view.right_points) = std::move(points);
    }
    if (view.left_points.empty() && view.right_points.empty()) continue;
    obs.views.push_back(std::move(view));
  }
  if (static_cast<int>(obs.views.size()) < o.configurations)
    throw CalibrationError("make_synthetic_head: could place only " + std::to_string(obs.views.size()) + " of " +
                           std::to_string(o.configurations) + " configurations with the target in view");

  // Initial chain: corrections (Exp(w) R, t + v) in the parent frame (as the calibration parameterises them), zero
  // in the unobservable components unless asked for.
  const auto perturbation = [&](std::initializer_list<int> held) {
    double c[6];
    for (int i = 0; i < 3; ++i) c[i] = o.initial_error_deg * kDeg * uniform(rng);
    for (int i = 3; i < 6; ++i) c[i] = o.initial_error_mm / 1000.0 * uniform(rng);
    if (!o.perturb_unobservable)
      for (int i : held) c[i] = 0;
    return std::array<double, 6>{c[0], c[1], c[2], c[3], c[4], c[5]};
  };
  s.initial = truth;
  s.initial.pan_T_tilt = corrected_link(truth.pan_T_tilt, perturbation({2, 5}));
  s.initial.tilt_T_left = corrected_link(truth.tilt_T_left, perturbation({1, 4}));
  s.initial.tilt_T_right = corrected_link(truth.tilt_T_right, perturbation({}));
  if (o.perturb_unobservable) {
    s.initial.pan.offset = o.initial_error_deg * kDeg * uniform(rng);
    s.initial.tilt.offset = o.initial_error_deg * kDeg * uniform(rng);
  }
  return s;
}

}  // namespace gpipm::calibration
