#include "gpipm_container/component_manager.hpp"

#include <gpipm/parameter_msg.hpp>

namespace gpipm::container {

ComponentManager::ComponentManager(const std::string& name, const std::string& ns,
                                   std::shared_ptr<Executor> executor, Threading threading, NodeOptions options)
    : Node(name, ns, std::move(options)), executor_(std::move(executor)), threading_(threading) {
  load_service_ = create_service<msg::LoadNodeRequest, msg::LoadNodeReply>(
      "~/_container/load_node", [this](const msg::LoadNodeRequest& rq, msg::LoadNodeReply& rp) { rp = load(rq); });
  unload_service_ = create_service<msg::UnloadNodeRequest, msg::UnloadNodeReply>(
      "~/_container/unload_node",
      [this](const msg::UnloadNodeRequest& rq, msg::UnloadNodeReply& rp) { rp = unload(rq); });
  list_service_ = create_service<msg::ListNodesRequest, msg::ListNodesReply>(
      "~/_container/list_nodes", [this](const msg::ListNodesRequest&, msg::ListNodesReply& rp) { rp = list(); });
}

ComponentManager::~ComponentManager() {
  // First let no load/unload callback run (or still be running), then unload what is there.
  stop_callbacks();
  unload_all();
}

msg::LoadNodeReply ComponentManager::load(const msg::LoadNodeRequest& rq) {
  msg::LoadNodeReply rp;
  const std::string what = "loading " + rq.plugin_name + " from package " + rq.package_name;
  try {
    if (rq.parameter_sources.size() != rq.parameters.size() && !rq.parameter_sources.empty())
      throw std::invalid_argument("request has " + std::to_string(rq.parameters.size()) + " parameters but " +
                                  std::to_string(rq.parameter_sources.size()) + " parameter sources");
    // ROS 2 launch files pass use_intra_process_comms; here intra-process delivery is always on.
    for (const auto& extra : rq.extra_arguments) {
      const ParameterValue v = from_msg(extra.value);
      if (extra.name != "use_intra_process_comms" || v.type() != ParameterType::Bool)
        throw std::invalid_argument("unknown extra argument '" + extra.name + "' = " + v.to_string() +
                                    " (supported: use_intra_process_comms: true)");
      if (!v.get<bool>())
        throw std::invalid_argument("use_intra_process_comms: false is not supported; intra-process delivery is "
                                    "always on inside a container");
    }
    const ComponentInfo info = find_component(rq.package_name, rq.plugin_name);
    NodeOptions options;
    options.context = context();
    options.remap_rules = rq.remap_rules;
    if (!rq.node_name.empty()) options.remap_rules.push_back("__node:=" + rq.node_name);
    if (!rq.node_namespace.empty()) options.remap_rules.push_back("__ns:=" + rq.node_namespace);
    options.parameter_files = rq.parameter_files;
    for (size_t i = 0; i < rq.parameters.size(); ++i) {
      const std::string source = rq.parameter_sources.empty() ? "load request" : rq.parameter_sources[i];
      options.parameter_overrides.push_back({rq.parameters[i].name, from_msg(rq.parameters[i].value), source});
    }
    if (rq.log_level != 0) options.log_level = static_cast<LogLevel>(rq.log_level);

    Loaded c;
    c.plugin = rq.plugin_name;
    c.node = loader_.create(info, options);
    // Parameters nobody declared are almost always typos: refuse the component rather than ignore them.
    c.node->parameters().check_no_unused_overrides();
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

msg::UnloadNodeReply ComponentManager::unload(const msg::UnloadNodeRequest& rq) {
  msg::UnloadNodeReply rp;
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

msg::ListNodesReply ComponentManager::list() const {
  msg::ListNodesReply rp;
  std::lock_guard<std::mutex> lock(mutex_);
  for (const auto& [id, c] : loaded_) {
    rp.full_node_names.push_back(c.node->get_fully_qualified_name());
    rp.unique_ids.push_back(id);
    rp.plugin_names.push_back(c.plugin);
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

}  // namespace gpipm::container
