#include <gtest/gtest.h>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>

#include "gpipm_calibration/calibration_error.hpp"
#include "gpipm_calibration/error_plot.hpp"
#include "gpipm_calibration/stereo_evaluation.hpp"
#include "test_data.hpp"

using namespace gpipm::calibration;

namespace {

const CalibrationTarget kBoard{TargetType::chessboard, 9, 6, 1.0};

const StereoViews& sample_views() {
  static const StereoViews views = detect_stereo_views(test::stereo_images("left"), test::stereo_images("right"), kBoard);
  return views;
}

}  // namespace

TEST(Stereo, OpenCvSamplePoseRectificationAndTriangulation) {
  GPIPM_REQUIRE_DATA(test::stereo_dir());
  const StereoViews& views = sample_views();
  ASSERT_EQ(views.pairs.size(), 13u);
  const StereoResult stereo = calibrate_stereo(views, kBoard);
  // The sample's cameras sit side by side about 3.3 squares apart, the right one along +x of the left (T_x < 0).
  EXPECT_NEAR(cv::norm(stereo.T), 3.33, 0.15) << stereo.T;
  EXPECT_LT(stereo.T[0], 0);
  EXPECT_GT(std::abs(stereo.T[0]), 5 * std::hypot(stereo.T[1], stereo.T[2]));
  cv::Vec3d rvec;
  cv::Rodrigues(stereo.R, rvec);
  EXPECT_LT(cv::norm(rvec), 0.1) << "the cameras are nearly parallel";
  EXPECT_LT(stereo.rms, 1.0);
  // x_r^T F x_l = 0 for every (undistorted) corner up to noise, and the rectified rows agree.
  double algebraic = 0;
  size_t corners = 0;
  for (const auto& p : views.pairs) {
    std::vector<cv::Point2f> ul, ur;
    cv::undistortPoints(p.left, ul, stereo.left.camera_matrix, stereo.left.distortion_coefficients, cv::noArray(),
                        stereo.left.camera_matrix);
    cv::undistortPoints(p.right, ur, stereo.right.camera_matrix, stereo.right.distortion_coefficients, cv::noArray(),
                        stereo.right.camera_matrix);
    for (size_t i = 0; i < ul.size(); ++i) {
      const cv::Vec3d xl(ul[i].x, ul[i].y, 1), xr(ur[i].x, ur[i].y, 1);
      const cv::Vec3d line = stereo.F * xl;
      algebraic += std::abs(xr.dot(line)) / std::hypot(line[0], line[1]);
      ++corners;
    }
  }
  EXPECT_LT(algebraic / static_cast<double>(corners), 1.0) << "mean point-to-epipolar-line distance, px";
  EXPECT_LT(rectified_epipolar_error(stereo, views.pairs), 1.0);

  const ErrorTable table = evaluate_stereo(stereo, kBoard, views.pairs);
  ASSERT_EQ(table.rows.size(), 13u);
  EXPECT_EQ(table.unit, "units");
  EXPECT_LT(table.overall.rmse, 0.05) << format_error_table(table);
  for (const auto& row : table.rows) EXPECT_LT(row.rmse, 0.1) << row.label;
  // Triangulated corners are where the left camera sees them: z of the board ~ 10-20 squares in front.
  const auto points = triangulate_pair(stereo, views.pairs[0]);
  EXPECT_GT(points[0].z(), 5.0);
  EXPECT_LT(points[0].z(), 40.0);

  const ErrorTable mm = evaluate_stereo(stereo, kBoard, views.pairs, 25.0);
  EXPECT_EQ(mm.unit, "mm");
  EXPECT_NEAR(mm.overall.rmse, 25.0 * table.overall.rmse, 1e-9);
  const auto png = test::temp_path("stereo_errors.png").string();
  write_error_plot_png(mm, png, "stereo");
  const cv::Mat plot = cv::imread(png);
  std::filesystem::remove(png);
  EXPECT_FALSE(plot.empty());
}

TEST(Stereo, JointRefinementAgreesWithFixedIntrinsics) {
  GPIPM_REQUIRE_DATA(test::stereo_dir());
  const StereoResult fixed = calibrate_stereo(sample_views(), kBoard);
  StereoOptions joint;
  joint.refine_intrinsics = true;
  const StereoResult refined = calibrate_stereo(sample_views(), kBoard, joint, fixed.left, fixed.right);
  EXPECT_LE(refined.rms, fixed.rms + 1e-6);
  EXPECT_NEAR(cv::norm(refined.T), cv::norm(fixed.T), 0.1);
}

TEST(Stereo, BadInputs) {
  GPIPM_REQUIRE_DATA(test::stereo_dir());
  auto left = test::stereo_images("left"), right = test::stereo_images("right");
  right.pop_back();
  try {
    detect_stereo_views(left, right, kBoard);
    FAIL() << "unequal lists accepted";
  } catch (const CalibrationError& e) {
    EXPECT_NE(std::string(e.what()).find("13 left images but 12 right images"), std::string::npos);
  }
  StereoViews two = sample_views();
  two.pairs.resize(2);
  EXPECT_THROW(calibrate_stereo(two, kBoard), CalibrationError);
}
