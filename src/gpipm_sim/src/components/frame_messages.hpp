#pragma once
// A rendered frame as the messages a real RGB-D driver publishes: an organized xyz+rgb cloud in the camera
// frame, the colour image, the depth image (32FC1, metres), camera info, and the ground-truth object id per
// pixel (32SC1: -1 nothing, 0 table, >= 1 the world object's id).
#include <sensor_msgs/msg/camera_info.hpp>
#include <std_msgs/msg/header.hpp>
#include <sensor_msgs/msg/image.hpp>
#include <sensor_msgs/msg/point_cloud2.hpp>

#include "gpipm_sim/rgbd_camera.hpp"

namespace gpipm::sim::messages {


// Each sets every field of `out`, keeping its buffers' capacity (the sensor fills the same messages every frame:
// Publisher::loan()).
// x y z FLOAT32 at 0, 4, 8 and packed rgba UINT32 at 12 (PCL's layout), 16 bytes per point, NaN kept.
void to_cloud(const RgbdFrame& frame, const std_msgs::msg::Header& header, sensor_msgs::msg::PointCloud2& out);
void to_colour_image(const RgbdFrame& frame, const std_msgs::msg::Header& header, sensor_msgs::msg::Image& out);
void to_depth_image(const RgbdFrame& frame, const std_msgs::msg::Header& header, sensor_msgs::msg::Image& out);
void to_id_image(const RgbdFrame& frame, const std_msgs::msg::Header& header, sensor_msgs::msg::Image& out);
sensor_msgs::msg::CameraInfo to_camera_info(const CameraIntrinsics& intrinsics, const std_msgs::msg::Header& header);

}  // namespace gpipm::sim::messages
