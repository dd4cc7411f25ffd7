#include "gpipm/node.hpp"

#include <rcl_interfaces/msg/parameter_event.hpp>
#include <rcl_interfaces/srv/describe_parameters.hpp>
#include <rcl_interfaces/srv/get_parameter_types.hpp>
#include <rcl_interfaces/srv/get_parameters.hpp>
#include <rcl_interfaces/srv/list_parameters.hpp>
#include <rcl_interfaces/srv/set_parameters.hpp>
#include <rcl_interfaces/srv/set_parameters_atomically.hpp>
#include <rosgraph_msgs/msg/clock.hpp>
#include <rcl_interfaces/msg/log.hpp>

#include <algorithm>
#include <tuple>

#include "gpipm/parameter_file.hpp"
#include "gpipm/parameter_msg.hpp"
#include "gpipm/time.hpp"

namespace gpipm {

namespace ri = rcl_interfaces;

// The six ROS 2 parameter services of a node (what `ros2 param` and rclcpp's parameter clients call), answered
// from its ParameterStore, and the node's changes on /parameter_events.
class ParameterServices {
  template <class Srv>
  using ServicePtr = std::shared_ptr<Service<typename Srv::Request, typename Srv::Response>>;

 public:
  explicit ParameterServices(Node& node) : node_(node) {
    // rclcpp's parameter services and events: reliable, keep last 1000.
    events_ = node.create_publisher<ri::msg::ParameterEvent>("/parameter_events", QoS::reliable(1000));
    list_ = serve<ri::srv::ListParameters>("~/list_parameters", [this](const auto& rq, auto& rp) { list(rq, rp); });
    get_ = serve<ri::srv::GetParameters>("~/get_parameters", [this](const auto& rq, auto& rp) {
      for (const auto& name : rq.names) rp.values.push_back(value_of(name));
    });
    types_ = serve<ri::srv::GetParameterTypes>("~/get_parameter_types", [this](const auto& rq, auto& rp) {
      for (const auto& name : rq.names) rp.types.push_back(value_of(name).type);
    });
    describe_ = serve<ri::srv::DescribeParameters>("~/describe_parameters", [this](const auto& rq, auto& rp) {
      for (const auto& name : rq.names) rp.descriptors.push_back(descriptor_of(name));
    });
    set_ = serve<ri::srv::SetParameters>("~/set_parameters", [this](const auto& rq, auto& rp) {
      for (const auto& p : rq.parameters) rp.results.push_back(set({p}));
    });
    set_atomically_ = serve<ri::srv::SetParametersAtomically>(
        "~/set_parameters_atomically", [this](const auto& rq, auto& rp) { rp.result = set(rq.parameters); });
  }

 private:
  template <class Srv, class F>
  ServicePtr<Srv> serve(const std::string& name, F&& f) {
    return node_.create_service<typename Srv::Request, typename Srv::Response>(name, std::forward<F>(f));
  }

  ri::msg::ParameterValue value_of(const std::string& name) const {
    if (!node_.parameters().has(name)) return ri::msg::ParameterValue{};  // PARAMETER_NOT_SET, as rclcpp answers
    return to_msg(node_.parameters().get(name));
  }

  ri::msg::ParameterDescriptor descriptor_of(const std::string& name) const {
    ri::msg::ParameterDescriptor d;
    d.name = name;
    for (const ParameterDescriptor& p : node_.parameters().list(name)) {
      if (p.name != name) continue;
      d.type = static_cast<uint8_t>(p.type == ParameterType::NotSet ? node_.parameters().get(name).type() : p.type);
      d.description = p.description;
      d.read_only = p.read_only;
      d.dynamic_typing = p.type == ParameterType::NotSet;
    }
    return d;
  }

