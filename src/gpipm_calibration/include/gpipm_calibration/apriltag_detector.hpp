#pragma once
// One AprilTag's four corners in an image (libapriltag), in the order of apriltag_object_points().
#include <opencv2/core.hpp>

#include <optional>
#include <vector>

#include "gpipm_calibration/handeye_dataset.hpp"

namespace gpipm::calibration {

bool apriltag_available();  // false when the library was built without libapriltag

// Corners (sub-pixel) of the tag with tag.id (or the first tag when id < 0); nullopt when not seen. Throws for an
// unknown family or a build without libapriltag.
std::optional<std::vector<cv::Point2f>> detect_apriltag(const cv::Mat& image, const AprilTagTarget& tag);

}  // namespace gpipm::calibration
