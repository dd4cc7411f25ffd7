#pragma once
// A tabletop cloud made without any file: an organized 640x480 x y z rgb cloud, as a Kinect-like camera 1 m
// above and in front of a table would see it, with a few boxes and cylinders on the table. It lets the demo
// run with no download; the simulator (gpipm_sim) replaces it with rendered worlds.
#include <sensor_msgs/msg/point_cloud2.hpp>

#include <cstdint>

namespace gpipm::perception {

struct SyntheticTabletopOptions {
  uint32_t width = 640;
  uint32_t height = 480;
  uint32_t objects = 4;
  uint32_t seed = 1;
  double fx = 525.0, fy = 525.0;  // Kinect-class focal length in pixels
};

sensor_msgs::msg::PointCloud2 make_synthetic_tabletop(const SyntheticTabletopOptions& options = {});

}  // namespace gpipm::perception
