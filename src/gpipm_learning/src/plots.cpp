#include "gpipm_learning/plots.hpp"

#include <gpipm_viz/png_file.hpp>
#include <fmt/format.h>

#include "gpipm_learning/errors.hpp"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cstdio>

namespace gpipm::learning {

namespace {

const int kFont = cv::FONT_HERSHEY_SIMPLEX;
const cv::Scalar kBlack(0, 0, 0);
const cv::Scalar kWhite(255, 255, 255);
const cv::Scalar kGrey(150, 150, 150);
const cv::Scalar kBarColour(200, 140, 60);  // BGR: a mid blue
const cv::Scalar kGapColour(40, 40, 220);   // BGR: red

struct Text {
  double scale;
  int thickness;
};
const Text kLabelText{0.5, 1};
const Text kTitleText{0.6, 2};

cv::Size text_size(const std::string& s, Text t) {
  int baseline = 0;
  return cv::getTextSize(s, kFont, t.scale, t.thickness, &baseline);
}

// Draws `s` with its centre at `centre`.
void put_centred(cv::Mat& image, const std::string& s, cv::Point centre, Text t, const cv::Scalar& colour) {
  const cv::Size size = text_size(s, t);
  cv::putText(image, s, {centre.x - size.width / 2, centre.y + size.height / 2}, kFont, t.scale, colour, t.thickness,
              cv::LINE_AA);
}

// Draws `s` rotated 90 degrees counter-clockwise (reading bottom to top) centred at `centre`.
void put_vertical(cv::Mat& image, const std::string& s, cv::Point centre, Text t, const cv::Scalar& colour) {
  const cv::Size size = text_size(s, t);
  cv::Mat strip(size.height + 8, size.width + 4, image.type(), kWhite);
  cv::putText(strip, s, {2, size.height + 2}, kFont, t.scale, colour, t.thickness, cv::LINE_AA);
  cv::Mat rotated;
  cv::rotate(strip, rotated, cv::ROTATE_90_COUNTERCLOCKWISE);
  cv::Rect where(centre.x - rotated.cols / 2, centre.y - rotated.rows / 2, rotated.cols, rotated.rows);
  where &= cv::Rect(0, 0, image.cols, image.rows);
  rotated(cv::Rect(0, 0, where.width, where.height)).copyTo(image(where));
}

// White (0) to dark blue (1).
cv::Scalar shade(double fraction) {
  const double f = std::clamp(fraction, 0.0, 1.0);
  return {255.0 - 140.0 * f, 255.0 - 205.0 * f, 255.0 - 225.0 * f};
}

std::string fixed(double v, int decimals) {
  return fmt::format("{:.{}f}", v, decimals);
}

}  // namespace

cv::Mat render_confusion_matrix(const Eigen::MatrixXi& confusion, const std::vector<std::string>& class_names,
                                const std::string& title) {
  const int n = static_cast<int>(class_names.size());
  if (confusion.rows() != confusion.cols() || confusion.rows() != n || n == 0) {
    throw DataError("render_confusion_matrix: confusion matrix is " + std::to_string(confusion.rows()) + "x" +
                    std::to_string(confusion.cols()) + " for " + std::to_string(n) + " class names");
  }
  if ((confusion.array() < 0).any()) throw DataError("render_confusion_matrix: negative count in the confusion matrix");

  int name_width = 0;
  for (const std::string& name : class_names) name_width = std::max(name_width, text_size(name, kLabelText).width);
  const int cell = std::max(48, text_size(std::to_string(confusion.maxCoeff()), kLabelText).width + 16);
  const int axis_title = 30;                    // room for "true class" / "predicted class"
  const int left = axis_title + name_width + 12;
  const int title_height = 44;
  const int top = title_height + 8;
  const int grid = cell * n;
  // Column names stand vertically under the grid unless they all fit across a cell.
  const bool vertical_names = name_width > cell - 8;
  const int names_height = vertical_names ? name_width : text_size("Ag", kLabelText).height + 4;
  const int bottom = 12 + names_height + 8 + axis_title + 24;  // class names, axis title, note
  const int width = std::max({left + grid + 20, text_size(title, kTitleText).width + 40,
                              text_size("shade: share of the true class's examples", {0.42, 1}).width + 20});
  cv::Mat image(top + grid + bottom, width, CV_8UC3, kWhite);

  put_centred(image, title, {width / 2, title_height / 2}, kTitleText, kBlack);
  for (int r = 0; r < n; ++r) {
    const int row_total = confusion.row(r).sum();
    for (int c = 0; c < n; ++c) {
      const int count = confusion(r, c);
      const double fraction = row_total > 0 ? static_cast<double>(count) / row_total : 0.0;
      const cv::Rect box(left + c * cell, top + r * cell, cell, cell);
      cv::rectangle(image, box, shade(fraction), cv::FILLED);
      cv::rectangle(image, box, kGrey, 1);
      put_centred(image, std::to_string(count), {box.x + cell / 2, box.y + cell / 2}, kLabelText,
                  fraction > 0.5 ? kWhite : kBlack);
    }
    const cv::Size s = text_size(class_names[static_cast<std::size_t>(r)], kLabelText);
    cv::putText(image, class_names[static_cast<std::size_t>(r)], {left - 8 - s.width, top + r * cell + cell / 2 + s.height / 2},
                kFont, kLabelText.scale, kBlack, kLabelText.thickness, cv::LINE_AA);
  }
  for (int c = 0; c < n; ++c) {
    const std::string& name = class_names[static_cast<std::size_t>(c)];
    const int h = text_size(name, kLabelText).width;
    if (vertical_names) {
      put_vertical(image, name, {left + c * cell + cell / 2, top + grid + 8 + h / 2}, kLabelText, kBlack);
    } else {
      put_centred(image, name, {left + c * cell + cell / 2, top + grid + 8 + names_height / 2}, kLabelText, kBlack);
    }
  }
  const int below_names = top + grid + 12 + names_height;
  put_centred(image, "predicted class", {left + grid / 2, below_names + axis_title / 2}, kLabelText, kBlack);
  put_centred(image, "shade: share of the true class's examples", {width / 2, below_names + axis_title + 10}, {0.42, 1},
              kGrey);
  put_vertical(image, "true class", {axis_title / 2 + 2, top + grid / 2}, kLabelText, kBlack);
  return image;
}

cv::Mat render_reliability_diagram(const std::vector<ReliabilityBin>& bins, double expected_calibration_error,
                                   const std::string& title) {
  if (bins.empty()) throw DataError("render_reliability_diagram: no confidence bins");
  const int plot = 400;  // square plot area in pixels
  const int left = 70, right = 30, top = 60, bottom = 100;
  const std::string heading = title + "  ECE = " + fixed(expected_calibration_error, 4);
  const Text legend_text{0.42, 1};
  const std::vector<std::string> legend = {"accuracy (count inside)", "mean confidence", "calibrated"};
  int legend_width = 0;
  for (const std::string& entry : legend) legend_width += 20 + text_size(entry, legend_text).width + 16;
  const int width = std::max({left + plot + right, text_size(heading, kTitleText).width + 40, left + legend_width});
  cv::Mat image(top + plot + bottom, width, CV_8UC3, kWhite);
  const auto px = [&](double x) { return left + static_cast<int>(std::lround(x * plot)); };
  const auto py = [&](double y) { return top + plot - static_cast<int>(std::lround(y * plot)); };

  put_centred(image, heading, {width / 2, top / 2 - 4}, kTitleText, kBlack);
  for (const ReliabilityBin& b : bins) {
    if (b.count == 0) continue;
    const cv::Rect bar(cv::Point(px(b.lower) + 1, py(b.accuracy)), cv::Point(px(b.upper) - 1, py(0.0)));
    cv::rectangle(image, bar, kBarColour, cv::FILLED);
    cv::rectangle(image, bar, kBlack, 1);
    // Tick at the bin's mean confidence: the gap to the bar top is the bin's calibration error.
    cv::line(image, {px(b.lower) + 3, py(b.mean_confidence)}, {px(b.upper) - 3, py(b.mean_confidence)}, kGapColour, 2,
             cv::LINE_AA);
    // The count sits inside the bar's top when the bar is tall enough, else just above it.
    const bool inside = py(0.0) - py(b.accuracy) > 24;
    put_centred(image, std::to_string(b.count),
                {(px(b.lower) + px(b.upper)) / 2, inside ? py(b.accuracy) + 11 : py(b.accuracy) - 10}, {0.4, 1},
                inside ? kWhite : kBlack);
  }
  cv::line(image, {px(0.0), py(0.0)}, {px(1.0), py(1.0)}, kGrey, 1, cv::LINE_AA);
  cv::rectangle(image, cv::Point(px(0.0), py(1.0)), cv::Point(px(1.0), py(0.0)), kBlack, 1);
  for (int t = 0; t <= 5; ++t) {
    const double v = t / 5.0;
    cv::line(image, {px(v), py(0.0)}, {px(v), py(0.0) + 5}, kBlack, 1);
    cv::line(image, {px(0.0) - 5, py(v)}, {px(0.0), py(v)}, kBlack, 1);
    put_centred(image, fixed(v, 1), {px(v), py(0.0) + 18}, kLabelText, kBlack);
    const cv::Size s = text_size(fixed(v, 1), kLabelText);
    cv::putText(image, fixed(v, 1), {px(0.0) - 9 - s.width, py(v) + s.height / 2}, kFont, kLabelText.scale, kBlack,
                kLabelText.thickness, cv::LINE_AA);
  }
  put_centred(image, "confidence (highest class probability)", {px(0.5), py(0.0) + 46}, kLabelText, kBlack);
  put_vertical(image, "accuracy", {16, py(0.5)}, kLabelText, kBlack);
  // Legend on one line under the axis title, outside the bars' way.
  const int legend_y = py(0.0) + 72;
  int x = left;
  const auto legend_entry = [&](const std::string& text) {
    cv::putText(image, text, {x + 20, legend_y + 5}, kFont, legend_text.scale, kBlack, legend_text.thickness, cv::LINE_AA);
    x += 20 + text_size(text, legend_text).width + 16;
  };
  cv::rectangle(image, cv::Rect(x, legend_y - 5, 14, 10), kBarColour, cv::FILLED);
  legend_entry(legend[0]);
  cv::line(image, {x, legend_y}, {x + 14, legend_y}, kGapColour, 2, cv::LINE_AA);
  legend_entry(legend[1]);
  cv::line(image, {x, legend_y}, {x + 14, legend_y}, kGrey, 1, cv::LINE_AA);
  legend_entry(legend[2]);
  return image;
}

std::vector<std::string> write_evaluation_plots(const ClassificationMetrics& metrics, const std::string& title,
                                                const std::string& path_stem) {
  const std::vector<std::string> paths = {path_stem + "_confusion.png", path_stem + "_reliability.png"};
  gpipm::viz::write_png(render_confusion_matrix(metrics.confusion, metrics.class_names, title), paths[0]);
  gpipm::viz::write_png(render_reliability_diagram(metrics.reliability, metrics.expected_calibration_error, title), paths[1]);
  return paths;
}

}  // namespace gpipm::learning
