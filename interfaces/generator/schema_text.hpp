#pragma once
// The schema texts of a message, from the type model: ROS 2 .msg text (rosbag2's `ros2msg` MCAP schema) and IDL
// in DDS names (MCAP's `omgidl`).
#include <map>
#include <string>

#include "gpipm_interfaces/type_model.hpp"

namespace gpipm_idlc {

using Messages = std::map<std::string, const gpipm_interfaces::model::Message*>;  // by full name

// The message's own .msg text: constants, then fields (`std_msgs/Header header`, `float64[9] k`, `uint8[] data`).
std::string msg_text(const gpipm_interfaces::model::Message& m);

// msg_text of the message, then of every message it uses (depth first, each once), each after a line of 80 '='
// and "MSG: pkg/Name", as rosbag2 concatenates them.
std::string ros2msg_schema(const gpipm_interfaces::model::Message& m, const Messages& all);

// IDL of every message it uses (dependencies first) and of itself, in rmw's DDS names
// (`module sensor_msgs { module msg { module dds_ { struct PointCloud2_ ...`).
std::string omgidl_schema(const gpipm_interfaces::model::Message& m, const Messages& all);

}  // namespace gpipm_idlc
