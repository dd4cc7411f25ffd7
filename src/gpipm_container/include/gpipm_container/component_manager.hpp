#pragma once
// The heart of a component container: serves ~/_container/load_node, unload_node and list_nodes as rclcpp's
// container does (composition_interfaces, so `ros2 component` works against it), creates components from the
// installed index, and runs them on the container's executor (or, isolated, each on its own single-threaded
// executor thread). Any failure while loading is returned to the caller with the reason; the container keeps
// serving.
#include <composition_interfaces/srv/list_nodes.hpp>
#include <composition_interfaces/srv/load_node.hpp>
#include <composition_interfaces/srv/unload_node.hpp>

#include <gpipm/component_loader.hpp>
#include <gpipm/executor.hpp>
#include <gpipm/node.hpp>

#include <map>
#include <memory>
#include <mutex>
#include <thread>

namespace gpipm::container {

namespace ci = composition_interfaces::srv;

class ComponentManager : public Node {
 public:
  enum class Threading { Shared, Isolated };

  // `executor` runs this node and, unless isolated, every loaded component.
  ComponentManager(const std::string& name, const std::string& ns, std::shared_ptr<Executor> executor,
                   Threading threading, NodeOptions options = {});
  ~ComponentManager() override;

  ci::LoadNode::Response load(const ci::LoadNode::Request& request);
  ci::UnloadNode::Response unload(const ci::UnloadNode::Request& request);
  ci::ListNodes::Response list() const;
  // Unloads every component, newest first (on shutdown).
  void unload_all();

 private:
  struct Loaded {
    std::string plugin;
    std::unique_ptr<Node> node;
    std::unique_ptr<Executor> own_executor;  // isolated threading only
    std::thread thread;
  };
  void destroy(Loaded& c);

  std::shared_ptr<Executor> executor_;
  Threading threading_;
  ComponentLoader loader_;
  mutable std::mutex mutex_;
  uint64_t next_id_ = 1;
  std::map<uint64_t, Loaded> loaded_;
  std::shared_ptr<Service<ci::LoadNode::Request, ci::LoadNode::Response>> load_service_;
  std::shared_ptr<Service<ci::UnloadNode::Request, ci::UnloadNode::Response>> unload_service_;
  std::shared_ptr<Service<ci::ListNodes::Request, ci::ListNodes::Response>> list_service_;
};

}  // namespace gpipm::container
