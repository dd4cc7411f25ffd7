#include "gpipm_container/component_manager.hpp"

#include <gpipm/component_parameters.hpp>
#include <gpipm/names.hpp>
#include <gpipm/parameter_msg.hpp>

#include "gpipm_container/load_node_extras.hpp"

namespace gpipm::container {

ComponentManager::ComponentManager(const std::string& name, const std::string& ns,
                                   std::shared_ptr<Executor> executor, Threading threading, NodeOptions options)
    : Node(name, ns, std::move(options)), executor_(std::move(executor)), threading_(threading) {
  load_service_ = create_service<ci::LoadNode::Request, ci::LoadNode::Response>(
      "~/_container/load_node",
      [this](const ci::LoadNode::Request& rq, ci::LoadNode::Response& rp) { rp = load(rq); });
  unload_service_ = create_service<ci::UnloadNode::Request, ci::UnloadNode::Response>(
      "~/_container/unload_node",
      [this](const ci::UnloadNode::Request& rq, ci::UnloadNode::Response& rp) { rp = unload(rq); });
  list_service_ = create_service<ci::ListNodes::Request, ci::ListNodes::Response>(
      "~/_container/list_nodes",
      [this](const ci::ListNodes::Request&, ci::ListNodes::Response& rp) { rp = list(); });
}

ComponentManager::~ComponentManager() {
  // First let no load/unload callback run (or still be running), then unload what is there.
  stop_callbacks();
  unload_all();
}

namespace {

std::vector<std::string> string_array(const ParameterValue& v, const std::string& name) {
  if (v.type() != ParameterType::StringArray && !(v.type() == ParameterType::NotSet))
    throw std::invalid_argument("extra argument '" + name + "' must be a string array, not " + v.to_string());
  return v.type() == ParameterType::NotSet ? std::vector<std::string>{} : v.get<std::vector<std::string>>();
}

std::string joined_lines(const std::vector<std::string>& lines) {
  std::string text;
  for (const std::string& line : lines) text += (text.empty() ? "" : "\n") + line;
  return text;
}

// Every problem with the parameters a load request gives (names, types, ranges), found from the component's
// declaration file before its constructor runs, so that a typo is reported all at once and nothing has started.
void check_requested_parameters(const ComponentParameters& declared, const ci::LoadNode::Request& rq,
                                const NodeOptions& options) {
  const std::string name = rq.node_name.empty() ? declared.node_name : rq.node_name;
  if (name.empty()) return;
  const std::string ns = rq.node_namespace.empty() ? "/" : rq.node_namespace;
  const std::string fqn = fully_qualified_node_name(ns.front() == '/' ? ns : "/" + ns, name);
  std::vector<ParameterOverride> overrides;
  for (const std::string& file : options.parameter_files) {
    auto from_file = load_parameter_file(file, fqn);
    overrides.insert(overrides.end(), from_file.begin(), from_file.end());
  }
  overrides.insert(overrides.end(), options.parameter_overrides.begin(), options.parameter_overrides.end());
  const std::vector<std::string> problems = check_overrides(declared, fqn, overrides);
  if (!problems.empty()) throw std::invalid_argument(joined_lines(problems));
}

// The node options a load request asks for: its remaps, name, parameters (with the sources gpipm's launcher
// sends) and log level. Throws std::invalid_argument for an extra argument this container does not support.
NodeOptions node_options_for(const ci::LoadNode::Request& rq, std::shared_ptr<Context> context) {
  std::vector<std::string> parameter_sources, parameter_files;
  // What ROS 2 launch and `ros2 component load` may pass (rclcpp's container knows these), and gpipm's own.
  for (const auto& extra : rq.extra_arguments) {
    const ParameterValue v = from_msg(extra.value);
    if (extra.name == kParameterSourcesArgument) {
      parameter_sources = string_array(v, extra.name);
    } else if (extra.name == kParameterFilesArgument) {
      parameter_files = string_array(v, extra.name);
    } else if (extra.name == "use_intra_process_comms" || extra.name == "forward_global_arguments" ||
               extra.name == "enable_rosout") {
      if (v.type() != ParameterType::Bool)
        throw std::invalid_argument("extra argument '" + extra.name + "' must be a boolean, not " + v.to_string());
      // Intra-process delivery is always on inside a container; a process has no global arguments to forward.
      if (extra.name == "use_intra_process_comms" && !v.get<bool>())
        throw std::invalid_argument("use_intra_process_comms: false is not supported; intra-process delivery is "
                                    "always on inside a container");
    } else {
      throw std::invalid_argument("unknown extra argument '" + extra.name + "' = " + v.to_string() +
                                  " (supported: use_intra_process_comms, forward_global_arguments, enable_rosout)");
    }
  }
  if (parameter_sources.size() != rq.parameters.size() && !parameter_sources.empty())
    throw std::invalid_argument("request has " + std::to_string(rq.parameters.size()) + " parameters but " +
                                std::to_string(parameter_sources.size()) + " parameter sources");
  NodeOptions options;
  options.context = std::move(context);
  options.remap_rules = rq.remap_rules;
  if (!rq.node_name.empty()) options.remap_rules.push_back("__node:=" + rq.node_name);
  if (!rq.node_namespace.empty()) options.remap_rules.push_back("__ns:=" + rq.node_namespace);
  options.parameter_files = parameter_files;
  for (size_t i = 0; i < rq.parameters.size(); ++i) {
    const std::string source = parameter_sources.empty() ? "load request" : parameter_sources[i];
    options.parameter_overrides.push_back({rq.parameters[i].name, from_msg(rq.parameters[i].value), source});
  }
  if (rq.log_level != 0) options.log_level = static_cast<LogLevel>(rq.log_level);
  return options;
}

// Constructs the component, checked against its declaration file before (the request's parameters) and after
// (what its code declared), and refused when a parameter it was given is one it does not declare.
std::unique_ptr<Node> create_checked(ComponentLoader& loader, const ComponentInfo& info, const NodeOptions& options,
                                     const ci::LoadNode::Request& rq) {
  const std::optional<ComponentParameters> declared = find_component_parameters(info);
  if (declared) check_requested_parameters(*declared, rq, options);
  std::unique_ptr<Node> node = loader.create(info, options);
  if (declared) {
    // The file is the parameters' documentation and what launch --print checks: it must say what the code does.
    const std::vector<std::string> drift = compare_declarations(*declared, node->parameters().list());
    if (!drift.empty())
      throw ComponentError(joined_lines(drift) + "\n(write the file anew with lib/gpipm_container/describe_component " +
                           rq.plugin_name + ")");
  }
  // Parameters nobody declared are almost always typos: refuse the component rather than ignore them.
  node->parameters().check_no_unused_overrides();
  return node;
}

}  // namespace

ci::LoadNode::Response ComponentManager::load(const ci::LoadNode::Request& rq) {
  ci::LoadNode::Response rp;
  const std::string what = "loading " + rq.plugin_name + " from package " + rq.package_name;
  try {
    const NodeOptions options = node_options_for(rq, context());
    Loaded c;
    c.plugin = rq.plugin_name;
    c.node = create_checked(loader_, find_component(rq.package_name, rq.plugin_name), options, rq);
    rp.full_node_name = c.node->get_fully_qualified_name();
    {
      // Checked and registered under one lock: two concurrent loads of one name cannot both succeed.
      std::lock_guard<std::mutex> lock(mutex_);
      for (const auto& [id, other] : loaded_)
        if (other.node->get_fully_qualified_name() == rp.full_node_name)
          throw std::invalid_argument("a node named " + rp.full_node_name + " is already loaded (id " +
                                      std::to_string(id) + ")");
      rp.unique_id = next_id_++;
      loaded_.emplace(rp.unique_id, std::move(c));
    }
    Loaded* slot = nullptr;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      slot = &loaded_.at(rp.unique_id);  // std::map elements stay where they are
    }
    Loaded& placed = *slot;
    if (threading_ == Threading::Isolated) {
      placed.own_executor = std::make_unique<SingleThreadedExecutor>(context());
      placed.own_executor->add_node(*placed.node);
      placed.thread = std::thread([ex = placed.own_executor.get(), name = rp.full_node_name, this] {
        try {
          ex->spin();
        } catch (const std::exception& e) {
          // One component's executor failing must not terminate the container.
          get_logger().error("executor of %s stopped: %s", name.c_str(), e.what());
        }
      });
    } else {
      executor_->add_node(*placed.node);
    }
    rp.success = true;
    get_logger().info("loaded %s as %s (id %llu)", rq.plugin_name.c_str(), rp.full_node_name.c_str(),
                      static_cast<unsigned long long>(rp.unique_id));
  } catch (const std::exception& e) {
    rp.success = false;
    rp.full_node_name.clear();
    rp.error_message = what + " failed: " + e.what();
    get_logger().error("%s", rp.error_message.c_str());
  }
  return rp;
}

