#pragma once
// What gpipm's launcher and `gpipm component load` send beyond ROS 2's composition_interfaces/srv/LoadNode, as
// extra arguments (rclcpp's container ignores extra arguments it does not know): where each parameter came from,
// for errors that name the launch file's line, and the parameter files to load. A ROS 2 `ros2 component load`
// sends neither; the parameters are then "from the load request".
#include <rcl_interfaces/msg/parameter.hpp>

#include <string>
#include <vector>

namespace gpipm::container {

inline constexpr const char* kParameterSourcesArgument = "gpipm.parameter_sources";  // string[], one per parameter
inline constexpr const char* kParameterFilesArgument = "gpipm.parameter_files";      // string[]

// A string-array extra argument.
rcl_interfaces::msg::Parameter string_array_argument(const std::string& name, const std::vector<std::string>& values);

}  // namespace gpipm::container
