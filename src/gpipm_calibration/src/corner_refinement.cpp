#include "gpipm_calibration/corner_refinement.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace gpipm::calibration {

int subpixel_half_window(const std::vector<cv::Point2f>& corners, cv::Size grid) {
  constexpr int kMin = 2, kMax = 11;  // kMax: OpenCV's customary 11 (23x23 px) for large squares
  double spacing = std::numeric_limits<double>::infinity();
  auto at = [&](int r, int c) { return corners[static_cast<size_t>(r * grid.width + c)]; };
  if (corners.size() != static_cast<size_t>(grid.area())) return kMin;
  for (int r = 0; r < grid.height; ++r)
    for (int c = 0; c < grid.width; ++c) {
      if (c + 1 < grid.width) spacing = std::min(spacing, static_cast<double>(cv::norm(at(r, c + 1) - at(r, c))));
      if (r + 1 < grid.height) spacing = std::min(spacing, static_cast<double>(cv::norm(at(r + 1, c) - at(r, c))));
    }
  if (!std::isfinite(spacing)) return kMin;
  // A third keeps the window's edge a third of a square short of the next corner.
  return std::clamp(static_cast<int>(spacing / 3.0), kMin, kMax);
}

void refine_grid_corners(const cv::Mat& grey, std::vector<cv::Point2f>& corners, cv::Size grid) {
  const int half = subpixel_half_window(corners, grid);
  cv::cornerSubPix(grey, corners, cv::Size(half, half), cv::Size(-1, -1),
                   cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 30, 0.01));
}

}  // namespace gpipm::calibration