void ComponentManager::destroy(Loaded& c) {
  if (c.own_executor) {
    c.own_executor->cancel();
    if (c.thread.joinable()) c.thread.join();
  } else {
    executor_->remove_node(*c.node);
  }
  c.node->stop_callbacks();
  c.node.reset();
}

ci::UnloadNode::Response ComponentManager::unload(const ci::UnloadNode::Request& rq) {
  ci::UnloadNode::Response rp;
  Loaded c;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = loaded_.find(rq.unique_id);
    if (it == loaded_.end()) {
      rp.success = false;
      rp.error_message = "no component with id " + std::to_string(rq.unique_id) + " in container " +
                         get_fully_qualified_name();
      return rp;
    }
    c = std::move(it->second);
    loaded_.erase(it);
  }
  const std::string name = c.node->get_fully_qualified_name();
  destroy(c);
  get_logger().info("unloaded %s (id %llu)", name.c_str(), static_cast<unsigned long long>(rq.unique_id));
  rp.success = true;
  return rp;
}

ci::ListNodes::Response ComponentManager::list() const {
  ci::ListNodes::Response rp;
  std::lock_guard<std::mutex> lock(mutex_);
  for (const auto& [id, c] : loaded_) {
    rp.full_node_names.push_back(c.node->get_fully_qualified_name());
    rp.unique_ids.push_back(id);
  }
  return rp;
}

void ComponentManager::unload_all() {
  for (;;) {
    Loaded c;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (loaded_.empty()) return;
      auto it = std::prev(loaded_.end());
      c = std::move(it->second);
      loaded_.erase(it);
    }
    destroy(c);
  }
}

rcl_interfaces::msg::Parameter string_array_argument(const std::string& name, const std::vector<std::string>& values) {
  rcl_interfaces::msg::Parameter p;
  p.name = name;
  p.value = to_msg(ParameterValue(values));
  return p;
}

}  // namespace gpipm::container
