#include "gpipm_sorting/session_plot.hpp"

#include <opencv2/imgproc.hpp>

#include "gpipm_viz/png_file.hpp"

#include <algorithm>
#include <cstdio>

namespace gpipm::sorting {

namespace {

// The bar of one cycle: what was done, and a refused action apart from a cycle where nothing was chosen.
cv::Scalar action_colour(const CycleRecord& c) {
  if (c.decision.kind == Decision::Kind::none) return {190, 190, 190};
  if (!c.executed) return {150, 60, 150};
  if (c.decision.kind == Decision::Kind::isolate) return {220, 140, 40};
  return c.correct ? cv::Scalar(60, 170, 60) : cv::Scalar(40, 40, 220);
}

}  // namespace

void write_session_png(const SessionResult& s, const std::string& path, double threshold) {
  const int cycles = std::max<int>(1, static_cast<int>(s.cycles.size()));
  const int left = 70, right = 20, top = 50, plot_h = 260, bar_h = 26, bottom = 60;
  const int step = std::max(18, std::min(60, 900 / cycles));
  // Wide enough for the title and the legend even when the session is short.
  const int width = std::max(left + right + step * cycles, 900), height = top + plot_h + bar_h + bottom;
  cv::Mat img(height, width, CV_8UC3, cv::Scalar(255, 255, 255));
  const auto y_of = [&](double c) { return top + static_cast<int>((1.0 - c) * plot_h); };
  cv::rectangle(img, {left, top}, {left + step * cycles, top + plot_h}, {0, 0, 0}, 1);
  for (double c : {0.0, 0.25, 0.5, 0.75, 1.0}) {
    cv::line(img, {left - 4, y_of(c)}, {left, y_of(c)}, {0, 0, 0});
    char label[8];
    std::snprintf(label, sizeof label, "%.2f", c);
    cv::putText(img, label, {8, y_of(c) + 4}, cv::FONT_HERSHEY_SIMPLEX, 0.4, {0, 0, 0});
  }
  cv::line(img, {left, y_of(threshold)}, {left + step * cycles, y_of(threshold)}, {0, 140, 255}, 1, cv::LINE_AA);
  cv::putText(img, "threshold", {left + 4, y_of(threshold) - 4}, cv::FONT_HERSHEY_SIMPLEX, 0.35, {0, 140, 255});
  for (int i = 0; i < static_cast<int>(s.cycles.size()); ++i) {
    const CycleRecord& c = s.cycles[static_cast<std::size_t>(i)];
    const int x = left + step * i + step / 2;
    for (double conf : c.confidences) cv::circle(img, {x, y_of(conf)}, 3, {90, 90, 90}, cv::FILLED, cv::LINE_AA);
    cv::rectangle(img, {left + step * i + 1, top + plot_h + 4}, {left + step * (i + 1) - 1, top + plot_h + bar_h},
                  action_colour(c), cv::FILLED);
    if (i % std::max(1, cycles / 15) == 0)
      cv::putText(img, std::to_string(c.cycle), {x - 6, top + plot_h + bar_h + 16}, cv::FONT_HERSHEY_SIMPLEX, 0.4,
                  {0, 0, 0});
  }
  char title[256];
  std::snprintf(title, sizeof title, "%s on %s: %zu of %zu in the right bin, %zu wrong, %zu left, %d isolations",
                s.policy.c_str(), s.world.c_str(), s.correct, s.objects, s.wrong, s.left, s.investigations);
  cv::putText(img, title, {left, 30}, cv::FONT_HERSHEY_SIMPLEX, 0.5, {0, 0, 0}, 1, cv::LINE_AA);
  cv::putText(img, "cycle  (dots: confidence of each object on the table; bar: green right bin, red wrong bin, "
                   "blue isolate, purple refused, grey none)",
              {left, height - 16}, cv::FONT_HERSHEY_SIMPLEX, 0.35, {0, 0, 0}, 1, cv::LINE_AA);
  gpipm::viz::write_png(img, path);  // throws naming the path and why
}

}  // namespace gpipm::sorting
