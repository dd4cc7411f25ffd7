#pragma once
// The target detected in a set of images: which images showed it (with their points) and which did not.
#include <opencv2/core.hpp>

#include <string>
#include <vector>

#include "gpipm_calibration/calibration_target.hpp"

namespace gpipm::calibration {

struct TargetView {
  std::string name;                      // the image file (or any label) the points came from
  std::vector<cv::Point2f> image_points;  // in the order of CalibrationTarget::object_points()
};

struct TargetViews {
  cv::Size image_size;
  std::vector<TargetView> views;            // images where the whole target was found
  std::vector<std::string> without_target;  // images where it was not
};

// Loads each image and detects the target. Throws CalibrationError naming the file when an image is missing or
// unreadable, or when image sizes differ. Images without the target are listed, not fatal.
TargetViews detect_target_views(const std::vector<std::string>& image_paths, const CalibrationTarget& target);

}  // namespace gpipm::calibration
