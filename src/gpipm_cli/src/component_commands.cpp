#include <gpipm/component_loader.hpp>
#include <gpipm/graph.hpp>
#include <gpipm/names.hpp>
#include <gpipm/parameter_msg.hpp>
#include <gpipm/parameter_value.hpp>
#include <gpipm/service.hpp>
#include <gpipm_interfaces/msg/list_nodes_reply.hpp>
#include <gpipm_interfaces/msg/list_nodes_request.hpp>
#include <gpipm_interfaces/msg/load_node_reply.hpp>
#include <gpipm_interfaces/msg/load_node_request.hpp>
#include <gpipm_interfaces/msg/unload_node_reply.hpp>
#include <gpipm_interfaces/msg/unload_node_request.hpp>

#include <iostream>

#include "cli.hpp"

namespace gpipm::cli {

namespace msg = gpipm_interfaces::msg;

namespace {

std::chrono::milliseconds timeout_of(Args& args, double fallback_s) {
  return std::chrono::milliseconds(static_cast<int64_t>(args.number("--timeout", fallback_s) * 1000));
}

std::string container_fqn(const std::string& name) { return name.front() == '/' ? name : "/" + name; }

template <class Req, class Rep>
Rep call_container(const std::string& container, const std::string& service, Req req,
                   std::chrono::milliseconds timeout) {
  Client<Req, Rep> client(Context::default_context(), container_fqn(container) + "/_container/" + service);
  if (!client.wait_for_service(timeout))
    throw std::runtime_error("no container '" + container_fqn(container) + "' answers (waited " +
                             std::to_string(timeout.count()) + " ms); see `gpipm component list`");
  return client.call(std::move(req), timeout);
}

}  // namespace

int component_list(Args& args) {
  const auto timeout = timeout_of(args, 3);
  auto words = args.positionals();
  std::vector<std::string> containers;
  if (!words.empty()) {
    containers.push_back(container_fqn(words[0]));
  } else {
    GraphView graph;
    graph.endpoints_after(std::min(timeout, std::chrono::milliseconds(1500)));
    for (auto& s : graph.services_with_suffix("/_container/list_nodes"))
      containers.push_back(s.substr(0, s.size() - std::string("/_container/list_nodes").size()));
  }
  for (const auto& c : containers) {
    const auto rep = call_container<msg::ListNodesRequest, msg::ListNodesReply>(c, "list_nodes", {}, timeout);
    std::cout << c << "\n";
    for (size_t i = 0; i < rep.unique_ids.size(); ++i)
      std::cout << "  " << rep.unique_ids[i] << "  " << rep.full_node_names[i] << "  ("
                << (i < rep.plugin_names.size() ? rep.plugin_names[i] : "?") << ")\n";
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
  const auto timeout = timeout_of(args, 30);
  msg::LoadNodeRequest rq;
  rq.node_name = args.option("--node-name", "-n").value_or("");
  rq.node_namespace = args.option("--namespace").value_or("");
  rq.remap_rules = args.options("--remap", "-r");
  rq.parameter_files = args.options("--params-file");
  for (const auto& p : args.options("--param", "-p")) {
    const auto eq = p.find(":=");
    if (eq == std::string::npos || eq == 0) throw UsageError("parameter '" + p + "' is not NAME:=VALUE");
    msg::Parameter m;
    m.name = p.substr(0, eq);
    m.value = to_msg(parse_parameter_value(p.substr(eq + 2)));
    rq.parameters.push_back(std::move(m));
    rq.parameter_sources.push_back("command line -p " + p);
  }
  auto words = args.positionals();
  if (words.size() != 3) throw UsageError("expected CONTAINER PACKAGE PLUGIN");
  rq.package_name = words[1];
  rq.plugin_name = words[2];
  const auto rep = call_container<msg::LoadNodeRequest, msg::LoadNodeReply>(words[0], "load_node", rq, timeout);
  if (!rep.success) {
    std::cerr << "failed: " << rep.error_message << "\n";
    return 1;
  }
  std::cout << "loaded component " << rep.unique_id << " into '" << container_fqn(words[0]) << "' with name '"
            << rep.full_node_name << "'\n";
  return 0;
}

int component_unload(Args& args) {
  const auto timeout = timeout_of(args, 10);
  auto words = args.positionals();
  if (words.size() != 2) throw UsageError("expected CONTAINER ID");
  msg::UnloadNodeRequest rq;
  try {
    rq.unique_id = std::stoull(words[1]);
  } catch (const std::exception&) {
    throw UsageError("component id '" + words[1] + "' is not a number");
  }
  const auto rep =
      call_container<msg::UnloadNodeRequest, msg::UnloadNodeReply>(words[0], "unload_node", rq, timeout);
  if (!rep.success) {
    std::cerr << "failed: " << rep.error_message << "\n";
    return 1;
  }
  std::cout << "unloaded component " << rq.unique_id << " from '" << container_fqn(words[0]) << "'\n";
  return 0;
}

}  // namespace gpipm::cli
