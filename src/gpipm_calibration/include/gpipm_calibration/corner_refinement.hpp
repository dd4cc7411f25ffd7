#pragma once
// Sub-pixel refinement of detected grid corners with a search window sized to the squares actually seen: a window
// wider than a square takes in the neighbouring corners' edges and can pull a corner several pixels off.
#include <opencv2/core.hpp>

#include <vector>

namespace gpipm::calibration {

// Half-width (px, cornerSubPix's winSize) for corners laid out row by row on a cols x rows grid: a third of the
// smallest distance between neighbouring corners, within [2, 11].
int subpixel_half_window(const std::vector<cv::Point2f>& corners, cv::Size grid);

// cornerSubPix over a grey image with that window.
void refine_grid_corners(const cv::Mat& grey, std::vector<cv::Point2f>& corners, cv::Size grid);

}  // namespace gpipm::calibration
