#include <gtest/gtest.h>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <functional>

#include "gpipm_calibration/calibration_error.hpp"
#include "gpipm_calibration/corner_refinement.hpp"
#include "gpipm_calibration/intrinsic_calibration.hpp"
#include "synthetic_board.hpp"
#include "test_data.hpp"

using namespace gpipm::calibration;
using test::error_of;

namespace {

CalibrationTarget opencv_sample_board() { return {TargetType::chessboard, 9, 6, 1.0}; }

}  // namespace

TEST(Intrinsic, LeftCameraOfTheOpenCvSample) {
  GPIPM_REQUIRE_DATA(test::stereo_dir());
  const auto target = opencv_sample_board();
  const TargetViews views = detect_target_views(test::stereo_images("left"), target);
  ASSERT_EQ(views.views.size(), 13u) << "the board is visible in every left image";
  EXPECT_EQ(views.image_size, cv::Size(640, 480));

  const IntrinsicResult result = calibrate_intrinsic(views, target);
  EXPECT_LT(result.rms, 0.5);
  EXPECT_GT(result.rms, 0.05);
  EXPECT_EQ(result.views.size(), 13u);
  // Same corners straight through OpenCV: our figure must be OpenCV's figure on the views we kept.
  std::vector<std::vector<cv::Point3f>> object(result.used.size(), target.object_points());
  std::vector<std::vector<cv::Point2f>> image;
  for (const auto& v : result.used) image.push_back(v.image_points);
  cv::Mat k, d;
  std::vector<cv::Mat> rv, tv;
  const double opencv_rms = cv::calibrateCamera(object, image, views.image_size, k, d, rv, tv);
  EXPECT_NEAR(result.rms, opencv_rms, 1e-3);
  EXPECT_NEAR(result.camera.camera_matrix(0, 0), k.at<double>(0, 0), 0.5);
  // Rejection must not make the RMS worse than calibrating on every view.
  IntrinsicOptions no_rejection;
  no_rejection.max_rounds = 1;
  const IntrinsicResult all = calibrate_intrinsic(views, target, no_rejection);
  EXPECT_LE(result.rms, all.rms + 1e-9);
  // The per-view figures agree with the overall one.
  double sum = 0;
  size_t used = 0;
  for (const auto& v : result.views)
    if (v.rejected_round == 0) {
      sum += v.rms * v.rms;
      ++used;
    }
  EXPECT_NEAR(std::sqrt(sum / static_cast<double>(used)), result.rms, 1e-3);
}

TEST(Intrinsic, RationalModelOnTheRightCamera) {
  GPIPM_REQUIRE_DATA(test::stereo_dir());
  const auto target = opencv_sample_board();
  const TargetViews views = detect_target_views(test::stereo_images("right"), target);
  IntrinsicOptions options;
  options.model = DistortionModel::rational_polynomial;
  const IntrinsicResult result = calibrate_intrinsic(views, target, options);
  EXPECT_EQ(result.camera.distortion_coefficients.cols, 8);
  EXPECT_LT(result.rms, 0.5);
}

TEST(Intrinsic, CorruptedViewIsRejected) {
  GPIPM_REQUIRE_DATA(test::stereo_dir());
  const auto target = opencv_sample_board();
  TargetViews views = detect_target_views(test::stereo_images("left"), target);
  const IntrinsicResult clean = calibrate_intrinsic(views, target);
  // Swap two rows of corners in one view: a wrong correspondence, as a mis-ordered detection would give.
  auto& corrupt = views.views[4].image_points;
  for (int c = 0; c < 9; ++c) std::swap(corrupt[static_cast<size_t>(c)], corrupt[static_cast<size_t>(9 + c)]);
  const IntrinsicResult result = calibrate_intrinsic(views, target);
  EXPECT_GT(result.views[4].rejected_round, 0) << "rms of the corrupted view " << result.views[4].rms;
  EXPECT_GT(result.views[4].rms, 2.0);
  // Exactly the views of the clean run remain, and nothing else.
  EXPECT_EQ(result.used.size(), clean.used.size() - 1);
  for (size_t i = 0; i < result.views.size(); ++i)
    if (i != 4) {
      EXPECT_EQ(result.views[i].rejected_round > 0, clean.views[i].rejected_round > 0) << result.views[i].name;
    }
  EXPECT_NEAR(result.rms, clean.rms, 0.02);
  EXPECT_LT(result.rms, 0.5);
}

