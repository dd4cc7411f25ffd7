#include "gpipm_calibration/error_plot.hpp"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cstdio>

#include "gpipm_calibration/calibration_error.hpp"

namespace gpipm::calibration {

void write_error_plot_png(const ErrorTable& table, const std::string& path, const std::string& title) {
  const int width = std::max(480, 90 + 60 * static_cast<int>(table.rows.size() + 1)), height = 400;
  const int left = 70, right = 20, top = 40, bottom = 70;
  cv::Mat image(height, width, CV_8UC3, cv::Scalar(255, 255, 255));
  double top_value = 0;
  for (const auto& r : table.rows) top_value = std::max({top_value, r.mean + r.std, r.rmse});
  top_value = std::max(top_value, table.overall.mean + table.overall.std);
  if (!(top_value > 0)) top_value = 1;
  top_value *= 1.1;
  const int plot_h = height - top - bottom;
  auto y_of = [&](double v) { return top + plot_h - static_cast<int>(v / top_value * plot_h); };
  const cv::Scalar black(0, 0, 0), grey(200, 200, 200);
  char text[64];
  for (int i = 0; i <= 4; ++i) {
    const double v = top_value * i / 4;
    cv::line(image, {left, y_of(v)}, {width - right, y_of(v)}, grey, 1);
    std::snprintf(text, sizeof text, "%.3g", v);
    cv::putText(image, text, {5, y_of(v) + 4}, cv::FONT_HERSHEY_SIMPLEX, 0.4, black, 1, cv::LINE_AA);
  }
  cv::line(image, {left, top}, {left, top + plot_h}, black, 1);
  cv::line(image, {left, top + plot_h}, {width - right, top + plot_h}, black, 1);
  std::vector<ErrorRow> rows = table.rows;
  rows.push_back(table.overall);
  const int slot = (width - left - right) / static_cast<int>(rows.size());
  for (size_t i = 0; i < rows.size(); ++i) {
    const auto& r = rows[i];
    const int x0 = left + static_cast<int>(i) * slot + slot / 5, x1 = x0 + slot * 3 / 5;
    const cv::Scalar fill = i + 1 == rows.size() ? cv::Scalar(60, 160, 60) : cv::Scalar(200, 120, 40);
    cv::rectangle(image, {x0, y_of(r.mean)}, {x1, top + plot_h}, fill, cv::FILLED);
    const int xc = (x0 + x1) / 2;
    cv::line(image, {xc, y_of(std::max(0.0, r.mean - r.std))}, {xc, y_of(r.mean + r.std)}, black, 1);
    cv::line(image, {xc - 5, y_of(r.mean + r.std)}, {xc + 5, y_of(r.mean + r.std)}, black, 1);
    cv::drawMarker(image, {xc, y_of(r.rmse)}, cv::Scalar(0, 0, 220), cv::MARKER_DIAMOND, 8, 2);
    std::string label = r.label.size() > 9 ? r.label.substr(r.label.size() - 9) : r.label;
    cv::putText(image, label, {x0 - 4, top + plot_h + 18 + 14 * static_cast<int>(i % 2)}, cv::FONT_HERSHEY_SIMPLEX,
                0.35, black, 1, cv::LINE_AA);
  }
  cv::putText(image, title + " (" + table.unit + "; bar mean, whisker +-std, diamond RMSE)", {left, 25},
              cv::FONT_HERSHEY_SIMPLEX, 0.45, black, 1, cv::LINE_AA);
  if (!cv::imwrite(path, image)) throw CalibrationError(path + ": cannot write PNG");
}

}  // namespace gpipm::calibration
