// component_container / component_container_mt / component_container_isolated: a process that hosts components
// loaded over request/reply. Usage: component_container [--ros-args -r __node:=NAME -r __ns:=/NS ...]
#include <gpipm/context.hpp>
#include <gpipm/executor.hpp>
#include <gpipm/ros_args.hpp>

#include <cstring>
#include <iostream>

#include "gpipm_container/component_manager.hpp"

#ifndef GPIPM_CONTAINER_THREADING
#define GPIPM_CONTAINER_THREADING 0  // 0 single, 1 multi, 2 isolated
#endif

int main(int argc, char** argv) {
  using namespace gpipm;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--help") == 0 || std::strcmp(argv[i], "-h") == 0) {
      std::cout << "usage: " << argv[0]
                << " [--ros-args -r __node:=NAME -r __ns:=/NS -p name:=value --params-file F --log-level L]\n"
                   "Hosts components loaded with `gpipm component load` or by `gpipm launch`.\n"
                   "Services: <node>/_container/load_node, unload_node, list_nodes.\n";
      return 0;
    }
  }
  try {
    install_signal_handlers();
    const NodeArguments args = parse_ros_args(argc, argv);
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
