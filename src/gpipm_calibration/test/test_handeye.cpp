#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "gpipm_calibration/apriltag_detector.hpp"
#include "gpipm_calibration/calibration_error.hpp"
#include "gpipm_calibration/handeye_calibration.hpp"
#include "gpipm_calibration/handeye_evaluation.hpp"
#include "gpipm_calibration/camera_info_yaml.hpp"
#include "gpipm_calibration/nearest_name.hpp"
#include "gpipm_calibration/pose_conversions.hpp"
#include "handeye_yaml_dataset.hpp"
#include "test_data.hpp"

using namespace gpipm::calibration;

TEST(HandEyeVisp, ReadsTheEyeInHandLayout) {
  GPIPM_REQUIRE_DATA(test::eye_in_hand_dir());
  const HandEyeDataset data = read_visp_dataset(test::eye_in_hand_dir().string());
  EXPECT_EQ(data.setup, HandEyeSetup::eye_in_hand);
  ASSERT_EQ(data.views.size(), 8u);
  ASSERT_TRUE(data.target.board.has_value());
  EXPECT_EQ(data.target.board->cols, 9);
  EXPECT_EQ(data.target.board->rows, 6);
  EXPECT_DOUBLE_EQ(data.target.board->square_size, 0.0236);
  EXPECT_NEAR(data.camera.camera_matrix(0, 0), 607.593, 1e-3);
  EXPECT_NEAR(data.camera.camera_matrix(1, 2), 243.255, 1e-3);
  // franka_pose_rPe_1.yaml: t = (0.335091, -0.0321497, 0.30857), theta-u = (-3.01226, 0.0236777, -0.451343).
  EXPECT_NEAR(data.views[0].base_T_ee.translation().x(), 0.335091, 1e-9);
  EXPECT_NEAR(theta_u_of(data.views[0].base_T_ee.linear()).norm(),
              Eigen::Vector3d(-3.01226, 0.0236777, -0.451343).norm(), 1e-6);
}

TEST(HandEyeVisp, EyeInHandMethodsAgreeAndRefinementLowersTheError) {
  GPIPM_REQUIRE_DATA(test::eye_in_hand_dir());
  const HandEyeObservations obs = detect_handeye_observations(read_visp_dataset(test::eye_in_hand_dir().string()));
  ASSERT_EQ(obs.views.size(), 8u) << "the chessboard is in every image";
  const HandEyeResult r = calibrate_handeye(obs);
  const auto& refined = r.refined.estimate;
  for (const auto& e : r.linear) {
    std::printf("%-11s X t = [%.4f %.4f %.4f] m, r = %.3f deg from refined, %.2f mm; rms %.3f px\n",
                e.method.c_str(), e.X.translation().x(), e.X.translation().y(), e.X.translation().z(),
                rotation_difference_deg(e.X, refined.X), translation_difference(e.X, refined.X) * 1000, e.rms_px);
    EXPECT_LT(rotation_difference_deg(e.X, refined.X), 1.0) << e.method;
    EXPECT_LT(translation_difference(e.X, refined.X) * 1000.0, 5.0) << e.method;
    // With the robot pose corrections the model explains the corners better than any linear chain.
    EXPECT_LT(r.refined.corrected_rms_px, e.rms_px) << e.method;
  }
  std::printf("ceres       X t = [%.4f %.4f %.4f] m; rms %.3f px (from %.3f)\n", refined.X.translation().x(),
              refined.X.translation().y(), refined.X.translation().z(), refined.rms_px, r.refined.initial_rms_px);
  std::printf("corrected rms %.3f px, robot corrections up to %.2f mm / %.3f deg\n", r.refined.corrected_rms_px,
              r.refined.max_correction_mm, r.refined.max_correction_deg);
  EXPECT_LT(r.refined.corrected_rms_px, 1.0);
  // Taking the robot as exact, the refinement minimises exactly the chain's reprojection error: it must go down.
  RefinementOptions exact;
  exact.robot_rotation_sigma_deg = exact.robot_translation_sigma_mm = 0;
  const HandEyeResult rigid = calibrate_handeye(obs, {}, exact);
  for (const auto& e : rigid.linear) EXPECT_LT(rigid.refined.estimate.rms_px, e.rms_px) << e.method;
  std::printf("robot taken as exact: chain rms %.3f px, X %.3f deg / %.2f mm from the default refinement\n",
              rigid.refined.estimate.rms_px, rotation_difference_deg(rigid.refined.estimate.X, refined.X),
              translation_difference(rigid.refined.estimate.X, refined.X) * 1000);
  ASSERT_TRUE(r.refined.has_covariance);
  const Eigen::Vector3d st = translation_std_mm(r.refined.covariance_x), sr = rotation_std_deg(r.refined.covariance_x);
  std::printf("std translation [%.3f %.3f %.3f] mm, rotation [%.4f %.4f %.4f] deg\n", st.x(), st.y(), st.z(), sr.x(),
              sr.y(), sr.z());
  EXPECT_LT(st.maxCoeff(), 5.0);
  EXPECT_LT(sr.maxCoeff(), 1.0);
  // A camera on a Panda's hand sits within ~20 cm of the flange.
  EXPECT_LT(refined.X.translation().norm(), 0.2);
  const TargetSpread spread = target_pose_spread(obs, refined.X);
  std::printf("target spread in base: mean %.2f mm / %.3f deg, max %.2f mm / %.3f deg\n", spread.mean_translation_mm,
              spread.mean_rotation_deg, spread.max_translation_mm, spread.max_rotation_deg);
  EXPECT_LT(spread.max_translation_mm, 10.0);
  const ErrorTable table = evaluate_handeye(obs, refined.X, refined.W);
  std::printf("%s", format_error_table(table, "eye-in-hand corners through the chain").c_str());
  EXPECT_LT(table.overall.rmse, 10.0);
}

