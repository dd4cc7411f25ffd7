#include <gpipm/component_loader.hpp>
#include <gpipm/graph.hpp>
#include <gpipm/names.hpp>
#include <gpipm/parameter_msg.hpp>
#include <gpipm/parameter_value.hpp>
#include <gpipm/service.hpp>
#include <composition_interfaces/srv/list_nodes.hpp>
#include <composition_interfaces/srv/load_node.hpp>
#include <composition_interfaces/srv/unload_node.hpp>
#include <gpipm_container/load_node_extras.hpp>

#include <iostream>

#include "cli.hpp"

namespace gpipm::cli {

namespace ci = composition_interfaces::srv;

namespace {

template <class Srv>
typename Srv::Response call_container(const std::string& container, const std::string& service,
                                      typename Srv::Request req, std::chrono::milliseconds timeout) {
  return call_service<typename Srv::Request, typename Srv::Response>(
      absolute_name(container) + "/_container/" + service, std::move(req), timeout,
      "container '" + absolute_name(container) + "' (see `gpipm component list`)");
}

}  // namespace

int component_list(Args& args) {
  const auto timeout = timeout_option(args, 3);
  auto words = args.positionals();
  std::vector<std::string> containers;
  if (!words.empty()) {
    containers.push_back(absolute_name(words[0]));
  } else {
    GraphView graph;
    graph.endpoints_after(std::min(timeout, std::chrono::milliseconds(1500)));
    for (auto& s : graph.services_with_suffix("/_container/list_nodes"))
      containers.push_back(s.substr(0, s.size() - std::string("/_container/list_nodes").size()));
  }
  for (const auto& c : containers) {
    const auto rep = call_container<ci::ListNodes>(c, "list_nodes", {}, timeout);
    std::cout << c << "\n";
    for (size_t i = 0; i < rep.unique_ids.size() && i < rep.full_node_names.size(); ++i)
      std::cout << "  " << rep.unique_ids[i] << "  " << rep.full_node_names[i] << "\n";
  }
  if (containers.empty()) std::cout << "no containers found\n";
  return 0;
}

int component_types(Args& args) {
  auto words = args.positionals();
  for (const auto& c : find_all_components())
    if (words.empty() || c.package == words[0]) std::cout << c.package << "  " << c.class_name << "\n";
  return 0;
}

int component_load(Args& args) {
  const auto timeout = timeout_option(args, 30);
  ci::LoadNode::Request rq;
  rq.node_name = args.option("--node-name", "-n").value_or("");
  rq.node_namespace = args.option("--namespace").value_or("");
  rq.remap_rules = args.options("--remap", "-r");
  const std::vector<std::string> files = args.options("--params-file");
  std::vector<std::string> sources;
  for (const auto& p : args.options("--param", "-p")) {
    const auto eq = p.find(":=");
    if (eq == std::string::npos || eq == 0) throw UsageError("parameter '" + p + "' is not NAME:=VALUE");
    rcl_interfaces::msg::Parameter m;
    m.name = p.substr(0, eq);
    m.value = to_msg(parse_parameter_value(p.substr(eq + 2)));
    rq.parameters.push_back(std::move(m));
    sources.push_back("command line -p " + p);
  }
  if (!files.empty())
    rq.extra_arguments.push_back(container::string_array_argument(container::kParameterFilesArgument, files));
  if (!sources.empty())
    rq.extra_arguments.push_back(container::string_array_argument(container::kParameterSourcesArgument, sources));
  auto words = args.positionals();
  if (words.size() != 3) throw UsageError("expected CONTAINER PACKAGE PLUGIN");
  rq.package_name = words[1];
  rq.plugin_name = words[2];
  const auto rep = call_container<ci::LoadNode>(words[0], "load_node", rq, timeout);
  if (!rep.success) {
    std::cerr << "failed: " << rep.error_message << "\n";
    return 1;
  }
  std::cout << "loaded component " << rep.unique_id << " into '" << absolute_name(words[0]) << "' with name '"
            << rep.full_node_name << "'\n";
  return 0;
}

int component_unload(Args& args) {
  const auto timeout = timeout_option(args, 10);
  auto words = args.positionals();
  if (words.size() != 2) throw UsageError("expected CONTAINER ID");
  ci::UnloadNode::Request rq;
  try {
    rq.unique_id = std::stoull(words[1]);
  } catch (const std::exception&) {
    throw UsageError("component id '" + words[1] + "' is not a number");
  }
  const auto rep = call_container<ci::UnloadNode>(words[0], "unload_node", rq, timeout);
  if (!rep.success) {
    std::cerr << "failed: " << rep.error_message << "\n";
    return 1;
  }
  std::cout << "unloaded component " << rq.unique_id << " from '" << absolute_name(words[0]) << "'\n";
  return 0;
}

}  // namespace gpipm::cli
