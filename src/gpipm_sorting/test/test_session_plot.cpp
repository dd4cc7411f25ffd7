// The session picture tells a refused action apart from a cycle in which nothing was chosen.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "gpipm_sorting/session_plot.hpp"

using namespace gpipm::sorting;

TEST(SessionPlot, ARefusedActionIsNotDrawnAsNone) {
  SessionResult s;
  s.policy = "gp_ipm";
  s.world = "test";
  for (const auto kind : {Decision::Kind::sort, Decision::Kind::none, Decision::Kind::isolate}) {
    CycleRecord c;
    c.cycle = static_cast<int>(s.cycles.size()) + 1;
    c.decision.kind = kind;
    c.executed = kind == Decision::Kind::isolate;  // the sort is refused; the isolation done
    s.cycles.push_back(c);
  }
  const auto path = std::filesystem::temp_directory_path() / ("session_plot_" + std::to_string(::getpid()) + ".png");
  write_session_png(s, path.string(), 0.8);
  const cv::Mat img = cv::imread(path.string());
  std::filesystem::remove(path);
  ASSERT_FALSE(img.empty());
  // The bar under the plot (left 70, top 50, plot 260 high, bar from 4 below it), at the middle of each cycle.
  const int step = 60, y = 50 + 260 + 15;
  const auto bar = [&](int i) { return img.at<cv::Vec3b>(y, 70 + step * i + step / 2); };
  EXPECT_NE(bar(0), bar(1)) << "the refused sort looks like a cycle without an action";
  EXPECT_NE(bar(0), bar(2)) << "the refused sort looks like a done isolation";
  EXPECT_NE(bar(0), cv::Vec3b(255, 255, 255)) << "no bar drawn";
}
