#include "test_support.hpp"

#include "gpipm_learning/classification_metrics.hpp"
#include "gpipm_learning/errors.hpp"
#include "gpipm_learning/plots.hpp"

#include <gpipm_viz/png_file.hpp>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include <filesystem>

using namespace gpipm::learning;

namespace {

// Pixels close to the darkest confusion-matrix shade (BGR 115, 50, 30).
int dark_blue_pixels(const cv::Mat& image) {
  int count = 0;
  for (int y = 0; y < image.rows; ++y)
    for (int x = 0; x < image.cols; ++x) {
      const cv::Vec3b p = image.at<cv::Vec3b>(y, x);
      count += std::abs(p[0] - 115) < 6 && std::abs(p[1] - 50) < 6 && std::abs(p[2] - 30) < 6;
    }
  return count;
}

// Pixels of the reliability bars' colour (BGR 200, 140, 60).
int bar_pixels(const cv::Mat& image) {
  int count = 0;
  for (int y = 0; y < image.rows; ++y)
    for (int x = 0; x < image.cols; ++x) count += image.at<cv::Vec3b>(y, x) == cv::Vec3b(200, 140, 60);
  return count;
}

// Two classes, each predicted right with probability 0.8.
ClassificationMetrics metrics_for_plots() {
  Eigen::MatrixXd p(2, 2);
  p << 0.8, 0.2, 0.2, 0.8;
  return evaluate_probabilities(p, {0, 1}, {"a", "b"});
}

cv::Mat write_and_read(const cv::Mat& image, const std::string& name) {
  const std::string path = test::temp_path(name);
  gpipm::viz::write_png(image, path);
  cv::Mat back = cv::imread(path, cv::IMREAD_COLOR);
  std::filesystem::remove(path);
  return back;
}

TEST(Plots, ConfusionMatrixPngIsWrittenAndReadable) {
  Eigen::MatrixXi confusion(3, 3);
  confusion << 50, 0, 0,  //
      0, 50, 0,           //
      0, 4, 46;
  const cv::Mat image = render_confusion_matrix(confusion, {"setosa", "versicolor", "virginica"}, "iris, GP");
  ASSERT_EQ(image.type(), CV_8UC3);
  EXPECT_GT(image.cols, 3 * 48);
  EXPECT_GT(image.rows, 3 * 48);
  const cv::Mat back = write_and_read(image, "confusion.png");
  ASSERT_FALSE(back.empty());
  EXPECT_EQ(back.size(), image.size());
  EXPECT_EQ(cv::norm(back, image, cv::NORM_INF), 0.0);  // PNG is lossless
  EXPECT_GT(dark_blue_pixels(back), 2 * 40 * 40);  // two full rows: their diagonal cells take the darkest shade
}

TEST(Plots, EmptyConfusionMatrixHasNoShadedCells) {
  const cv::Mat image = render_confusion_matrix(Eigen::MatrixXi::Zero(4, 4), {"a", "b", "c", "d"}, "nothing");
  EXPECT_EQ(dark_blue_pixels(image), 0);
  const cv::Mat bigger = render_confusion_matrix(Eigen::MatrixXi::Identity(10, 10), std::vector<std::string>(10, "digit"), "x");
  EXPECT_GT(bigger.cols, image.cols);
}

TEST(Plots, ReliabilityDiagramPngIsWrittenAndReadable) {
  std::vector<ReliabilityBin> bins(10);
  for (int b = 0; b < 10; ++b) {
    bins[static_cast<std::size_t>(b)].lower = b / 10.0;
    bins[static_cast<std::size_t>(b)].upper = (b + 1) / 10.0;
  }
  bins[9] = {0.9, 1.0, 120, 0.97, 0.99};
  bins[6] = {0.6, 0.7, 10, 0.65, 0.5};
  const cv::Mat image = render_reliability_diagram(bins, 0.0234, "iris, GP");
  const cv::Mat back = write_and_read(image, "reliability.png");
  ASSERT_FALSE(back.empty());
  EXPECT_EQ(back.size(), image.size());
  EXPECT_GE(back.cols, 400);
  EXPECT_GE(back.rows, 400);
  const int with_two_bars = bar_pixels(back);
  bins[6].count = 0;
  const int with_one_bar = bar_pixels(render_reliability_diagram(bins, 0.0234, "iris, GP"));
  EXPECT_GT(with_one_bar, 1000);
  EXPECT_GT(with_two_bars, with_one_bar + 1000);  // the 0.6 bin's bar, 40 px wide and 200 px high
}

TEST(Plots, BadInput) {
  EXPECT_THROW(render_confusion_matrix(Eigen::MatrixXi::Zero(2, 3), {"a", "b"}, "t"), DataError);
  EXPECT_THROW(render_confusion_matrix(Eigen::MatrixXi::Zero(2, 2), {"a", "b", "c"}, "t"), DataError);
  EXPECT_THROW(render_confusion_matrix(-Eigen::MatrixXi::Identity(2, 2), {"a", "b"}, "t"), DataError);
  EXPECT_THROW(render_reliability_diagram({}, 0.0, "t"), DataError);
  const cv::Mat image(10, 10, CV_8UC3, cv::Scalar(255, 255, 255));
  const std::string stem = test::temp_path("no-such-dir") + "/x";
  try {
    write_evaluation_plots(metrics_for_plots(), "t", stem);
    FAIL() << "expected PngWriteError";
  } catch (const gpipm::viz::PngWriteError& e) {
    EXPECT_EQ(e.path(), stem + "_confusion.png");
    EXPECT_NE(std::string(e.what()).find(stem + "_confusion.png"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(stem + "_confusion.png"));
}

}  // namespace
