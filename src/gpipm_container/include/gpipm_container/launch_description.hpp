// The launch file (*.launch.yaml) parser: turns a file shaped like a ROS 2 YAML launch file into
// a LaunchPlan of containers, their composable nodes, and standalone nodes. Nothing is started
// here; every problem is reported before anything runs.
//
//   launch:
//     - arg: {name: scene, default: kitchen_mixed, description: "..."}
//     - let: {name: tag, value: "$(var scene)_2"}
//     - node_container:
//         {pkg: gpipm_container, exec: component_container, name: perception, namespace: "",
//          required: true, host: robot, launch-prefix: "heaptrack -o /tmp/perception",
//          composable_node: [{pkg: gpipm_sim, plugin: gpipm_sim::RgbdSensor, name: sensor,
//                             namespace: "", param: [{from: config/sim.params.yaml},
//                             {name: scene, value: $(var scene)}],
//                             remap: [{from: cloud, to: /sensor/points}],
//                             extra_arg: [{name: use_intra_process_comms, value: true}]}]}
//     - node: {pkg: gpipm_bag, exec: record, name: recorder, args: "--all -o sessions/",
//              required: false, respawn: false, param: [...], remap: [...]}
//     - include: {file: other.launch.yaml, arg: [{name: a, value: b}]}
//     - set_env: {name: GPIPM_DDS_PROFILE, value: $(var dds)}   # before every node and container
//
// Semantics:
// - Actions run in order: $(var x) sees the args and lets defined above it.
// - An included file starts with a fresh scope holding only the args the include passes; it must
//   declare each of them (like the command line for the top file). Its nodes join the plan.
// - Namespaces are stored absolute ("/" for the root, no trailing '/'). A relative or empty
//   container/node namespace is taken from the root; a composable node's relative or empty
//   namespace is taken relative to its container's namespace.
// - A null value of an optional key (e.g. "namespace:") counts as the empty string.
// - Parameter values are typed like YAML/ROS after substitution: a plain scalar such as
//   "$(var rate)" that substitutes to "30" is an integer, a quoted one stays a string, and a plain
//   scalar that substitutes to nothing is the empty string.
// - Relative param files and include files are found in the launch file's directory, then in each
//   of its ancestors, then in the current directory; param files are validated on load.
#pragma once

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "gpipm_container/substitution.hpp"

namespace gpipm::launch {

// what() begins with "path:line:column: " and names the key.
class LaunchError : public std::runtime_error {
 public:
  LaunchError(const std::string& path, int line, int column, const std::string& message);
  const std::string& path() const { return path_; }
  int line() const { return line_; }
  int column() const { return column_; }
  const std::string& message() const { return message_; }

 private:
  std::string path_;
  int line_;
  int column_;
  std::string message_;
};

// One "param" (or "extra_arg") entry: a file (`file` set, name/value_text empty) or a value.
struct ParamEntry {
  std::string file;  // resolved absolute path of a validated parameter file, or empty
  std::string name;
  std::string value_text;  // canonical YAML flow text: gpipm::parse_parameter_value(value_text)
                           // gives the typed value (e.g. "30", "'30'", "[1, 2]", "kitchen")
  std::string source;      // "launch.yaml:12"
};

struct Remap {
  std::string from, to;
};

struct ComposableNodeSpec {
  std::string pkg, plugin, name, ns;
  std::vector<ParamEntry> params;
  std::vector<Remap> remaps;
  std::vector<ParamEntry> extra_args;
  std::string source;
};

// What the launcher does when the process fails (a non-zero status, or a signal the launcher did not send): start it
// again after `delay_s` (a container with its components loaded again), at most `max_retries` times (-1: no limit).
// Unlike ROS 2 launch, an exit with status 0 is not respawned: the process has done its job.
struct RespawnPolicy {
  bool enabled = false;
  double delay_s = 1.0;
  int max_retries = -1;
};

// What a container and a standalone node have in common: the process the launcher starts (a container is
// required unless it says otherwise, a node is not).
struct ProcessSpec {
  std::string pkg, exec, name, ns, host;
  std::vector<std::string> prefix;  // launch-prefix: what the process runs under (valgrind, heaptrack, gdb --args)
  bool required = false;
  RespawnPolicy respawn;
  std::string source;
};

struct ContainerSpec : ProcessSpec {
  ContainerSpec() { required = true; }
  std::vector<ComposableNodeSpec> nodes;
};

struct NodeSpec : ProcessSpec {
  std::vector<std::string> args;  // "args" split like a shell does (whitespace, '...', "...")
  std::vector<ParamEntry> params;
  std::vector<Remap> remaps;
};

// One set_env action: the launcher sets it in its own environment before it starts anything, so every process
// and the launcher's own DDS participant see it.
struct EnvironmentSetting {
  std::string name, value, source;
};

struct LaunchPlan {
  std::string file;                         // the top launch file, as given
  std::map<std::string, std::string> args;  // the top file's args with their final values
  std::vector<EnvironmentSetting> environment;  // in file order
  std::vector<ContainerSpec> containers;    // in file order (includes expanded in place)
  std::vector<NodeSpec> nodes;
  std::string to_string() const;  // human-readable, for `gpipm launch --print`
};

// "a 'b c' d" -> {a, "b c", d}: whitespace separates, '...' and "..." group (no escapes, no expansion).
// Throws std::invalid_argument on an unterminated quote.
std::vector<std::string> split_words(const std::string& text);

// "/" + "cam" -> "/cam"; "/robot" + "cam" -> "/robot/cam".
std::string fully_qualified_name(const std::string& ns, const std::string& name);

// Parses and checks `path` and everything it includes. `cli_args` are the values of the file's
// declared args (see parse_launch_arguments). Throws LaunchError.
LaunchPlan load_launch_file(const std::string& path,
                            const std::map<std::string, std::string>& cli_args,
                            const PathResolver& resolver = {});

// {"scene:=kitchen", "rate:=30"} -> {{"scene", "kitchen"}, {"rate", "30"}}. Throws
// std::invalid_argument naming the argument for a missing ":=", an invalid name or a name given
// twice.
std::map<std::string, std::string> parse_launch_arguments(
    const std::vector<std::string>& arguments);

}  // namespace gpipm::launch