TEST(HandEyeVisp, EyeToHandWithAprilTag) {
  GPIPM_REQUIRE_DATA(test::eye_to_hand_dir());
  if (!apriltag_available()) GTEST_SKIP() << "built without libapriltag";
  const HandEyeDataset data = read_visp_dataset(test::eye_to_hand_dir().string());
  EXPECT_EQ(data.setup, HandEyeSetup::eye_to_hand);
  ASSERT_TRUE(data.target.apriltag.has_value());
  EXPECT_EQ(data.target.apriltag->family, "tag36h11");
  EXPECT_DOUBLE_EQ(data.target.apriltag->size, 0.048);
  const HandEyeObservations obs = detect_handeye_observations(data);
  ASSERT_GE(obs.views.size(), 6u);
  const HandEyeResult r = calibrate_handeye(obs);
  const auto& refined = r.refined.estimate;
  for (const auto& e : r.linear) {
    std::printf("%-11s X t = [%.4f %.4f %.4f] m, %.3f deg / %.2f mm from refined; rms %.3f px\n", e.method.c_str(),
                e.X.translation().x(), e.X.translation().y(), e.X.translation().z(),
                rotation_difference_deg(e.X, refined.X), translation_difference(e.X, refined.X) * 1000, e.rms_px);
    // OpenCV 4.6's Daniilidis fails on this recording (thousands of px); the refinement starts from the best one.
    if (e.method == "daniilidis") continue;
    EXPECT_LT(rotation_difference_deg(e.X, refined.X), 3.0) << e.method;
    EXPECT_LT(translation_difference(e.X, refined.X) * 1000.0, 30.0) << e.method;
    EXPECT_LT(r.refined.corrected_rms_px, e.rms_px) << e.method;
  }
  std::printf("ceres       X t = [%.4f %.4f %.4f] m; rms %.3f px\n", refined.X.translation().x(),
              refined.X.translation().y(), refined.X.translation().z(), refined.rms_px);
  // The tag sits on the flange: a few cm from the end effector.
  EXPECT_LT(refined.W.translation().norm(), 0.25);
  const TargetSpread spread = target_pose_spread(obs, refined.X);
  std::printf("target spread on ee: mean %.2f mm / %.3f deg, max %.2f mm / %.3f deg\n", spread.mean_translation_mm,
              spread.mean_rotation_deg, spread.max_translation_mm, spread.max_rotation_deg);
}

