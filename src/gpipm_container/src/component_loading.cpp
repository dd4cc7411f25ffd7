#include "component_loading.hpp"

#include <composition_interfaces/srv/load_node.hpp>
#include <gpipm/names.hpp>
#include <gpipm/parameter_msg.hpp>
#include <gpipm/parameter_value.hpp>
#include <gpipm/service.hpp>

#include "gpipm_container/load_node_extras.hpp"

namespace gpipm::launch {

using composition_interfaces::srv::LoadNode;

namespace {

rcl_interfaces::msg::Parameter parameter_msg(const std::string& name, const std::string& value_text) {
  rcl_interfaces::msg::Parameter m;
  m.name = name;
  m.value = to_msg(parse_parameter_value(value_text));
  return m;
}

LoadNode::Request make_load_request(const ComposableNodeSpec& n) {
  LoadNode::Request rq;
  rq.package_name = n.pkg;
  rq.plugin_name = n.plugin;
  rq.node_name = n.name;
  rq.node_namespace = n.ns;
  for (const auto& r : n.remaps) rq.remap_rules.push_back(r.from + ":=" + r.to);
  std::vector<std::string> files, sources;
  for (const auto& p : n.params) {
    if (!p.file.empty()) {
      files.push_back(p.file);
      continue;
    }
    rq.parameters.push_back(parameter_msg(p.name, p.value_text));
    sources.push_back(p.source);
  }
  if (!files.empty())
    rq.extra_arguments.push_back(container::string_array_argument(container::kParameterFilesArgument, files));
  if (!sources.empty())
    rq.extra_arguments.push_back(container::string_array_argument(container::kParameterSourcesArgument, sources));
  for (const auto& p : n.extra_args) rq.extra_arguments.push_back(parameter_msg(p.name, p.value_text));
  return rq;
}

bool has_components(const LaunchPlan& plan) {
  for (const auto& c : plan.containers)
    if (!c.nodes.empty()) return true;
  return false;
}

}  // namespace

std::string load_service_name(const ContainerSpec& c) {
  return fully_qualified_node_name(c.ns.empty() ? "/" : c.ns, c.name) + "/_container/load_node";
}

ComponentLoading::ComponentLoading(const LaunchPlan& plan, std::chrono::milliseconds container_timeout,
                                   std::chrono::milliseconds load_timeout, LaunchOutput& out)
    : plan_(plan), container_timeout_(container_timeout), load_timeout_(load_timeout), out_(out) {}

ComponentLoading::~ComponentLoading() { stop(); }

void ComponentLoading::report_failure(const std::string& what) {
  out_.say("error: " + what);
  failed_ = true;
}

// One request per component; false (and failed()) when one fails.
bool ComponentLoading::load_components(const std::shared_ptr<Context>& ctx, const ContainerSpec& c) {
  const std::string service = load_service_name(c);
  Client<LoadNode::Request, LoadNode::Response> client(ctx, service);
  if (!client.wait_for_service(container_timeout_)) {
    if (stopping_) return false;
    report_failure("container '" + c.name + "' did not offer " + service + " within " +
                   std::to_string(container_timeout_.count()) + " ms");
    return false;
  }
  for (const auto& n : c.nodes) {
    if (stopping_) return false;
    const auto reply = client.call(make_load_request(n), load_timeout_);
    if (!reply.success) {
      report_failure(n.source + ": " + reply.error_message);
      return false;
    }
    out_.say("loaded " + n.plugin + " as " + reply.full_node_name + " into '" + c.name + "'");
  }
  return true;
}

void ComponentLoading::start() {
  if (!has_components(plan_)) return;
  loader_.t = std::thread([this] {
    try {
      auto ctx = Context::default_context();
      {
        std::lock_guard<std::mutex> lock(ctx_mutex_);
        loader_context_ = ctx;
      }
      for (const auto& c : plan_.containers)
        if (!c.nodes.empty() && !load_components(ctx, c)) return;
    } catch (const std::exception& e) {
      if (!stopping_) report_failure(std::string("loading components: ") + e.what());
    }
  });
}

std::set<std::string> ComponentLoading::load_participants(const ContainerSpec& c) {
  if (!graph_) graph_ = std::make_unique<GraphView>(Context::default_context());
  const std::string service = load_service_name(c);
  std::set<std::string> out;
  for (const auto& e : graph_->endpoints())
    if (!e.is_publication && e.kind == NameKind::Request && e.name == service) out.insert(e.participant);
  return out;
}

// False when stopped or timed out (the latter reported).
bool ComponentLoading::wait_for_fresh_service(GraphView& view, const ContainerSpec& c,
                                              const std::set<std::string>& stale) {
  const std::string service = load_service_name(c);
  const auto end = std::chrono::steady_clock::now() + container_timeout_;
  for (;;) {
    for (const auto& e : view.endpoints())
      if (!e.is_publication && e.kind == NameKind::Request && e.name == service && stale.count(e.participant) == 0)
        return true;
    if (stopping_) return false;
    if (std::chrono::steady_clock::now() > end) {
      report_failure("restarted container '" + c.name + "' did not offer " + service + " within " +
                     std::to_string(container_timeout_.count()) + " ms");
      return false;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

void ComponentLoading::reload(const ContainerSpec& c, int restart, std::set<std::string> stale) {
  reloaders_.emplace_back();
  reloaders_.back().t = std::thread([this, &c, restart, stale = std::move(stale)] {
    try {
      auto ctx = Context::default_context();
      GraphView view(ctx);
      if (!wait_for_fresh_service(view, c, stale)) return;
      if (load_components(ctx, c))
        out_.say("components of '" + c.name + "' loaded again (restart " + std::to_string(restart) + ")");
    } catch (const std::exception& e) {
      if (!stopping_) report_failure("loading components into restarted '" + c.name + "': " + e.what());
    }
  });
}

void ComponentLoading::stop() {
  stopping_ = true;
  {
    std::lock_guard<std::mutex> lock(ctx_mutex_);
    if (loader_context_) loader_context_->shutdown("launch ended");  // interrupts a pending load call
  }
  if (loader_.t.joinable()) loader_.t.join();
  reloaders_.clear();  // joins them
}

}  // namespace gpipm::launch
