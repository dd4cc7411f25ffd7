#pragma once
// Conversion between the PointCloud2 message and PCL's PointXYZRGBA cloud, the type the segmentation works on.
#include <sensor_msgs/msg/point_cloud2.hpp>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <string>

#include "gpipm_perception/cloud_io.hpp"

namespace gpipm::perception {

// Keeps width and height (an organized cloud stays organized). Fields x, y, z must be FLOAT32; the colour comes
// from a 4-byte field named "rgb" or "rgba" (FLOAT32 or UINT32, the packed PCL layout); without one every point
// is white. Throws CloudError naming what is wrong (inconsistent sizes, missing or mistyped field, big-endian data).
pcl::PointCloud<pcl::PointXYZRGBA>::Ptr to_pcl(const sensor_msgs::msg::PointCloud2& cloud);

// load_pcd then to_pcl; a conversion error names the file too.
pcl::PointCloud<pcl::PointXYZRGBA>::Ptr load_pcd_as_pcl(const std::string& path);

// A dense 16-byte layout: x y z FLOAT32 at 0, 4, 8 and rgba UINT32 at 12. Width, height and is_dense are kept.
sensor_msgs::msg::PointCloud2 to_message(const pcl::PointCloud<pcl::PointXYZRGBA>& cloud,
                                              const std::string& frame_id);

}  // namespace gpipm::perception