TEST(HandEyeDatasetYaml, OwnLayoutAndItsErrors) {
  GPIPM_REQUIRE_DATA(test::eye_in_hand_dir());
  const HandEyeDataset visp = read_visp_dataset(test::eye_in_hand_dir().string());
  const auto dir = test::temp_path("handeye_dataset");
  test::write_yaml_dataset(visp, dir);
  const HandEyeDataset own = read_handeye_yaml((dir / "dataset.yaml").string());
  ASSERT_EQ(own.views.size(), visp.views.size());
  for (size_t i = 0; i < own.views.size(); ++i)
    EXPECT_LT(translation_difference(own.views[i].base_T_ee, visp.views[i].base_T_ee), 1e-12);
  const HandEyeResult a = calibrate_handeye(detect_handeye_observations(own));
  const HandEyeResult b = calibrate_handeye(detect_handeye_observations(visp));
  EXPECT_LT(translation_difference(a.refined.estimate.X, b.refined.estimate.X), 1e-9);

  {
    std::ofstream out(dir / "broken.yaml");
    out << "setup: eye_in_hand\ncamera_info: camera.yaml\ntarget: {type: chessboard, cols: 9, rows: 6, "
           "square_size: 0.0236}\nviews:\n  - image: x.png\n    translation: [1, 2]\n";
  }
  try {
    read_handeye_yaml((dir / "broken.yaml").string());
    FAIL() << "bad translation accepted";
  } catch (const CalibrationError& e) {
    EXPECT_NE(std::string(e.what()).find("views[0].translation: expected a list of 3 numbers"), std::string::npos)
        << e.what();
  }
  { std::ofstream(dir / "pose.yaml") << "rows: 6\ncols: 1\ndata:\n  - [0.1]\n  - [oops\n"; }
  try {
    read_visp_pose((dir / "pose.yaml").string());
    FAIL() << "unparsable pose accepted";
  } catch (const CalibrationError& e) {
    EXPECT_NE(std::string(e.what()).find("pose.yaml: not valid YAML"), std::string::npos) << e.what();
  }
  { std::ofstream(dir / "short.yaml") << "rows: 6\ncols: 1\ndata:\n  - [0.1]\n"; }
  EXPECT_THROW(read_visp_pose((dir / "short.yaml").string()), CalibrationError);
  std::filesystem::remove_all(dir);
}

namespace {

HandEyeObservations eye_in_hand_observations() {
  return detect_handeye_observations(read_visp_dataset(test::eye_in_hand_dir().string()));
}

}  // namespace

TEST(HandEyeChecks, BadViewIsRejectedByTheIntrinsicRuleAndListed) {
  GPIPM_REQUIRE_DATA(test::eye_in_hand_dir());
  HandEyeObservations obs = eye_in_hand_observations();
  // Two rows of corners swapped in one view (a mis-ordered detection); its PnP pose follows the bad corners.
  auto& bad = obs.views[3];
  for (size_t c = 0; c < 9; ++c) std::swap(bad.image_points[c], bad.image_points[9 + c]);
  bad.camera_T_target = estimate_target_pose(obs.camera, bad.object_points, bad.image_points);
  const HandEyeResult r = calibrate_handeye(obs);
  ASSERT_EQ(r.rejected.size(), 1u);
  EXPECT_EQ(r.rejected[0].name, bad.name);
  EXPECT_GT(r.rejected[0].rms_px, 2.0);
  EXPECT_EQ(r.observations.views.size(), obs.views.size() - 1);
  // The 3D errors are those of a clean recording (about 5 mm here), not the bad view's.
  const ErrorTable table = evaluate_handeye(r.observations, r.chosen.X, r.chosen.W);
  EXPECT_LT(table.overall.max, 10.0);
  EXPECT_NE(handeye_result_to_yaml(r).find(bad.name), std::string::npos) << "the YAML lists the rejected view";
  // The clean recording keeps every view.
  EXPECT_TRUE(calibrate_handeye(eye_in_hand_observations()).rejected.empty());
}

TEST(HandEyeChecks, InvertedRobotPosesAreAnErrorNamingTheDataset) {
  GPIPM_REQUIRE_DATA(test::eye_in_hand_dir());
  HandEyeObservations obs = eye_in_hand_observations();
  for (auto& v : obs.views) v.base_T_ee = v.base_T_ee.inverse();
  const std::string message = test::error_of([&] { calibrate_handeye(obs); });
  EXPECT_NE(message.find(test::eye_in_hand_dir().string()), std::string::npos) << message;
  EXPECT_NE(message.find("ee_T_base"), std::string::npos) << message;
}

