#include "soak_plot.hpp"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cstdio>
#include <functional>
#include <map>
#include <stdexcept>

namespace gpipm::soak {

namespace {

const cv::Scalar kInk(40, 40, 40), kGrid(225, 225, 225), kWarmup(242, 242, 242);
const std::vector<cv::Scalar> kColours = {{180, 119, 31}, {14, 127, 255}, {44, 160, 44}, {40, 39, 214},
                                          {189, 103, 148}, {75, 86, 140}, {194, 119, 227}};

struct Panel {
  cv::Rect area;
  double x_max, y_min, y_max;
  cv::Point at(double x, double y) const {
    const double fx = x_max > 0 ? x / x_max : 0, fy = y_max > y_min ? (y - y_min) / (y_max - y_min) : 0.5;
    return {area.x + static_cast<int>(fx * area.width), area.y + area.height - static_cast<int>(fy * area.height)};
  }
};

void text(cv::Mat& img, const std::string& s, cv::Point p, double scale = 0.45, const cv::Scalar& c = kInk) {
  cv::putText(img, s, p, cv::FONT_HERSHEY_SIMPLEX, scale, c, 1, cv::LINE_AA);
}

Panel draw_axes(cv::Mat& img, cv::Rect area, const std::string& title, double x_max, double y_min, double y_max,
                double warmup) {
  if (y_max <= y_min) y_max = y_min + 1;
  const double pad = 0.08 * (y_max - y_min);
  Panel p{area, x_max, std::max(0.0, y_min - pad), y_max + pad};
  cv::rectangle(img, cv::Rect(p.at(0, p.y_max), p.at(warmup, p.y_min)), kWarmup, cv::FILLED);
  for (int i = 0; i <= 4; ++i) {
    const double y = p.y_min + (p.y_max - p.y_min) * i / 4.0;
    cv::line(img, p.at(0, y), p.at(x_max, y), kGrid);
    char label[32];
    std::snprintf(label, sizeof label, "%.0f", y);
    text(img, label, p.at(0, y) + cv::Point(-48, 4), 0.4);
    const double x = x_max * i / 4.0;
    std::snprintf(label, sizeof label, "%.1f", x);
    text(img, label, p.at(x, p.y_min) + cv::Point(-10, 16), 0.4);
  }
  cv::rectangle(img, area, kInk);
  text(img, title, {area.x, area.y - 8}, 0.5);
  return p;
}

void per_process(cv::Mat& img, cv::Rect area, const std::string& title, const std::vector<UsageSample>& usage,
                 const std::function<double(const UsageSample&)>& value, double x_max, double warmup) {
  std::map<std::string, std::vector<const UsageSample*>> by;
  double lo = 1e300, hi = -1e300;
  for (const auto& u : usage) {
    by[u.process].push_back(&u);
    lo = std::min(lo, value(u));
    hi = std::max(hi, value(u));
  }
  const Panel p = draw_axes(img, area, title, x_max, lo, hi, warmup);
  size_t k = 0;
  for (const auto& [name, samples] : by) {
    const cv::Scalar c = kColours[k % kColours.size()];
    for (size_t i = 1; i < samples.size(); ++i)
      cv::line(img, p.at(samples[i - 1]->minutes, value(*samples[i - 1])), p.at(samples[i]->minutes, value(*samples[i])),
               c, 2, cv::LINE_AA);
    text(img, name, {area.x + area.width + 10, area.y + 16 + 18 * static_cast<int>(k)}, 0.42, c);
    ++k;
  }
}

}  // namespace

void write_soak_png(const std::vector<UsageSample>& usage, const std::vector<CycleSample>& cycles,
                    double warmup_minutes, double total_minutes, const std::string& path) {
  const int w = 1100, panel_h = 220, left = 70, top = 50, gap = 70, plot_w = 800;
  cv::Mat img(top + 3 * (panel_h + gap), w, CV_8UC3, cv::Scalar(255, 255, 255));
  const double x_max = std::max(total_minutes, 1e-3);
  per_process(img, {left, top, plot_w, panel_h}, "resident memory (MB) over minutes", usage,
              [](const UsageSample& u) { return u.rss_mb; }, x_max, warmup_minutes);
  per_process(img, {left, top + panel_h + gap, plot_w, panel_h}, "open file descriptors over minutes", usage,
              [](const UsageSample& u) { return static_cast<double>(u.fds); }, x_max, warmup_minutes);
  double lo = 1e300, hi = -1e300;
  for (const auto& c : cycles) lo = std::min(lo, c.milliseconds), hi = std::max(hi, c.milliseconds);
  if (cycles.empty()) lo = 0, hi = 1;
  const Panel p = draw_axes(img, {left, top + 2 * (panel_h + gap), plot_w, panel_h}, "cycle time (ms) over minutes",
                            x_max, lo, hi, warmup_minutes);
  for (const auto& c : cycles) cv::circle(img, p.at(c.minutes, c.milliseconds), 2, kColours[0], cv::FILLED, cv::LINE_AA);
  if (!cv::imwrite(path, img)) throw std::runtime_error("cannot write '" + path + "'");
}

}  // namespace gpipm::soak
