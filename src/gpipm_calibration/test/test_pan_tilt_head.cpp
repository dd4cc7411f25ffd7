#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <unistd.h>

#include "gpipm_calibration/calibration_error.hpp"
#include "gpipm_calibration/pan_tilt_calibration.hpp"
#include "gpipm_calibration/pan_tilt_head.hpp"
#include "gpipm_calibration/pan_tilt_synthetic.hpp"
#include "gpipm_calibration/pose_conversions.hpp"

using namespace gpipm::calibration;

namespace {

constexpr double kDeg = M_PI / 180.0;

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const CalibrationError& e) {
    return e.what();
  }
  return "(no error)";
}

std::string temp_path(const std::string& name) {
  return "/tmp/test_pan_tilt_head_" + std::to_string(::getpid()) + "_" + name;
}

struct LinkErrors {
  double mm = 0, deg = 0;
  void add(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
    mm = std::max(mm, 1000.0 * translation_difference(a, b));
    deg = std::max(deg, rotation_difference_deg(a, b));
  }
};

LinkErrors chain_errors(const PanTiltHead& a, const PanTiltHead& b) {
  LinkErrors e;
  e.add(a.pan_T_tilt, b.pan_T_tilt);
  e.add(a.tilt_T_left, b.tilt_T_left);
  e.add(a.tilt_T_right, b.tilt_T_right);
  return e;
}

}  // namespace

TEST(PanTiltHead, CameraPoseFollowsTheChain) {
  PanTiltHead head;
  head.base_T_pan.translation() = Eigen::Vector3d(0, 0, 1);
  head.pan_T_tilt.translation() = Eigen::Vector3d(0.1, 0, 0);
  head.tilt_T_left.translation() = Eigen::Vector3d(0.2, 0.05, 0);
  // Pan 90 deg: the tilt joint is 0.1 m along base y; tilt 90 deg (about y) turns the camera's x offset downwards.
  const Eigen::Isometry3d pose = head.camera_pose(HeadCamera::left, 90 * kDeg, 90 * kDeg);
  EXPECT_TRUE(pose.translation().isApprox(Eigen::Vector3d(-0.05, 0.1, 0.8), 1e-12)) << pose.translation().transpose();
  head.pan.offset = 10 * kDeg;
  const Eigen::Isometry3d with_offset = head.camera_pose(HeadCamera::left, 80 * kDeg, 90 * kDeg);
  EXPECT_LT(translation_difference(pose, with_offset), 1e-12);
  EXPECT_LT(rotation_difference_deg(pose, with_offset), 1e-9);
  const JointPositions joints{{"head_pan", 80 * kDeg}, {"head_tilt", 90 * kDeg}, {"other", 3.0}};
  EXPECT_LT(translation_difference(head.camera_pose(HeadCamera::left, joints), with_offset), 1e-12);
}

TEST(PanTiltHead, MissingOrBadJointIsNamed) {
  PanTiltHead head;
  const std::string missing = error_of([&] { head.camera_pose(HeadCamera::right, JointPositions{{"head_pan", 0.1}}); });
  EXPECT_NE(missing.find("joint 'head_tilt' missing"), std::string::npos) << missing;
  EXPECT_NE(missing.find("have: head_pan"), std::string::npos) << missing;
  const std::string sizes = error_of([&] { head.joint_positions({"head_pan", "head_tilt"}, {0.1}); });
  EXPECT_NE(sizes.find("2 names but 1 positions"), std::string::npos) << sizes;
  const std::string nan = error_of([&] { head.joint_positions({"head_pan", "head_tilt"}, {0.1, std::nan("")}); });
  EXPECT_NE(nan.find("'head_tilt' has a non-finite position"), std::string::npos) << nan;
}

TEST(PanTiltCalibration, NoiseFreeViewsGiveTheExactChain) {
  SyntheticHeadOptions o;
  o.pixel_noise_px = 0.0;
  const SyntheticHead data = make_synthetic_head(o);
  const LinkErrors before = chain_errors(data.initial, data.truth);
  ASSERT_GT(before.mm, 5.0);  // the start really is off
  const HeadCalibrationResult r = calibrate_pan_tilt_head(data.observations, data.initial);
  const LinkErrors after = chain_errors(r.head, data.truth);
  EXPECT_LT(after.mm, 1e-4);
  EXPECT_LT(after.deg, 1e-5);
  EXPECT_LT(1000.0 * translation_difference(r.base_T_target, data.base_T_target), 1e-4);
  EXPECT_LT(r.rms_px, 1e-5);
  EXPECT_GT(r.initial_rms_px, 5.0);
  EXPECT_LT(head_reprojection_rms(data.observations, data.truth, data.base_T_target), 1e-4);
  EXPECT_GT(head_reprojection_rms(data.observations, data.initial, data.base_T_target), 5.0);
  EXPECT_EQ(r.views.size(), data.observations.views.size());
}

