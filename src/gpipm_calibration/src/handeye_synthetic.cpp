#include "gpipm_calibration/handeye_synthetic.hpp"

#include <opencv2/calib3d.hpp>

#include <random>

#include "gpipm_calibration/calibration_target.hpp"
#include "gpipm_calibration/handeye_motions.hpp"
#include "gpipm_calibration/pose_conversions.hpp"

namespace gpipm::calibration {

SyntheticHandEye make_synthetic_handeye(const SyntheticHandEyeOptions& o) {
  std::mt19937 rng(o.seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  SyntheticHandEye s;
  auto& obs = s.observations;
  obs.setup = o.setup;
  obs.camera.image_width = 640;
  obs.camera.image_height = 480;
  obs.camera.camera_name = "synthetic";
  obs.camera.camera_matrix = cv::Matx33d(610, 0, 321, 0, 612, 242, 0, 0, 1);
  obs.camera.distortion_coefficients = (cv::Mat_<double>(1, 5) << -0.05, 0.02, 0.0, 0.0, 0.0);
  obs.camera.set_monocular_projection();
  s.X_true = pose_from_theta_u({0.03, -0.05, 0.07}, {0.1, -0.2, 1.4});
  s.W_true = o.setup == HandEyeSetup::eye_in_hand ? pose_from_theta_u({0.5, 0.1, 0.02}, {3.0, 0.2, 0.1})
                                                  : pose_from_theta_u({0.02, 0.01, 0.08}, {0.05, 0.1, 0.3});
  const CalibrationTarget board{TargetType::chessboard, 9, 6, 0.025};
  const auto object = board.object_points();
  const Eigen::Vector3d centre(0.1, 0.0625, 0);
  for (int i = 0; i < o.views; ++i) {
    // Camera looking at the board centre from ~0.45 m, tilted up to ~30 deg, rolled freely.
    const Eigen::Vector3d tilt(0.5 * uniform(rng), 0.5 * uniform(rng), 1.2 * uniform(rng));
    Eigen::Isometry3d c = pose_from_theta_u(Eigen::Vector3d::Zero(), tilt);  // camera_T_target rotation
    c.translation() = Eigen::Vector3d(0.04 * uniform(rng), 0.04 * uniform(rng), 0.4 + 0.1 * uniform(rng)) -
                      c.linear() * centre;
    // G_i X C_i = W  =>  G_i = W C_i^-1 X^-1, then the robot pose from G_i.
    const Eigen::Isometry3d g = s.W_true * c.inverse() * s.X_true.inverse();
    Eigen::Isometry3d base_T_ee = o.setup == HandEyeSetup::eye_in_hand ? g : g.inverse();
    cv::Vec3d rvec, tvec;
    rvec_tvec_of(c, rvec, tvec);
    std::vector<cv::Point2f> image;
    cv::projectPoints(object, rvec, tvec, obs.camera.camera_matrix, obs.camera.distortion_coefficients, image);
    for (auto& p : image) {
      p.x += static_cast<float>(o.pixel_noise_px * gauss(rng));
      p.y += static_cast<float>(o.pixel_noise_px * gauss(rng));
    }
    const double rn = o.robot_rotation_noise_deg * M_PI / 180.0, tn = o.robot_translation_noise_mm / 1000.0;
    const Eigen::Isometry3d noise =
        pose_from_theta_u({tn * gauss(rng), tn * gauss(rng), tn * gauss(rng)}, {rn * gauss(rng), rn * gauss(rng), rn * gauss(rng)});
    base_T_ee = base_T_ee * noise;
    HandEyeObservation view{"synthetic_" + std::to_string(i + 1), base_T_ee, object, image, Eigen::Isometry3d::Identity()};
    view.camera_T_target = estimate_target_pose(obs.camera, view.object_points, view.image_points);
    obs.views.push_back(std::move(view));
  }
  return s;
}

}  // namespace gpipm::calibration