TEST(Intrinsic, SyntheticBoardRecoversTheCamera) {
  const CalibrationTarget target{TargetType::chessboard, 9, 6, 0.03};
  const cv::Matx33d k(600, 0, 322, 0, 605, 238, 0, 0, 1);
  cv::Mat d = (cv::Mat_<double>(1, 5) << -0.12, 0.05, 0.0005, -0.0007, 0.0);
  const cv::Size size(640, 480);
  std::vector<std::string> paths;
  for (int i = 0; i < 8; ++i) {
    const double a = 0.35 * std::sin(i * 0.9), b = 0.35 * std::cos(i * 1.3);
    const cv::Vec3d rvec(a, b, 0.1 * i - 0.3);
    cv::Matx33d r;
    cv::Rodrigues(rvec, r);
    const cv::Vec3d centre(0.12, 0.075, 0);  // board centre in the board frame
    const cv::Vec3d tvec = cv::Vec3d(0.03 * (i % 3 - 1), 0.02 * (i % 2), 0.45 + 0.03 * i) - r * centre;
    const cv::Mat image = test::render_chessboard(target, k, d, rvec, tvec, size);
    paths.push_back(test::temp_path("synthetic_" + std::to_string(i) + ".png").string());
    cv::imwrite(paths.back(), image);
  }
  const TargetViews views = detect_target_views(paths, target);
  for (const auto& p : paths) std::filesystem::remove(p);
  ASSERT_EQ(views.views.size(), 8u);
  const IntrinsicResult result = calibrate_intrinsic(views, target);
  EXPECT_LT(result.rms, 0.2);
  EXPECT_NEAR(result.camera.camera_matrix(0, 0), 600, 600 * 0.005);
  EXPECT_NEAR(result.camera.camera_matrix(1, 1), 605, 605 * 0.005);
  EXPECT_NEAR(result.camera.camera_matrix(0, 2), 322, 3);
  EXPECT_NEAR(result.camera.camera_matrix(1, 2), 238, 3);
  EXPECT_NEAR(result.camera.distortion_coefficients.at<double>(0, 0), -0.12, 0.02);
}

TEST(Intrinsic, BadInputsGiveClearErrors) {
  GPIPM_REQUIRE_DATA(test::stereo_dir());
  const auto target = opencv_sample_board();
  const auto missing = (test::stereo_dir() / "left99.jpg").string();
  EXPECT_NE(error_of([&] { detect_target_views({missing}, target); }).find("left99.jpg: image file does not exist"),
            std::string::npos);
  // A board of the wrong size is found in no image: the error says so and names one.
  const CalibrationTarget wrong{TargetType::chessboard, 7, 7, 1.0};
  const auto none = detect_target_views({test::stereo_images("left")[0], test::stereo_images("left")[1]}, wrong);
  EXPECT_TRUE(none.views.empty());
  EXPECT_EQ(none.without_target.size(), 2u);
  const std::string no_board = error_of([&] { calibrate_intrinsic(none, wrong); });
  EXPECT_NE(no_board.find("0 views with the target, need at least 3"), std::string::npos) << no_board;
  EXPECT_NE(no_board.find("left01.jpg"), std::string::npos) << no_board;
  auto two = detect_target_views({test::stereo_images("left")[0], test::stereo_images("left")[1]}, target);
  EXPECT_NE(error_of([&] { calibrate_intrinsic(two, target); }).find("2 views"), std::string::npos);
  // Inconsistent image sizes.
  const cv::Mat small = cv::imread(test::stereo_images("left")[0], cv::IMREAD_GRAYSCALE)(cv::Rect(0, 0, 320, 240));
  const auto small_path = test::temp_path("small.png").string();
  cv::imwrite(small_path, small);
  const std::string sizes = error_of([&] { detect_target_views({test::stereo_images("left")[0], small_path}, target); });
  std::filesystem::remove(small_path);
  EXPECT_NE(sizes.find("image size 320x240 differs from the first image's 640x480"), std::string::npos) << sizes;
}

TEST(Intrinsic, CircleGridsAreDetected) {
  // Render a symmetric and an asymmetric circle grid and check the detection order against object_points().
  for (auto type : {TargetType::circles_symmetric, TargetType::circles_asymmetric}) {
    const CalibrationTarget target{type, 4, 5, 40.0};
    cv::Mat image(480, 640, CV_8U, cv::Scalar(255));
    const auto points = target.object_points();
    for (const auto& p : points) cv::circle(image, cv::Point(100 + int(p.x), 80 + int(p.y)), 12, cv::Scalar(0), -1, cv::LINE_AA);
    const auto found = detect_target(image, target);
    ASSERT_TRUE(found.has_value()) << to_string(type);
    ASSERT_EQ(found->size(), points.size());
    double max_err = 0;
    for (size_t i = 0; i < points.size(); ++i)
      max_err = std::max(max_err, cv::norm((*found)[i] - cv::Point2f(100 + points[i].x, 80 + points[i].y)));
    // The grid may be reported in the reverse order; either order is a consistent labelling.
    if (max_err > 1.0) {
      max_err = 0;
      for (size_t i = 0; i < points.size(); ++i) {
        const auto& q = points[points.size() - 1 - i];
        max_err = std::max(max_err, cv::norm((*found)[i] - cv::Point2f(100 + q.x, 80 + q.y)));
      }
    }
    EXPECT_LT(max_err, 1.0) << to_string(type);
  }
}

