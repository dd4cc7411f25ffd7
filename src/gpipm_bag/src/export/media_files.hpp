#pragma once

// Decoded sensor messages as files a viewer opens: PointCloud2 as PCD (v0.7, binary) and Image as
// PNG. The messages are found by their member names (ROS sensor_msgs layout), not by a compiled type.

#include <string>

#include "gpipm_bag/cdr_decoder.hpp"

namespace gpipm::bag::detail {

// Writes `cloud` (a decoded PointCloud2) to `path`; throws std::runtime_error naming the member
// that is missing or inconsistent. Returns the number of points written.
std::size_t write_point_cloud_pcd(const DecodedValue& cloud, const std::string& path);

// Writes `image` (a decoded Image) as PNG: rgb8, bgr8, rgba8, bgra8, mono8 / 8UC1 as 8-bit,
// mono16 / 16UC1 as 16-bit gray, 32FC1 (depth in metres) as 16-bit gray in millimetres (0 where
// the depth is not finite, not positive or beyond 65.535 m). Other encodings throw, naming it.
void write_image_png(const DecodedValue& image, const std::string& path);

}  // namespace gpipm::bag::detail
