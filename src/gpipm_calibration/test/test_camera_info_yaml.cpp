#include <gtest/gtest.h>

#include <fstream>

#include "gpipm_calibration/calibration_error.hpp"
#include "gpipm_calibration/camera_info_yaml.hpp"
#include "test_data.hpp"

using namespace gpipm::calibration;

namespace {

CameraInfo sample_camera(DistortionModel model) {
  CameraInfo info;
  info.image_width = 640;
  info.image_height = 480;
  info.camera_name = "left";
  info.camera_matrix = cv::Matx33d(532.8, 0, 342.4, 0, 532.9, 233.9, 0, 0, 1);
  info.distortion_model = model;
  info.distortion_coefficients = cv::Mat::zeros(1, coefficient_count(model), CV_64F);
  for (int i = 0; i < info.distortion_coefficients.cols; ++i)
    info.distortion_coefficients.at<double>(0, i) = 0.01 * (i + 1) * (i % 2 ? -1 : 1) + 1e-13;
  info.rectification_matrix = cv::Matx33d(0.99, 0.01, 0, -0.01, 0.99, 0, 0, 0, 1);
  info.set_monocular_projection();
  info.projection_matrix(0, 3) = -1753.25;
  return info;
}

}  // namespace

TEST(CameraInfoYaml, RoundTripIsExact) {
  for (auto model : {DistortionModel::plumb_bob, DistortionModel::rational_polynomial}) {
    const CameraInfo in = sample_camera(model);
    const auto path = test::temp_path("camera_info.yaml");
    write_camera_info_yaml(path.string(), in);
    const CameraInfo out = read_camera_info_yaml(path.string());
    std::filesystem::remove(path);
    EXPECT_EQ(out.image_width, 640);
    EXPECT_EQ(out.image_height, 480);
    EXPECT_EQ(out.camera_name, "left");
    EXPECT_EQ(out.distortion_model, model);
    for (int i = 0; i < 9; ++i) EXPECT_EQ(out.camera_matrix.val[i], in.camera_matrix.val[i]);
    for (int i = 0; i < 9; ++i) EXPECT_EQ(out.rectification_matrix.val[i], in.rectification_matrix.val[i]);
    for (int i = 0; i < 12; ++i) EXPECT_EQ(out.projection_matrix.val[i], in.projection_matrix.val[i]);
    ASSERT_EQ(out.distortion_coefficients.cols, coefficient_count(model));
    for (int i = 0; i < out.distortion_coefficients.cols; ++i)
      EXPECT_EQ(out.distortion_coefficients.at<double>(0, i), in.distortion_coefficients.at<double>(0, i));
  }
}

TEST(CameraInfoYaml, ReadsTheRosLayout) {
  // The layout written by ROS's camera_calibration_parsers (block style lists).
  const std::string text =
      "image_width: 640\nimage_height: 480\ncamera_name: narrow_stereo\ncamera_matrix:\n  rows: 3\n  cols: 3\n"
      "  data: [500, 0, 320, 0, 500, 240, 0, 0, 1]\ndistortion_model: plumb_bob\ndistortion_coefficients:\n"
      "  rows: 1\n  cols: 5\n  data: [0.1, -0.2, 0.001, 0.002, 0]\nrectification_matrix:\n  rows: 3\n  cols: 3\n"
      "  data: [1, 0, 0, 0, 1, 0, 0, 0, 1]\nprojection_matrix:\n  rows: 3\n  cols: 4\n"
      "  data: [500, 0, 320, 0, 0, 500, 240, 0, 0, 0, 1, 0]\n";
  const CameraInfo info = parse_camera_info_yaml(text);
  EXPECT_EQ(info.camera_name, "narrow_stereo");
  EXPECT_DOUBLE_EQ(info.camera_matrix(0, 0), 500);
  EXPECT_DOUBLE_EQ(info.distortion_coefficients.at<double>(0, 1), -0.2);
  EXPECT_DOUBLE_EQ(info.projection_matrix(1, 2), 240);
}

static std::string error_of(const std::string& text) {
  try {
    parse_camera_info_yaml(text, "cam.yaml");
  } catch (const CalibrationError& e) {
    return e.what();
  }
  return "";
}

TEST(CameraInfoYaml, BrokenFilesGiveErrorsNamingFileAndKey) {
  EXPECT_NE(error_of("image_width: [1, 2\n").find("cam.yaml: not valid YAML"), std::string::npos);
  EXPECT_NE(error_of("image_width: 640\n").find("missing key 'image_height'"), std::string::npos);
  const std::string bad_k =
      "image_width: 640\nimage_height: 480\ncamera_matrix: {rows: 3, cols: 3, data: [1, 2, 3]}\n";
  EXPECT_NE(error_of(bad_k).find("camera_matrix: data has 3 values, expected 9"), std::string::npos);
  const std::string bad_model =
      "image_width: 640\nimage_height: 480\ncamera_matrix: {rows: 3, cols: 3, data: [1,0,0,0,1,0,0,0,1]}\n"
      "distortion_model: fisheye\n";
  EXPECT_NE(error_of(bad_model).find("unknown distortion model 'fisheye'"), std::string::npos);
  const std::string bad_count =
      "image_width: 640\nimage_height: 480\ncamera_matrix: {rows: 3, cols: 3, data: [1,0,0,0,1,0,0,0,1]}\n"
      "distortion_model: rational_polynomial\ndistortion_coefficients: {rows: 1, cols: 5, data: [0,0,0,0,0]}\n";
  EXPECT_NE(error_of(bad_count).find("needs 8"), std::string::npos);
  const std::string bad_value = "image_width: wide\nimage_height: 480\n";
  EXPECT_NE(error_of(bad_value).find("cam.yaml: bad value (line 1)"), std::string::npos);
  EXPECT_THROW(read_camera_info_yaml("/nonexistent/cam.yaml"), CalibrationError);
}