TEST(CornerRefinement, WindowFollowsTheSquareSize) {
  // Squares of 10-14 px: OpenCV's customary 11 px half-window (23x23) takes in the neighbouring corners and pulled
  // corners of these renderings 6-10 px off; the derived window keeps every corner within a fraction of a pixel.
  const CalibrationTarget target{TargetType::chessboard, 9, 6, 0.012};
  const cv::Matx33d k(600, 0, 322, 0, 605, 238, 0, 0, 1);
  const cv::Mat d = (cv::Mat_<double>(1, 5) << -0.12, 0.05, 0.0005, -0.0007, 0.0);
  for (int i = 0; i < 3; ++i) {
    const cv::Vec3d rvec(0.5 * std::sin(i * 0.9), 0.5 * std::cos(i * 1.3), 0.1 * i - 0.3);
    cv::Matx33d r;
    cv::Rodrigues(rvec, r);
    const cv::Vec3d tvec = cv::Vec3d(0.03 * (i % 3 - 1), 0.02 * (i % 2), 0.6) - r * cv::Vec3d(0.048, 0.03, 0);
    cv::Mat image = test::render_chessboard(target, k, d, rvec, tvec, {640, 480});
    cv::GaussianBlur(image, image, {0, 0}, 0.7);  // a real lens's blur
    std::vector<cv::Point2f> truth;
    cv::projectPoints(target.object_points(), rvec, tvec, k, d, truth);
    const auto found = detect_target(image, target);
    ASSERT_TRUE(found.has_value()) << "view " << i;
    double worst = 0;
    for (size_t j = 0; j < truth.size(); ++j) worst = std::max(worst, static_cast<double>(cv::norm((*found)[j] - truth[j])));
    EXPECT_LT(worst, 0.3) << "view " << i << ": a corner is " << worst << " px off";
    EXPECT_LT(subpixel_half_window(*found, target.pattern_size()), 5) << "view " << i;
  }
  // Large squares keep the customary window.
  std::vector<cv::Point2f> wide;
  for (int row = 0; row < 6; ++row)
    for (int c = 0; c < 9; ++c) wide.emplace_back(40.0f * static_cast<float>(c), 40.0f * static_cast<float>(row));
  EXPECT_EQ(subpixel_half_window(wide, {9, 6}), 11);
}

TEST(CornerRefinement, EveryViewOfTheOpenCvSampleIsSharp) {
  // left02.jpg's small far squares: with the fixed window one corner jumped and the view was rejected at 1.24 px.
  GPIPM_REQUIRE_DATA(test::stereo_dir());
  const auto target = opencv_sample_board();
  const IntrinsicResult result = calibrate_intrinsic(detect_target_views(test::stereo_images("left"), target), target);
  for (const auto& v : result.views) {
    EXPECT_EQ(v.rejected_round, 0) << v.name << " rejected at " << v.rms << " px";
    EXPECT_LT(v.rms, 0.5) << v.name;
  }
  EXPECT_LT(result.rms, 0.2);
}

TEST(Intrinsic, TinyImageIsAnErrorNamingTheFile) {
  const auto target = opencv_sample_board();
  for (const cv::Size size : {cv::Size(1, 1), cv::Size(8, 8), cv::Size(30, 4)}) {
    const auto path = test::temp_path("tiny.png").string();
    cv::imwrite(path, cv::Mat(size, CV_8U, cv::Scalar(128)));
    const std::string message = error_of([&] { detect_target_views({path}, target); });
    std::filesystem::remove(path);
    EXPECT_NE(message.find(path), std::string::npos) << size << ": " << message;
    EXPECT_NE(message.find("too small"), std::string::npos) << size << ": " << message;
  }
}

// A grid no board has (a typo, or a corrupt dataset YAML) is refused before its corners are allocated
// (8 x 22 million asked for 2 GB; found by bench/fuzz handeye_yaml).
TEST(CalibrationTargetGrid, AnAbsurdGridIsRefusedNotAllocated) {
  gpipm::calibration::CalibrationTarget target;
  target.cols = 8;
  target.rows = 22222226;
  target.square_size = 0.0236;
  try {
    (void)target.object_points();
    FAIL() << "a 8x22222226 grid was accepted";
  } catch (const gpipm::calibration::CalibrationError& e) {
    EXPECT_NE(std::string(e.what()).find("too large"), std::string::npos) << e.what();
  }
}