  // rclcpp's rule: names under any prefix (or all, with none), down to `depth` dot-separated levels below it.
  void list(const ri::srv::ListParameters::Request& rq, ri::srv::ListParameters::Response& rp) const {
    const auto levels = [](const std::string& s) { return std::count(s.begin(), s.end(), '.'); };
    std::vector<std::string> prefixes_seen;
    for (const ParameterDescriptor& p : node_.parameters().list()) {
      bool wanted = rq.prefixes.empty();
      for (const std::string& prefix : rq.prefixes) {
        if (p.name == prefix || p.name.rfind(prefix + ".", 0) == 0) {
          const auto below = levels(p.name) - levels(prefix) - (p.name == prefix ? 0 : 1);
          if (rq.depth == ri::srv::ListParameters::Request::DEPTH_RECURSIVE || below < static_cast<long>(rq.depth))
            wanted = true;
        }
      }
      if (rq.prefixes.empty() && rq.depth != ri::srv::ListParameters::Request::DEPTH_RECURSIVE &&
          levels(p.name) >= static_cast<long>(rq.depth))
        wanted = false;
      if (!wanted) continue;
      rp.result.names.push_back(p.name);
      const std::size_t dot = p.name.rfind('.');
      if (dot != std::string::npos) {
        const std::string prefix = p.name.substr(0, dot);
        if (std::find(prefixes_seen.begin(), prefixes_seen.end(), prefix) == prefixes_seen.end())
          prefixes_seen.push_back(prefix);
      }
    }
    rp.result.prefixes = prefixes_seen;
  }

  // All of `parameters` or none: a refused one puts back those set before it. Publishes what changed.
  ri::msg::SetParametersResult set(const std::vector<ri::msg::Parameter>& parameters) {
    ri::msg::SetParametersResult result;
    std::vector<std::pair<std::string, ParameterValue>> previous;
    ri::msg::ParameterEvent event;
    try {
      for (const auto& p : parameters) {
        const ParameterValue value = from_msg(p.value);
        previous.emplace_back(p.name, node_.parameters().get(p.name));
        node_.parameters().set(p.name, value);
        event.changed_parameters.push_back(ri::msg::Parameter{p.name, to_msg(node_.parameters().get(p.name))});
      }
      result.successful = true;
    } catch (const std::exception& e) {
      for (auto it = previous.rbegin(); it != previous.rend(); ++it) {
        try {
          node_.parameters().set(it->first, it->second);
        } catch (const std::exception&) {
          // the old value was accepted before; nothing better to do than keep what is there
        }
      }
      result.successful = false;
      result.reason = e.what();
      return result;
    }
    event.node = node_.get_fully_qualified_name();
    std::tie(event.stamp.sec, event.stamp.nanosec) = node_.now().to_sec_nanosec();
    events_->publish(std::move(event));
    return result;
  }

