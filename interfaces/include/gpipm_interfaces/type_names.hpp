#ifndef GPIPM_INTERFACES__TYPE_NAMES_HPP_
#define GPIPM_INTERFACES__TYPE_NAMES_HPP_

// ROS 2's two spellings of a type: the DDS type name rmw puts on the wire (`sensor_msgs::msg::dds_::PointCloud2_`)
// and the ROS name tools print and rosbag2 stores (`sensor_msgs/msg/PointCloud2`).

#include <string>

namespace gpipm_interfaces {

// "sensor_msgs/msg/PointCloud2" -> "sensor_msgs::msg::dds_::PointCloud2_"; a name that is not "pkg/kind/Name" is
// returned unchanged (DDS names, and the type names older gpipm files used as schema names).
std::string dds_type_name(const std::string& ros_name);
// "sensor_msgs::msg::dds_::PointCloud2_" -> "sensor_msgs/msg/PointCloud2"; other names unchanged.
std::string ros_type_name(const std::string& dds_name);

}  // namespace gpipm_interfaces

#endif  // GPIPM_INTERFACES__TYPE_NAMES_HPP_
