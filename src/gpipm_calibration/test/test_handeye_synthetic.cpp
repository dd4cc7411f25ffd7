#include <gtest/gtest.h>

#include <cstdio>

#include "gpipm_calibration/calibration_error.hpp"
#include "gpipm_calibration/handeye_calibration.hpp"
#include "gpipm_calibration/handeye_evaluation.hpp"
#include "gpipm_calibration/handeye_synthetic.hpp"
#include "gpipm_calibration/pose_conversions.hpp"
#include "test_data.hpp"

using namespace gpipm::calibration;

TEST(HandEyeSynthetic, NoiseFreeDataIsSolvedExactlyByEveryMethod) {
  for (auto setup : {HandEyeSetup::eye_in_hand, HandEyeSetup::eye_to_hand}) {
    SyntheticHandEyeOptions o;
    o.setup = setup;
    o.pixel_noise_px = 0.0;
    const auto data = make_synthetic_handeye(o);
    const HandEyeResult r = calibrate_handeye(data.observations);
    for (const auto& e : r.linear) {
      EXPECT_LT(rotation_difference_deg(e.X, data.X_true), 0.01) << to_string(setup) << " " << e.method;
      EXPECT_LT(translation_difference(e.X, data.X_true), 1e-4) << to_string(setup) << " " << e.method;
    }
    EXPECT_LT(rotation_difference_deg(r.refined.estimate.X, data.X_true), 0.01);
    EXPECT_LT(translation_difference(r.refined.estimate.X, data.X_true), 1e-4);
    EXPECT_LT(translation_difference(r.refined.estimate.W, data.W_true), 1e-4);
    EXPECT_LT(r.refined.estimate.rms_px, 0.01);
  }
}

// The benchmark of the issue: errors of each method against the truth at several noise levels, averaged over
// seeds. Prints the table; asserts the refinement is at least as good as the best linear method and clearly better
// when the noise is large.
TEST(HandEyeSynthetic, RefinementBeatsTheLinearMethodsUnderNoise) {
  struct Level {
    double pixel, rot_deg, trans_mm;
  };
  const Level levels[] = {{0.1, 0.0, 0.0}, {0.5, 0.05, 0.5}, {1.0, 0.1, 1.0}, {2.0, 0.2, 2.0}};
  std::printf("%-22s %-11s %10s %10s\n", "noise px/deg/mm", "method", "rot deg", "trans mm");
  for (const auto& level : levels) {
    std::map<std::string, std::pair<double, double>> error;
    const int seeds = 10;
    for (int seed = 1; seed <= seeds; ++seed) {
      SyntheticHandEyeOptions o;
      o.views = 10;
      o.pixel_noise_px = level.pixel;
      o.robot_rotation_noise_deg = level.rot_deg;
      o.robot_translation_noise_mm = level.trans_mm;
      o.seed = static_cast<std::uint32_t>(seed);
      const auto data = make_synthetic_handeye(o);
      // The refinement is told the noise levels (its prior); that is the maximum-likelihood comparison.
      RefinementOptions refine;
      refine.pixel_sigma_px = level.pixel;
      refine.robot_rotation_sigma_deg = std::max(level.rot_deg, 0.005);
      refine.robot_translation_sigma_mm = std::max(level.trans_mm, 0.05);
      refine.loss_scale_px = 3.0 * level.pixel;  // robust only against outliers, not the noise itself
      const HandEyeResult r = calibrate_handeye(data.observations, {}, refine);
      std::vector<HandEyeEstimate> all = r.linear;
      all.push_back(r.refined.estimate);
      for (const auto& e : all) {
        error[e.method].first += rotation_difference_deg(e.X, data.X_true) / seeds;
        error[e.method].second += translation_difference(e.X, data.X_true) * 1000.0 / seeds;
      }
    }
    double best_linear_t = 1e9, best_linear_r = 1e9;
    for (const auto& [method, e] : error) {
      char label[64];
      std::snprintf(label, sizeof label, "%.1f/%.2f/%.1f", level.pixel, level.rot_deg, level.trans_mm);
      std::printf("%-22s %-11s %10.4f %10.3f\n", label, method.c_str(), e.first, e.second);
      if (method != "ceres") {
        best_linear_t = std::min(best_linear_t, e.second);
        best_linear_r = std::min(best_linear_r, e.first);
      }
    }
    EXPECT_LE(error["ceres"].second, best_linear_t * 1.05) << "pixel noise " << level.pixel;
    EXPECT_LE(error["ceres"].first, best_linear_r * 1.05) << "pixel noise " << level.pixel;
    if (level.pixel >= 1.0) {
      EXPECT_LT(error["ceres"].second, 0.85 * best_linear_t) << "pixel noise " << level.pixel;
    }
  }
}

