#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include <filesystem>

#include "gpipm_calibration/error_plot.hpp"
#include "gpipm_viz/png_file.hpp"
#include "test_data.hpp"

using namespace gpipm::calibration;

namespace {

// Pixels of the overall bar's colour (BGR 60,160,60).
int overall_pixels(const cv::Mat& image) {
  cv::Mat mask;
  cv::inRange(image, cv::Scalar(60, 160, 60), cv::Scalar(60, 160, 60), mask);
  return cv::countNonZero(mask);
}

// Red RMSE diamonds just above the x axis (found as the lowest row of bar colour): only a bar of height zero, an
// empty one, has its diamond there when every value is well above zero.
int markers_at_zero(const cv::Mat& image) {
  cv::Mat bars, red;
  cv::inRange(image, cv::Scalar(200, 120, 40), cv::Scalar(200, 120, 40), bars);
  cv::inRange(image, cv::Scalar(0, 0, 200), cv::Scalar(60, 60, 255), red);
  int axis = 0;
  for (int y = 0; y < bars.rows; ++y)
    if (cv::countNonZero(bars.row(y)) > 0) axis = y;
  return cv::countNonZero(red.rowRange(std::max(0, axis - 6), axis + 1));
}

}  // namespace

TEST(ErrorPlot, LabelsIdentifyTheViews) {
  std::vector<std::string> names;
  for (int i : {1, 2, 13, 14}) names.push_back("/data/calib/stereo_chessboard/left" + std::to_string(i) + ".jpg");
  names.push_back("Overall");
  const auto labels = plot_labels(names);
  EXPECT_EQ(labels, (std::vector<std::string>{"left1.jpg", "left2.jpg", "left13.jpg", "left14.jpg", "Overall"}));
  // Names too long for a label keep both ends, so views differing at the start or the end stay apart.
  const auto longer = plot_labels({"calibration_session_a_camera_left_view_01.png",
                                   "calibration_session_b_camera_left_view_02.png"});
  EXPECT_LE(longer[0].size(), 28u);
  EXPECT_NE(longer[0], longer[1]);
  EXPECT_EQ(longer[0].substr(0, 12), "calibration_");
  EXPECT_EQ(longer[1].substr(longer[1].size() - 6), "02.png");
}

TEST(ErrorPlot, NoEmptyOverallBar) {
  ErrorTable table;
  table.unit = "px";
  for (int i = 0; i < 13; ++i) table.rows.push_back(error_row("view" + std::to_string(i), {0.2 + 0.01 * i}));
  const auto path = test::temp_path("errors.png").string();
  write_error_plot_png(table, path, "per view");  // rows only, as `calibrate intrinsic` used to write it
  const cv::Mat rows_only = cv::imread(path);
  EXPECT_EQ(overall_pixels(rows_only), 0) << "an overall bar was drawn for an empty overall row";
  EXPECT_EQ(markers_at_zero(rows_only), 0) << "an empty bar was drawn";
  table.overall = error_row("Overall", {0.25});
  write_error_plot_png(table, path, "per view");
  EXPECT_GT(overall_pixels(cv::imread(path)), 100);
  std::filesystem::remove(path);
}

TEST(ErrorPlot, AnUnwritableFileIsAnErrorNamingIt) {
  ErrorTable table;
  table.unit = "px";
  table.rows.push_back(error_row("view0", {0.2}));
  const std::string path = test::temp_path("no-such-dir").string() + "/errors.png";
  try {
    write_error_plot_png(table, path, "per view");
    FAIL() << "no error";
  } catch (const gpipm::viz::PngWriteError& e) {
    EXPECT_EQ(e.path(), path);
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(path));
}