  Node& node_;
  std::shared_ptr<Publisher<ri::msg::ParameterEvent>> events_;
  ServicePtr<ri::srv::ListParameters> list_;
  ServicePtr<ri::srv::GetParameters> get_;
  ServicePtr<ri::srv::GetParameterTypes> types_;
  ServicePtr<ri::srv::DescribeParameters> describe_;
  ServicePtr<ri::srv::SetParameters> set_;
  ServicePtr<ri::srv::SetParametersAtomically> set_atomically_;
};

namespace {

std::vector<ParameterOverride> collect_overrides(const NodeOptions& options, const std::string& fqn) {
  std::vector<ParameterOverride> all;
  for (const auto& file : options.parameter_files) {
    auto from_file = load_parameter_file(file, fqn);
    all.insert(all.end(), from_file.begin(), from_file.end());
  }
  all.insert(all.end(), options.parameter_overrides.begin(), options.parameter_overrides.end());
  return all;
}

}  // namespace

struct NodeIdentity {
  std::string name, ns;
  std::vector<RemapRule> remaps;
};

// Name and namespace after "__node"/"__ns" rules, validated; the remaining rules that apply to this node.
NodeIdentity resolve_identity(const std::string& name, const std::string& ns, const NodeOptions& options) {
  NodeIdentity id{name, ns.empty() ? "/" : ns, {}};
  for (const auto& text : options.remap_rules) {
    RemapRule r = parse_remap_rule(text);
    if (r.from == "__node") id.name = r.to;
    else if (r.from == "__ns") id.ns = r.to;
    else id.remaps.push_back(std::move(r));
  }
  if (id.ns.front() != '/') id.ns = "/" + id.ns;
  validate_node_name(id.name);
  validate_namespace(id.ns);
  // Node-specific rules ("node:from:=to") apply only to the node with that name.
  id.remaps.erase(std::remove_if(id.remaps.begin(), id.remaps.end(),
                                 [&](const RemapRule& r) { return !r.node.empty() && r.node != id.name; }),
                  id.remaps.end());
  return id;
}

Node::Node(const std::string& name, const std::string& node_namespace, NodeOptions options)
    // Not std::move(options): argument evaluation order is unspecified, and resolve_identity reads options.
    : Node(resolve_identity(name, node_namespace, options), options) {}

Node::Node(NodeIdentity id, NodeOptions options)
    : context_(options.context ? options.context : Context::default_context()),
      name_(std::move(id.name)),
      namespace_(std::move(id.ns)),
      fqn_(fully_qualified_node_name(namespace_, name_)),
      graph_node_(context_->ros_graph(), namespace_, name_),
      remaps_(std::move(id.remaps)),
      waitables_(std::make_shared<WaitableSet>()),
      logger_(fqn_.substr(1), options.log_level) {
  parameters_ = std::make_unique<ParameterStore>(fqn_, collect_overrides(options, fqn_));
  if (options.publish_logs) {
    rosout_ = std::make_shared<Publisher<rcl_interfaces::msg::Log>>(context_, "/rosout", QoS::reliable(100));
    graph_node_.add_writer(rosout_->writer());
    std::weak_ptr<Publisher<rcl_interfaces::msg::Log>> weak = rosout_;
    logger_.set_sink([weak](LogLevel level, const std::string& logger, const std::string& text) {
      auto pub = weak.lock();
      if (!pub) return;
      rcl_interfaces::msg::Log m;
      const auto [sec, nsec] = system_now().to_sec_nanosec();
      m.stamp.sec = sec;
      m.stamp.nanosec = nsec;
      m.level = static_cast<uint8_t>(level);
      m.name = logger;
      m.msg = text;
      try {
        pub->publish(std::move(m));
      } catch (const std::exception&) {
        // Logging must never throw into the caller; stderr already has the line.
      }
    });
  }
  const bool sim = declare_parameter<bool>("use_sim_time", false, "follow the /clock topic instead of the system clock");
  clock_ = std::make_shared<Clock>(sim ? Clock::Source::Simulated : Clock::Source::System);
  if (sim) {
    std::weak_ptr<Clock> weak = clock_;
    clock_sub_ = create_subscription<rosgraph_msgs::msg::Clock>("/clock", QoS::reliable(1), [weak](const rosgraph_msgs::msg::Clock& c) {
      if (auto clock = weak.lock()) clock->set_simulated_time(Time::from_sec_nanosec(c.clock.sec, c.clock.nanosec));
    });
  }
  if (options.start_parameter_services) parameter_services_ = std::make_unique<ParameterServices>(*this);
}

Node::~Node() {
  stop_callbacks();
  logger_.set_sink(nullptr);
}

void Node::stop_callbacks() { waitables_->gate()->close(); }

std::string Node::resolve_name(const std::string& name) const {
  return resolve_topic_name(name, name_, namespace_, remaps_);
}

std::shared_ptr<Timer> Node::create_wall_timer(std::chrono::nanoseconds period, std::function<void()> callback) {
  auto t = std::make_shared<Timer>(period, std::move(callback));
  waitables_->add(t);
  return t;
}

}  // namespace gpipm
