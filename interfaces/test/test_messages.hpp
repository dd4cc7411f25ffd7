#ifndef GPIPM_INTERFACES_TEST__TEST_MESSAGES_HPP_
#define GPIPM_INTERFACES_TEST__TEST_MESSAGES_HPP_

// Fully populated sample messages shared by the tests.

#include <cstddef>

#include "sensor_msgs/msg/camera_info.hpp"
#include "composition_interfaces/srv/load_node.hpp"
#include "sensor_msgs/msg/point_cloud2.hpp"
#include "tf2_msgs/msg/tf_message.hpp"

namespace gpipm_interfaces::test {

// An unorganized x/y/z/rgb cloud with `data_bytes` bytes of data (rounded down to whole points).
sensor_msgs::msg::PointCloud2 make_cloud(std::size_t data_bytes);
tf2_msgs::msg::TFMessage make_tf_message();
composition_interfaces::srv::LoadNode::Request make_load_node_request();
sensor_msgs::msg::CameraInfo make_camera_info();

}  // namespace gpipm_interfaces::test

#endif  // GPIPM_INTERFACES_TEST__TEST_MESSAGES_HPP_
