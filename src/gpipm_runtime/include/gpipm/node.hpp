#pragma once
// A named, namespaced unit of a process: publishers, subscriptions, timers, services, parameters, a logger.
// Topic names are resolved with ROS rules (relative to the namespace, "~" private) and the node's remap rules.
// Components derive from Node and are constructed with NodeOptions by the container.
#include <chrono>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include "gpipm/clock.hpp"
#include "gpipm/context.hpp"
#include "gpipm/logger.hpp"
#include "gpipm/names.hpp"
#include "gpipm/parameter_store.hpp"
#include "gpipm/parameter_value.hpp"
#include "gpipm/publisher.hpp"
#include "gpipm/qos.hpp"
#include "gpipm/service.hpp"
#include "gpipm/subscription.hpp"
#include "gpipm/timer.hpp"
#include "gpipm/waitable.hpp"

namespace rcl_interfaces::msg {
struct Log;
}
namespace rosgraph_msgs::msg {
struct Clock;
}

namespace gpipm {

class ParameterServices;
struct NodeIdentity;

struct NodeOptions {
  std::shared_ptr<Context> context;                  // default: Context::default_context()
  std::vector<std::string> remap_rules;              // "from:=to", "node:from:=to", "__node:=x", "__ns:=/y"
  std::vector<ParameterOverride> parameter_overrides;
  std::vector<std::string> parameter_files;          // applied before parameter_overrides
  std::optional<LogLevel> log_level;
  bool start_parameter_services = true;              // ~/list_parameters, ~/get_parameters
  bool publish_logs = true;                          // log records on /rosout

  NodeOptions& remap(std::string rule) { remap_rules.push_back(std::move(rule)); return *this; }
  NodeOptions& parameter(std::string name, ParameterValue value) {
    parameter_overrides.push_back({std::move(name), std::move(value), "NodeOptions"});
    return *this;
  }
  NodeOptions& with_context(std::shared_ptr<Context> c) { context = std::move(c); return *this; }
};

class Node {
 public:
  Node(const std::string& name, const std::string& node_namespace = "", NodeOptions options = {});
  explicit Node(const std::string& name, NodeOptions options) : Node(name, "", std::move(options)) {}
  virtual ~Node();
  Node(const Node&) = delete;
  Node& operator=(const Node&) = delete;

  const std::string& get_name() const { return name_; }
  const std::string& get_namespace() const { return namespace_; }
  const std::string& get_fully_qualified_name() const { return fqn_; }
  Logger& get_logger() { return logger_; }
  std::shared_ptr<Context> context() const { return context_; }
  std::shared_ptr<WaitableSet> waitables() const { return waitables_; }
  ParameterStore& parameters() { return *parameters_; }
  // System time, or /clock time when the parameter use_sim_time is true.
  const std::shared_ptr<Clock>& get_clock() const { return clock_; }
  Time now() const { return clock_->now(); }

  // The fully qualified topic or service name after expansion and remapping.
  std::string resolve_name(const std::string& name) const;

  template <class T>
  std::shared_ptr<Publisher<T>> create_publisher(const std::string& topic, const QoS& qos = QoS::reliable(),
                                                 const PublisherOptions& options = {}) {
    auto pub = std::make_shared<Publisher<T>>(context_, resolve_name(topic), qos, options);
    graph_node_.add_writer(pub->writer());
    return pub;
  }

  // callback: void(const std::shared_ptr<const T>&) or void(const T&)
  template <class T, class F>
  std::shared_ptr<Subscription<T>> create_subscription(const std::string& topic, const QoS& qos, F&& callback) {
    typename Subscription<T>::Callback cb;
    if constexpr (std::is_invocable_v<F&, const std::shared_ptr<const T>&>) {
      cb = std::forward<F>(callback);
    } else {
      static_assert(std::is_invocable_v<F&, const T&>, "subscription callback must take const T& or shared_ptr");
      cb = [f = std::forward<F>(callback)](const std::shared_ptr<const T>& m) mutable { f(*m); };
    }
    auto sub = std::make_shared<Subscription<T>>(context_, resolve_name(topic), qos, std::move(cb));
    graph_node_.add_reader(sub->reader());
    sub->start();
    waitables_->add(sub);
    return sub;
  }

  std::shared_ptr<Timer> create_wall_timer(std::chrono::nanoseconds period, std::function<void()> callback);

  template <class Req, class Rep>
  std::shared_ptr<Service<Req, Rep>> create_service(const std::string& name,
                                                    typename Service<Req, Rep>::Handler handler) {
    auto s = std::make_shared<Service<Req, Rep>>(context_, resolve_name(name), std::move(handler));
    graph_node_.add_reader(s->endpoints().reader.get());
    graph_node_.add_writer(s->endpoints().writer.get());
    waitables_->add(s);
    return s;
  }

  template <class Req, class Rep>
  std::shared_ptr<Client<Req, Rep>> create_client(const std::string& name) {
    auto c = std::make_shared<Client<Req, Rep>>(context_, resolve_name(name));
    graph_node_.add_reader(c->endpoints().reader.get());
    graph_node_.add_writer(c->endpoints().writer.get());
    return c;
  }

  // Declares a parameter; the value is the override from files/launch/NodeOptions when one exists.
  template <class T>
  T declare_parameter(const std::string& name, const T& default_value, const std::string& description = "",
                      bool read_only = false) {
    return parameters_->declare(name, ParameterValue(default_value), description, read_only).template get<T>();
  }
  ParameterValue get_parameter(const std::string& name) const { return parameters_->get(name); }

  // Stops every callback of this node and waits for running ones (except the caller's own). The container calls
  // it before destroying a component. A node run elsewhere on another thread should call it first thing in its
  // own destructor: ~Node runs only after the derived members are gone, too late for callbacks that use them.
  void stop_callbacks();

 private:
  Node(NodeIdentity identity, NodeOptions options);

  std::shared_ptr<Context> context_;
  std::string name_, namespace_, fqn_;
  RosGraphNode graph_node_;  // this node in the ROS 2 graph (ros_graph.hpp)
  std::vector<RemapRule> remaps_;
  std::shared_ptr<WaitableSet> waitables_;
  std::unique_ptr<ParameterStore> parameters_;
  Logger logger_;
  std::shared_ptr<Publisher<rcl_interfaces::msg::Log>> rosout_;
  std::unique_ptr<ParameterServices> parameter_services_;
  std::shared_ptr<Clock> clock_;
  std::shared_ptr<Subscription<rosgraph_msgs::msg::Clock>> clock_sub_;
};

}  // namespace gpipm