// The brief's figure: the chain from 24 configurations with 0.3 px corner noise, to < 1 mm and < 0.1 deg.
TEST(PanTiltCalibration, RecoversTheChainFromNoisyViews) {
  std::printf("%-5s %12s %12s %10s %10s %10s\n", "seed", "start mm", "start deg", "chain mm", "chain deg", "rms px");
  for (std::uint32_t seed = 1; seed <= 5; ++seed) {
    SyntheticHeadOptions o;
    o.seed = seed;
    o.pixel_noise_px = 0.3;
    const SyntheticHead data = make_synthetic_head(o);
    const HeadCalibrationResult r = calibrate_pan_tilt_head(data.observations, data.initial);
    const LinkErrors before = chain_errors(data.initial, data.truth), after = chain_errors(r.head, data.truth);
    std::printf("%-5u %12.3f %12.3f %10.4f %10.4f %10.4f\n", seed, before.mm, before.deg, after.mm, after.deg, r.rms_px);
    EXPECT_LT(after.mm, 1.0) << "seed " << seed;
    EXPECT_LT(after.deg, 0.1) << "seed " << seed;
    EXPECT_TRUE(r.converged) << "seed " << seed;
    // The residual is the noise, nothing more: 0.3 px per axis is 0.3 * sqrt(2) px per corner.
    EXPECT_NEAR(r.rms_px, 0.3 * std::sqrt(2.0), 0.03) << "seed " << seed;
    // Predicted camera poses at a joint configuration none of the views used: the errors of two links add up.
    for (HeadCamera c : {HeadCamera::left, HeadCamera::right}) {
      const Eigen::Isometry3d truth = data.truth.camera_pose(c, -7 * kDeg, 4 * kDeg);
      const Eigen::Isometry3d estimate = r.head.camera_pose(c, -7 * kDeg, 4 * kDeg);
      EXPECT_LT(1000.0 * translation_difference(truth, estimate), 2.0);
      EXPECT_LT(rotation_difference_deg(truth, estimate), 0.2);
    }
  }
}

// Started away from the truth also in what the views cannot observe, the chain differs from the truth by those
// conventions only: the left-right pose and the camera motion between joint configurations are still recovered.
TEST(PanTiltCalibration, GaugeFreeQuantitiesAreRecoveredFromAnyStart) {
  SyntheticHeadOptions o;
  o.perturb_unobservable = true;
  o.seed = 7;
  const SyntheticHead data = make_synthetic_head(o);
  const HeadCalibrationResult r = calibrate_pan_tilt_head(data.observations, data.initial);
  EXPECT_NEAR(r.rms_px, 0.3 * std::sqrt(2.0), 0.03);
  const auto stereo = [](const PanTiltHead& h) { return h.tilt_T_left.inverse() * h.tilt_T_right; };
  EXPECT_LT(1000.0 * translation_difference(stereo(r.head), stereo(data.truth)), 1.0);
  EXPECT_LT(rotation_difference_deg(stereo(r.head), stereo(data.truth)), 0.1);
  const double configs[][2] = {{-12, -8}, {0, 0}, {5, 9}, {14, -3}};
  for (const auto& a : configs)
    for (const auto& b : configs)
      for (HeadCamera c : {HeadCamera::left, HeadCamera::right}) {
        const auto motion = [&](const PanTiltHead& h) {
          return h.camera_pose(c, a[0] * kDeg, a[1] * kDeg).inverse() * h.camera_pose(c, b[0] * kDeg, b[1] * kDeg);
        };
        EXPECT_LT(1000.0 * translation_difference(motion(r.head), motion(data.truth)), 1.0);
        EXPECT_LT(rotation_difference_deg(motion(r.head), motion(data.truth)), 0.1);
      }
}

TEST(PanTiltCalibration, RobustLossResistsABadDetection) {
  SyntheticHeadOptions o;
  o.seed = 3;
  SyntheticHead data = make_synthetic_head(o);
  // A few corners of one view mismatched by 25 px (a mis-ordered detection).
  auto& points = data.observations.views[2].left_points;
  ASSERT_FALSE(points.empty());
  for (int k = 0; k < 6; ++k) points[k].x += 25.0f;
  HeadCalibrationOptions robust;
  robust.loss = RobustLoss::cauchy;
  const LinkErrors with_loss = chain_errors(calibrate_pan_tilt_head(data.observations, data.initial, robust).head,
                                            data.truth);
  HeadCalibrationOptions plain;
  plain.loss = RobustLoss::none;
  const LinkErrors without = chain_errors(calibrate_pan_tilt_head(data.observations, data.initial, plain).head,
                                          data.truth);
  std::printf("outliers: robust %.3f mm %.4f deg, least squares %.3f mm %.4f deg\n", with_loss.mm, with_loss.deg,
              without.mm, without.deg);
  EXPECT_LT(with_loss.mm, 1.0);
  EXPECT_LT(with_loss.deg, 0.1);
  EXPECT_LT(with_loss.mm, without.mm);
}

