#ifndef GPIPM_INTERFACES__TYPE_SUPPORT_HPP_
#define GPIPM_INTERFACES__TYPE_SUPPORT_HPP_

// The message types built into gpipm, for tools that do not know a type at compile time (topic echo, the
// recorder, bag export): found by DDS name or by ROS 2 name, with their schema texts and a decoder to YAML.

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "gpipm_interfaces/yaml_options.hpp"

namespace gpipm_interfaces {

struct TypeSupport {
  const char* type_name;      // DDS type name, "sensor_msgs::msg::dds_::PointCloud2_"
  const char* ros_type_name;  // "sensor_msgs/msg/PointCloud2"
  // The ROS 2 definition as rosbag2 stores it (MCAP schema encoding `ros2msg`): the type's own .msg text, then
  // each type it uses, after a line of 80 '=' and "MSG: pkg/Name".
  const char* ros2msg_schema;
  // The IDL of the type and everything it uses, dependencies first, in its DDS names (MCAP encoding `omgidl`).
  const char* omgidl_schema;
  // The type's own .msg text (what `ros2 interface show` prints, without the types it uses).
  const char* msg_definition;
  // YAML of a serialized sample (encapsulation header first), like `ros2 topic echo`. Throws CdrError.
  std::string (*cdr_to_yaml)(const void* data, std::size_t size, const YamlOptions& options);
};

// The type registered under a DDS name or a ROS 2 name ("pkg/msg/Name"; "pkg/Name" too), or nullptr.
const TypeSupport* find_type(std::string_view name);

// Every message type, sorted by DDS type name.
const std::vector<const TypeSupport*>& all_types();

}  // namespace gpipm_interfaces

#endif  // GPIPM_INTERFACES__TYPE_SUPPORT_HPP_
