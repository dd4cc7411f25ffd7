#include <gtest/gtest.h>

#include <fstream>

#include "gpipm_calibration/apriltag_detector.hpp"
#include "gpipm_calibration/calibration_error.hpp"
#include "gpipm_calibration/handeye_calibration.hpp"
#include "gpipm_calibration/handeye_evaluation.hpp"
#include "gpipm_calibration/camera_info_yaml.hpp"
#include "gpipm_calibration/pose_conversions.hpp"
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
  std::filesystem::create_directories(dir);
  write_camera_info_yaml((dir / "camera.yaml").string(), visp.camera);
  {
    std::ofstream out(dir / "dataset.yaml");
    out << "setup: eye_in_hand\ncamera_info: camera.yaml\n"
        << "target: {type: chessboard, cols: 9, rows: 6, square_size: 0.0236}\nviews:\n";
    out.precision(17);
    for (const auto& v : visp.views) {
      const Eigen::Vector3d t = v.base_T_ee.translation(), r = theta_u_of(v.base_T_ee.linear());
      out << "  - image: " << v.image_path << "\n    translation: [" << t.x() << ", " << t.y() << ", " << t.z()
          << "]\n    rotation_vector: [" << r.x() << ", " << r.y() << ", " << r.z() << "]\n";
    }
  }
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