TEST(HandEyeChecks, TheChosenResultIsNeverWorseThanTheStart) {
  GPIPM_REQUIRE_DATA(test::eye_in_hand_dir());
  for (const auto& dir : {test::eye_in_hand_dir(), test::eye_to_hand_dir()}) {
    if (dir == test::eye_to_hand_dir() && !apriltag_available()) continue;
    const HandEyeResult r = calibrate_handeye(detect_handeye_observations(read_visp_dataset(dir.string())));
    double start = 1e300;
    for (const auto& e : r.linear) start = std::min(start, e.rms_px);
    std::printf("%s: refined %.3f px, start %.3f px, chosen %s\n", dir.filename().c_str(), r.refined.estimate.rms_px,
                start, choice_summary(r).c_str());
    EXPECT_LE(r.chosen.rms_px, start + 1e-9) << dir;
    EXPECT_LE(r.chosen.rms_px, r.refined.estimate.rms_px + 1e-9) << dir;
    EXPECT_EQ(r.refinement_worse, r.refined.estimate.rms_px > start) << dir;
    // The file says which estimate it holds, and holds that one.
    const std::string yaml = handeye_result_to_yaml(r);
    EXPECT_NE(yaml.find("method: " + r.chosen.method), std::string::npos) << yaml;
    const auto path = test::temp_path("chosen.yaml");
    write_handeye_yaml(path.string(), r);
    EXPECT_LT(translation_difference(read_handeye_result_yaml(path.string()).X, r.chosen.X), 1e-9);
    std::filesystem::remove(path);
  }
}

TEST(HandEyeChecks, SpreadReportsTheRmsNextToTheMean) {
  GPIPM_REQUIRE_DATA(test::eye_in_hand_dir());
  const HandEyeObservations obs = eye_in_hand_observations();
  const HandEyeResult r = calibrate_handeye(obs);
  const TargetSpread s = target_pose_spread(obs, r.chosen.X);
  std::vector<Eigen::Isometry3d> poses;
  for (const auto& v : obs.views) poses.push_back(chain_pose(obs.setup, v.base_T_ee) * r.chosen.X * v.camera_T_target);
  const Eigen::Isometry3d mean = average_poses(poses);
  double sq = 0;
  for (const auto& p : poses) sq += std::pow(translation_difference(p, mean) * 1000.0, 2);
  EXPECT_NEAR(s.rms_translation_mm, std::sqrt(sq / static_cast<double>(poses.size())), 1e-9);
  EXPECT_GE(s.rms_translation_mm, s.mean_translation_mm);
  EXPECT_LE(s.rms_translation_mm, s.max_translation_mm);
  EXPECT_GE(s.rms_rotation_deg, s.mean_rotation_deg);
  EXPECT_LE(s.rms_rotation_deg, s.max_rotation_deg);
}

TEST(HandEyeChecks, UnknownDatasetKeyIsAnErrorWithASuggestion) {
  GPIPM_REQUIRE_DATA(test::eye_in_hand_dir());
  const auto dir = test::temp_path("unknown_key");
  const auto path = test::write_yaml_dataset(read_visp_dataset(test::eye_in_hand_dir().string()), dir,
                                             {false, "rotation_vectr: [0, 0, 0]"});
  const std::string message = test::error_of([&] { read_handeye_yaml(path.string()); });
  EXPECT_NE(message.find(path.string()), std::string::npos) << message;
  EXPECT_NE(message.find("views[0]"), std::string::npos) << message;
  EXPECT_NE(message.find("'rotation_vectr'"), std::string::npos) << message;
  EXPECT_NE(message.find("did you mean 'rotation_vector'"), std::string::npos) << message;
  // A misspelt top-level key, and one in the target.
  std::ofstream(dir / "top.yaml") << "setup: eye_in_hand\ncamera_infos: camera.yaml\n";
  EXPECT_NE(test::error_of([&] { read_handeye_yaml((dir / "top.yaml").string()); })
                .find("did you mean 'camera_info'"),
            std::string::npos);
  std::ofstream(dir / "target.yaml") << "setup: eye_in_hand\ncamera_info: camera.yaml\n"
                                     << "target: {type: chessboard, cols: 9, rows: 6, squaresize: 0.02}\nviews: []\n";
  const std::string target = test::error_of([&] { read_handeye_yaml((dir / "target.yaml").string()); });
  EXPECT_NE(target.find("target: unknown key 'squaresize'"), std::string::npos) << target;
  EXPECT_NE(target.find("did you mean 'square_size'"), std::string::npos) << target;
  std::filesystem::remove_all(dir);
}

TEST(HandEyeChecks, NearestName) {
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
  EXPECT_EQ(nearest_name("rotaton_vector", {"image", "translation", "rotation_vector"}), "rotation_vector");
  EXPECT_EQ(nearest_name("zzz", {"image", "translation"}), "");
}
