#pragma once
// Reading point clouds from PCD files into the PointCloud2 message layout (the same field layout PCL uses), and
// checking that a cloud message is consistent before anyone indexes into it.
#include <sensor_msgs/msg/point_cloud2.hpp>

#include <stdexcept>
#include <string>

namespace gpipm::perception {

class CloudError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Throws CloudError naming the file and the reason (missing, a directory, empty, not PCD, no DATA line, sizes that
// disagree with each other or with the file, non-numeric ASCII data), before PCL's reader sees the file.
void check_pcd_file(const std::string& path);

// check_pcd_file, then PCL's reader. Throws CloudError naming the file and the reason.
sensor_msgs::msg::PointCloud2 load_pcd(const std::string& path);

// Throws CloudError describing the first inconsistency (width*height vs data size, point_step vs fields,
// row_step, fields past the point end). `what` names the cloud in the message.
void validate_cloud(const sensor_msgs::msg::PointCloud2& cloud, const std::string& what = "cloud");

// The 16-byte point layout PCL uses for coloured clouds: x, y, z FLOAT32 at 0, 4, 8 and a 4-byte colour field
// `color_name` ("rgb" or "rgba") of type `color_datatype` at 12. Sets fields and point_step, nothing else.
void set_xyz_color_layout(sensor_msgs::msg::PointCloud2& cloud, const char* color_name, uint8_t color_datatype);

// Points whose x, y and z are all finite (a PCL/ROS cloud marks missing depth with NaN).
size_t count_finite_points(const sensor_msgs::msg::PointCloud2& cloud);

}  // namespace gpipm::perception