TEST(HandEyeSynthetic, CovarianceMatchesTheActualSpread) {
  SyntheticHandEyeOptions o;
  o.pixel_noise_px = 0.5;
  const auto data = make_synthetic_handeye(o);
  const HandEyeResult r = calibrate_handeye(data.observations);
  ASSERT_TRUE(r.refined.has_covariance);
  EXPECT_NEAR(r.refined.sigma_px, 0.5, 0.1);
  const Eigen::Vector3d st = translation_std_mm(r.refined.covariance_x);
  const double err_mm = translation_difference(r.refined.estimate.X, data.X_true) * 1000.0;
  EXPECT_GT(st.norm(), 0.0);
  EXPECT_LT(err_mm, 5.0 * st.norm()) << "error " << err_mm << " mm vs std " << st.transpose();
}

TEST(HandEyeSynthetic, DegenerateMotionsAreRefused) {
  SyntheticHandEyeOptions o;
  o.pixel_noise_px = 0.0;
  auto data = make_synthetic_handeye(o);
  // Rebuild every view as a rotation of the first about one fixed axis: X is then not observable.
  auto& views = data.observations.views;
  const Eigen::Isometry3d g0 = views[0].base_T_ee;
  for (size_t i = 0; i < views.size(); ++i) {
    Eigen::Isometry3d rot = Eigen::Isometry3d::Identity();
    rot.linear() = Eigen::AngleAxisd(0.15 * static_cast<double>(i), Eigen::Vector3d::UnitZ()).toRotationMatrix();
    views[i].base_T_ee = g0 * rot;
    views[i].camera_T_target = (data.X_true.inverse() * views[i].base_T_ee.inverse() * data.W_true);
  }
  try {
    calibrate_handeye(data.observations);
    FAIL() << "degenerate motions accepted";
  } catch (const CalibrationError& e) {
    EXPECT_NE(std::string(e.what()).find("degenerate motions"), std::string::npos) << e.what();
  }
  data.observations.views.resize(2);
  EXPECT_THROW(calibrate_handeye(data.observations), CalibrationError);
}

TEST(HandEyeSynthetic, ResultYamlRoundTrip) {
  SyntheticHandEyeOptions o;
  o.setup = HandEyeSetup::eye_to_hand;
  const auto data = make_synthetic_handeye(o);
  const HandEyeResult r = calibrate_handeye(data.observations);
  const auto path = test::temp_path("handeye.yaml").string();
  write_handeye_yaml(path, r);
  const HandEyeTransforms back = read_handeye_result_yaml(path);
  std::filesystem::remove(path);
  EXPECT_EQ(back.setup, HandEyeSetup::eye_to_hand);
  EXPECT_LT(rotation_difference_deg(back.X, r.refined.estimate.X), 1e-6);
  EXPECT_LT(translation_difference(back.W, r.refined.estimate.W), 1e-9);
  // The evaluation through the chain on noise-free-ish data is sub-millimetre.
  const ErrorTable table = evaluate_handeye(data.observations, r.refined.estimate.X, r.refined.estimate.W);
  EXPECT_EQ(table.rows.size(), data.observations.views.size());
  EXPECT_LT(table.overall.rmse, 2.0);
}
