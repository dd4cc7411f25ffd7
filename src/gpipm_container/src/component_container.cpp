// component_container / component_container_mt / component_container_isolated: a process that hosts components
// loaded over request/reply. Usage: component_container [--ros-args -r __node:=NAME -r __ns:=/NS ...]
#include <gpipm/context.hpp>
#include <gpipm/executor.hpp>
#include <gpipm/ros_args.hpp>

#include <CLI/CLI.hpp>

#include <algorithm>
#include <iostream>
#include <string>
#include <vector>

#include "gpipm_container/component_manager.hpp"

#ifndef GPIPM_CONTAINER_THREADING
#define GPIPM_CONTAINER_THREADING 0  // 0 single, 1 multi, 2 isolated
#endif

namespace {

constexpr const char* kUsage =
    " [--ros-args -r __node:=NAME -r __ns:=/NS -p name:=value --params-file F --log-level L]\n"
    "Hosts components loaded with `gpipm component load` or by `gpipm launch`.\n"
    "Services: <node>/_container/load_node, unload_node, list_nodes.\n";

// Its own option is --help; the rest is ROS's --ros-args (gpipm/ros_args.hpp). Throws CLI::ParseError naming an
// argument that is neither.
bool help_asked(std::vector<std::string> own_arguments) {
  CLI::App app("component_container");
  app.set_help_flag();
  bool help = false;
  app.add_flag("-h,--help", help);
  std::reverse(own_arguments.begin(), own_arguments.end());  // CLI11 takes them last first
  app.parse(own_arguments);
  return help;
}

}  // namespace

// Hosts components until SIGINT/SIGTERM; the exit code.
static int run_container(const gpipm::NodeArguments& args) {
  using namespace gpipm;
  try {
    install_signal_handlers();
    NodeOptions options;
    options.parameter_overrides = args.parameters;
    options.parameter_files = args.parameter_files;
    options.remap_rules = args.remaps;
    if (args.log_level) options.log_level = parse_log_level(*args.log_level);
    std::shared_ptr<Executor> executor;
    if (GPIPM_CONTAINER_THREADING == 1)
      executor = std::make_shared<MultiThreadedExecutor>();
    else
      executor = std::make_shared<SingleThreadedExecutor>();
    const auto threading = GPIPM_CONTAINER_THREADING == 2 ? container::ComponentManager::Threading::Isolated
                                                          : container::ComponentManager::Threading::Shared;
    auto manager = std::make_shared<container::ComponentManager>(
        args.node_name.value_or("component_container"), args.node_namespace.value_or("/"), executor, threading,
        options);
    executor->add_node(*manager);
    manager->get_logger().info("container %s ready (domain %d, %s)", manager->get_fully_qualified_name().c_str(),
                               manager->context()->domain_id(), manager->context()->config_source().c_str());
    executor->spin();
    manager->get_logger().info("shutting down: %s", manager->context()->shutdown_reason().c_str());
    manager->stop_callbacks();  // no load or unload may still be running while we unload
    manager->unload_all();
    executor->remove_node(*manager);
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "[FATAL] [component_container]: " << e.what() << std::endl;
    return 1;
  }
}

int main(int argc, char** argv) {
  gpipm::NodeArguments args;
  try {
    args = gpipm::parse_ros_args(argc, argv);
    const auto& own = args.unparsed;
    if (help_asked(std::vector<std::string>(own.empty() ? own.end() : own.begin() + 1, own.end()))) {
      std::cout << "usage: " << argv[0] << kUsage;
      return 0;
    }
  } catch (const CLI::ParseError& e) {
    std::cerr << argv[0] << ": " << e.what() << "\nusage: " << argv[0] << kUsage;
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "[FATAL] [component_container]: " << e.what() << std::endl;
    return 1;
  }
  return run_container(args);
}
