// The ROS 2 command-line forms for configuring a node: --ros-args ... [--].
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "gpipm/parameter_file.hpp"

namespace gpipm {

struct NodeArguments {
  std::optional<std::string> node_name;       // -r __node:=name (also __name)
  std::optional<std::string> node_namespace;  // -r __ns:=/ns (absolute)
  std::vector<std::string> remaps;            // "from:=to" (or "node:from:=to"), in order
  std::vector<ParameterOverride> parameters;  // -p name:=value, source "command line"
  std::vector<std::string> parameter_files;   // --params-file FILE, in order (not loaded here)
  std::optional<std::string> log_level;       // --log-level LEVEL or NAME:=LEVEL, lower-cased
  std::vector<std::string> unparsed;          // everything outside --ros-args, argv[0] included,
                                              // so that it can serve as the program's own argv
};

// Supports, inside "--ros-args" sections (several are allowed; each ends at "--" or at the end):
//   -r / --remap from:=to        (__node:=name and __ns:=/ns set the name and namespace)
//   -p / --param name:=value     (value typed as YAML, see parse_parameter_value)
//   --params-file FILE
//   --log-level LEVEL | --log-level NAME:=LEVEL   (debug, info, warn, error, fatal)
// Throws std::invalid_argument naming the argument for an unknown flag, a flag without its
// value, a malformed from:=to, an invalid name, namespace, parameter value or log level.
NodeArguments parse_ros_args(int argc, const char* const* argv);
NodeArguments parse_ros_args(const std::vector<std::string>& arguments);

}  // namespace gpipm
