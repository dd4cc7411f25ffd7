#include "gpipm_sorting/evaluation_plot.hpp"

#include <opencv2/imgproc.hpp>

#include "gpipm_viz/png_file.hpp"

#include <algorithm>
#include <cstdio>

namespace gpipm::sorting {

void write_evaluation_png(const std::vector<PolicyScore>& scores, const std::string& title, const std::string& path) {
  const int left = 70, top = 50, plot_h = 320, bottom = 50, slot = 130;
  const int n = std::max<int>(1, static_cast<int>(scores.size()));
  const int width = std::max(left + 30 + slot * n, 640), height = top + plot_h + bottom;
  cv::Mat img(height, width, CV_8UC3, cv::Scalar(255, 255, 255));
  const auto y_of = [&](double v) { return top + static_cast<int>((1.0 - std::clamp(v, 0.0, 1.0)) * plot_h); };
  const auto font = cv::FONT_HERSHEY_SIMPLEX;
  for (int k = 0; k <= 10; ++k) {
    const double v = k / 10.0;
    cv::line(img, {left, y_of(v)}, {left + slot * n, y_of(v)}, k % 5 ? cv::Scalar(235, 235, 235) : cv::Scalar(200, 200, 200));
    char label[8];
    std::snprintf(label, sizeof label, "%d %%", k * 10);
    cv::putText(img, label, {14, y_of(v) + 4}, font, 0.4, {0, 0, 0}, 1, cv::LINE_AA);
  }
  for (int i = 0; i < static_cast<int>(scores.size()); ++i) {
    const PolicyScore& s = scores[static_cast<std::size_t>(i)];
    const int x0 = left + slot * i + 25, x1 = x0 + slot - 50, xc = (x0 + x1) / 2;
    cv::rectangle(img, {x0, y_of(s.mean)}, {x1, y_of(0)}, s.policy == "random" ? cv::Scalar(180, 180, 180)
                                                                              : cv::Scalar(200, 140, 60), cv::FILLED);
    cv::line(img, {xc, y_of(s.mean - s.half_width)}, {xc, y_of(s.mean + s.half_width)}, {0, 0, 0}, 2, cv::LINE_AA);
    for (double v : {s.mean - s.half_width, s.mean + s.half_width})
      cv::line(img, {xc - 10, y_of(v)}, {xc + 10, y_of(v)}, {0, 0, 0}, 2, cv::LINE_AA);
    cv::line(img, {x0 - 6, y_of(s.pooled)}, {x1 + 6, y_of(s.pooled)}, {40, 40, 220}, 2, cv::LINE_AA);
    char value[32];
    std::snprintf(value, sizeof value, "%.1f +- %.1f", 100 * s.mean, 100 * s.half_width);
    cv::putText(img, value, {x0 - 4, y_of(s.mean + s.half_width) - 8}, font, 0.42, {0, 0, 0}, 1, cv::LINE_AA);
    cv::putText(img, s.policy, {x0, top + plot_h + 22}, font, 0.55, {0, 0, 0}, 1, cv::LINE_AA);
  }
  cv::putText(img, title, {left, 30}, font, 0.5, {0, 0, 0}, 1, cv::LINE_AA);
  cv::putText(img, "bar: mean per-world share in the right bin, whisker: 95 % CI, red tick: all objects pooled",
              {left, height - 12}, font, 0.38, {0, 0, 0}, 1, cv::LINE_AA);
  gpipm::viz::write_png(img, path);  // throws naming the path and why
}

}  // namespace gpipm::sorting