TEST(PanTiltCalibration, BadInputGivesClearErrors) {
  const SyntheticHead data = make_synthetic_head({});
  HeadObservations two = data.observations;
  two.views.resize(2);
  const std::string few = error_of([&] { calibrate_pan_tilt_head(two, data.initial); });
  EXPECT_NE(few.find("at least 3 joint configurations"), std::string::npos) << few;
  EXPECT_NE(few.find("got 2"), std::string::npos) << few;

  HeadObservations missing = data.observations;
  missing.views[4].joints.erase("head_tilt");
  const std::string joint = error_of([&] { calibrate_pan_tilt_head(missing, data.initial); });
  EXPECT_NE(joint.find("view 'config_5'"), std::string::npos) << joint;
  EXPECT_NE(joint.find("joint 'head_tilt' missing"), std::string::npos) << joint;

  HeadObservations short_view = data.observations;
  size_t seen_by_right = 0;
  while (short_view.views[seen_by_right].right_points.empty()) ++seen_by_right;
  short_view.views[seen_by_right].right_points.pop_back();
  const std::string count = error_of([&] { calibrate_pan_tilt_head(short_view, data.initial); });
  const size_t n = data.observations.object_points.size();
  EXPECT_NE(count.find("view '" + short_view.views[seen_by_right].name + "': right camera has " + std::to_string(n - 1) + " image points, the target has " +
                       std::to_string(n)),
            std::string::npos)
      << count;

  HeadObservations still = data.observations;
  for (auto& v : still.views) v.joints["head_pan"] = 0.1;
  const std::string motion = error_of([&] { calibrate_pan_tilt_head(still, data.initial); });
  EXPECT_NE(motion.find("joint 'head_pan' moves only 0 deg"), std::string::npos) << motion;

  HeadObservations blind = data.observations;
  for (auto& v : blind.views) v.right_points.clear();
  const std::string unseen = error_of([&] { calibrate_pan_tilt_head(blind, data.initial); });
  EXPECT_NE(unseen.find("right camera sees the target in no view"), std::string::npos) << unseen;
}

TEST(PanTiltHeadYaml, RoundTripsTheCalibratedChain) {
  const SyntheticHead data = make_synthetic_head({});
  const HeadCalibrationResult r = calibrate_pan_tilt_head(data.observations, data.initial);
  PanTiltHead head = r.head;
  head.base_frame = "torso";
  head.pan.name = "neck_pan";
  head.tilt.offset = 0.0123;
  const std::string path = temp_path("chain.yaml");
  write_pan_tilt_head_yaml(path, head, head_calibration_yaml_block(r));
  const PanTiltHead back = read_pan_tilt_head_yaml(path);
  std::remove(path.c_str());
  EXPECT_EQ(back.base_frame, "torso");
  EXPECT_EQ(back.left_camera_frame, head.left_camera_frame);
  EXPECT_EQ(back.right_camera_frame, head.right_camera_frame);
  EXPECT_EQ(back.pan.name, "neck_pan");
  EXPECT_EQ(back.tilt.name, head.tilt.name);
  EXPECT_DOUBLE_EQ(back.tilt.offset, 0.0123);
  for (HeadCamera c : {HeadCamera::left, HeadCamera::right}) {
    const Eigen::Isometry3d a = head.camera_pose(c, 0.2, -0.1), b = back.camera_pose(c, 0.2, -0.1);
    EXPECT_LT(translation_difference(a, b), 1e-9);
    EXPECT_LT(rotation_difference_deg(a, b), 1e-7);
  }
}

TEST(PanTiltHeadYaml, BadFilesNameTheFileAndKey) {
  const std::string good = pan_tilt_head_to_yaml(PanTiltHead{});
  EXPECT_NO_THROW(parse_pan_tilt_head_yaml(good, "good.yaml"));
  std::string no_link = good.substr(0, good.find("tilt_T_right:"));
  const std::string missing = error_of([&] { parse_pan_tilt_head_yaml(no_link, "head.yaml"); });
  EXPECT_NE(missing.find("head.yaml: missing key 'tilt_T_right'"), std::string::npos) << missing;
  std::string short_q = good;
  const size_t q_start = short_q.rfind("quaternion: [") + 13;
  short_q.replace(q_start, short_q.find(']', q_start) - q_start, "0, 0, 1");  // 3 elements in the last quaternion
  const std::string quaternion = error_of([&] { parse_pan_tilt_head_yaml(short_q, "head.yaml"); });
  EXPECT_NE(quaternion.find("head.yaml: tilt_T_right: 'quaternion' must be [x, y, z, w]"), std::string::npos)
      << quaternion;
  const std::string text = error_of([&] { parse_pan_tilt_head_yaml("base_frame: [unclosed", "head.yaml"); });
  EXPECT_NE(text.find("head.yaml: not valid YAML (line 1)"), std::string::npos) << text;
  const std::string bad_value = error_of([&] {
    std::string s = good;
    s.replace(s.find("offset: 0}"), 10, "offset: abc}");
    parse_pan_tilt_head_yaml(s, "head.yaml");
  });
  EXPECT_NE(bad_value.find("head.yaml: bad value (line"), std::string::npos) << bad_value;
  const std::string file = error_of([] { read_pan_tilt_head_yaml("/nonexistent/head.yaml"); });
  EXPECT_NE(file.find("/nonexistent/head.yaml: cannot open"), std::string::npos) << file;
}
