#include <gpipm/component_loader.hpp>
#include <gpipm/component_parameters.hpp>
#include <gpipm/graph.hpp>
#include <gpipm/names.hpp>
#include <gpipm/parameter_msg.hpp>
#include <gpipm/parameter_value.hpp>
#include <gpipm/service.hpp>
#include <composition_interfaces/srv/list_nodes.hpp>
#include <composition_interfaces/srv/load_node.hpp>
#include <composition_interfaces/srv/unload_node.hpp>
#include <gpipm_container/load_node_extras.hpp>

#include <algorithm>
#include <iostream>
#include <optional>
#include <sstream>

#include "cli.hpp"

namespace gpipm::cli {

namespace ci = composition_interfaces::srv;

namespace {

constexpr const char* kListSuffix = "/_container/list_nodes";

// The containers discovery has seen so far (their node names).
std::vector<std::string> running_containers(std::chrono::milliseconds settle) {
  GraphView graph;
  graph.endpoints_after(settle);
  std::vector<std::string> containers;
  for (auto& s : graph.services_with_suffix(kListSuffix))
    containers.push_back(s.substr(0, s.size() - std::string(kListSuffix).size()));
  return containers;
}

// Calls a container's service. A container that discovery has not seen within a second is reported at once with
// the containers that are running, rather than after the whole timeout.
template <class Srv>
typename Srv::Response call_container(const std::string& container, const std::string& service,
                                      typename Srv::Request req, std::chrono::milliseconds timeout) {
  using namespace std::chrono_literals;
  const std::string name = absolute_name(container);
  Client<typename Srv::Request, typename Srv::Response> client(Context::default_context(),
                                                              name + "/_container/" + service);
  const auto first_look = std::min(timeout, std::chrono::milliseconds(1000));
  if (!client.wait_for_service(first_look)) {
    const std::vector<std::string> running = running_containers(100ms);
    if (std::find(running.begin(), running.end(), name) == running.end()) {
      std::string names;
      for (const auto& c : running) names += (names.empty() ? "" : ", ") + c;
      throw std::runtime_error("no container '" + name + "' is running (running: " +
                               (names.empty() ? std::string("none") : names) + "; see `gpipm component list`)");
    }
    if (!client.wait_for_service(timeout - first_look))
      throw std::runtime_error("container '" + name + "' does not answer (waited " + std::to_string(timeout.count()) +
                               " ms)");
  }
  return client.call(std::move(req), timeout);
}

}  // namespace

int component_list(Args& args) {
  const auto timeout = timeout_option(args, 3);
  auto words = args.positionals();
  std::vector<std::string> containers;
  if (!words.empty()) {
    containers.push_back(absolute_name(words[0]));
  } else {
    containers = running_containers(std::min(timeout, std::chrono::milliseconds(1500)));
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

namespace {

std::string shown_default(const DeclaredParameter& p) {
  if (!p.default_value.is_set()) return "(required)";
  const std::string text = p.default_value.to_string();
  return text == "''" ? "\"\"" : text;
}

std::string table_cell(const std::string& text) {
  std::string cell;
  for (char c : text) cell += c == '|' ? std::string("\\|") : std::string(1, c);
  return cell;
}

std::string range_text(const DeclaredParameter& p) {
  if (!p.min && !p.max) return "";
  std::ostringstream out;
  out << (p.min ? std::to_string(*p.min) : std::string("-inf")) << " .. "
      << (p.max ? std::to_string(*p.max) : std::string("inf"));
  return out.str();
}

void print_declarations(const ComponentInfo& c, bool markdown) {
  const std::optional<ComponentParameters> declared = find_component_parameters(c);
  if (markdown) {
    std::cout << "\n## " << c.class_name << "\n\n";
    if (!declared) {
      std::cout << "Declares its parameters only when constructed (no declaration file).\n";
      return;
    }
    std::cout << "Node name `" << declared->node_name << "`.\n\n| parameter | type | default | range | description |\n"
              << "|---|---|---|---|---|\n";
    for (const DeclaredParameter& p : declared->parameters)
      std::cout << "| `" << p.name << "` | " << to_string(p.type) << (p.read_only ? ", read-only" : "") << " | `"
                << shown_default(p) << "` | " << range_text(p) << " | " << table_cell(p.description) << " |\n";
    return;
  }
  if (!declared) {
    std::cout << "    (no declaration file: parameters are known only once it runs)\n";
    return;
  }
  for (const DeclaredParameter& p : declared->parameters) {
    std::cout << "    " << p.name << "  " << to_string(p.type) << (p.read_only ? ", read-only" : "") << " = "
              << shown_default(p);
    if (const std::string range = range_text(p); !range.empty()) std::cout << "  [" << range << "]";
    std::cout << "  " << p.description << "\n";
  }
}

}  // namespace

int component_types(Args& args) {
  const bool markdown = args.flag("--markdown");
  const bool verbose = args.flag("-v") || args.flag("--verbose") || markdown;
  auto words = args.positionals();
  if (markdown)
    std::cout << "# Component parameters\n\nWritten by `gpipm component types --markdown` from the declaration files "
                 "the components install (`component_parameters/<Class>.yaml`); do not edit by hand.\n";
  std::vector<ComponentInfo> components = find_all_components();
  std::sort(components.begin(), components.end(), [](const ComponentInfo& a, const ComponentInfo& b) {
    return a.class_name < b.class_name;
  });
  for (const auto& c : components) {
    if (!words.empty() && std::find(words.begin(), words.end(), c.package) == words.end()) continue;
    if (!markdown) std::cout << c.package << "  " << c.class_name << "\n";
    if (verbose) print_declarations(c, markdown);
  }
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
