#include "gpipm_calibration/error_plot.hpp"

#include <gpipm_viz/png_file.hpp>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cstdio>

#include "gpipm_calibration/calibration_error.hpp"

namespace gpipm::calibration {

std::vector<std::string> plot_labels(const std::vector<std::string>& names, size_t max_chars) {
  // The longest folder prefix (ending in '/') common to every name that has a folder ("Overall" has none).
  std::string prefix;
  bool first = true;
  for (const auto& n : names) {
    const size_t slash = n.rfind('/');
    if (slash == std::string::npos) continue;
    const std::string folder = n.substr(0, slash + 1);
    if (first) prefix = folder, first = false;
    size_t i = 0;
    while (i < prefix.size() && i < folder.size() && prefix[i] == folder[i]) ++i;
    prefix = prefix.substr(0, i);
  }
  prefix = prefix.substr(0, prefix.rfind('/') == std::string::npos ? 0 : prefix.rfind('/') + 1);
  std::vector<std::string> labels;
  for (const auto& n : names) {
    std::string label = n.compare(0, prefix.size(), prefix) == 0 ? n.substr(prefix.size()) : n;
    if (label.size() > max_chars && max_chars > 3) {
      const size_t tail = (max_chars - 3) / 2, head = max_chars - 3 - tail;
      label = label.substr(0, head) + "..." + label.substr(label.size() - tail);
    }
    labels.push_back(label);
  }
  return labels;
}

namespace {

constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;
constexpr double kLabelScale = 0.4;

// A label drawn upwards from (x centre, y top) so that long names need height, not width.
void draw_vertical_label(cv::Mat& image, const std::string& text, int x_centre, int y_top) {
  int baseline = 0;
  const cv::Size size = cv::getTextSize(text, kFont, kLabelScale, 1, &baseline);
  cv::Mat strip(size.height + baseline + 2, size.width + 2, CV_8UC3, cv::Scalar(255, 255, 255));
  cv::putText(strip, text, {1, size.height + 1}, kFont, kLabelScale, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  cv::Mat turned;
  cv::rotate(strip, turned, cv::ROTATE_90_COUNTERCLOCKWISE);
  const cv::Rect at(x_centre - turned.cols / 2, y_top, turned.cols, turned.rows);
  const cv::Rect fit = at & cv::Rect(0, 0, image.cols, image.rows);
  if (fit.area() > 0) turned(fit - at.tl()).copyTo(image(fit));
}

int longest_label_px(const std::vector<std::string>& labels) {
  int longest = 0, baseline = 0;
  for (const auto& l : labels) longest = std::max(longest, cv::getTextSize(l, kFont, kLabelScale, 1, &baseline).width);
  return longest;
}

}  // namespace

void write_error_plot_png(const ErrorTable& table, const std::string& path, const std::string& title) {
  std::vector<ErrorRow> rows = table.rows;
  if (table.overall.count > 0) rows.push_back(table.overall);  // a table without one would draw an empty bar
  std::vector<std::string> names;
  for (const auto& r : rows) names.push_back(r.label);
  const std::vector<std::string> labels = plot_labels(names);
  const int n = std::max<int>(1, static_cast<int>(rows.size()));
  const int left = 70, right = 20, top = 40, bottom = 16 + longest_label_px(labels);
  const int plot_h = 290, width = std::max(480, left + right + 60 * n), height = top + plot_h + bottom;
  cv::Mat image(height, width, CV_8UC3, cv::Scalar(255, 255, 255));
  double top_value = 0;
  for (const auto& r : rows) top_value = std::max({top_value, r.mean + r.std, r.rmse});
  if (!(top_value > 0)) top_value = 1;
  top_value *= 1.1;
  auto y_of = [&](double v) { return top + plot_h - static_cast<int>(v / top_value * plot_h); };
  const cv::Scalar black(0, 0, 0), grey(200, 200, 200);
  char text[64];
  for (int i = 0; i <= 4; ++i) {
    const double v = top_value * i / 4;
    cv::line(image, {left, y_of(v)}, {width - right, y_of(v)}, grey, 1);
    std::snprintf(text, sizeof text, "%.3g", v);
    cv::putText(image, text, {5, y_of(v) + 4}, kFont, 0.4, black, 1, cv::LINE_AA);
  }
  cv::line(image, {left, top}, {left, top + plot_h}, black, 1);
  cv::line(image, {left, top + plot_h}, {width - right, top + plot_h}, black, 1);
  const int slot = (width - left - right) / n;
  const bool has_overall = table.overall.count > 0;
  for (size_t i = 0; i < rows.size(); ++i) {
    const auto& r = rows[i];
    const int x0 = left + static_cast<int>(i) * slot + slot / 5, x1 = x0 + slot * 3 / 5;
    const bool overall = has_overall && i + 1 == rows.size();
    const cv::Scalar fill = overall ? cv::Scalar(60, 160, 60) : cv::Scalar(200, 120, 40);
    cv::rectangle(image, {x0, y_of(r.mean)}, {x1, top + plot_h}, fill, cv::FILLED);
    const int xc = (x0 + x1) / 2;
    cv::line(image, {xc, y_of(std::max(0.0, r.mean - r.std))}, {xc, y_of(r.mean + r.std)}, black, 1);
    cv::line(image, {xc - 5, y_of(r.mean + r.std)}, {xc + 5, y_of(r.mean + r.std)}, black, 1);
    cv::drawMarker(image, {xc, y_of(r.rmse)}, cv::Scalar(0, 0, 220), cv::MARKER_DIAMOND, 8, 2);
    draw_vertical_label(image, labels[i], xc, top + plot_h + 6);
  }
  cv::putText(image, title + " (" + table.unit + "; bar mean, whisker +-std, diamond RMSE)", {left, 25}, kFont, 0.45,
              black, 1, cv::LINE_AA);
  gpipm::viz::write_png(image, path);
}

}  // namespace gpipm::calibration
