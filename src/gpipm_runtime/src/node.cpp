#include "gpipm/node.hpp"

#include <gpipm_interfaces/msg/get_parameters_reply.hpp>
#include <gpipm_interfaces/msg/get_parameters_request.hpp>
#include <gpipm_interfaces/msg/list_parameters_reply.hpp>
#include <gpipm_interfaces/msg/list_parameters_request.hpp>
#include <rosgraph_msgs/msg/clock.hpp>
#include <rcl_interfaces/msg/log.hpp>

#include <algorithm>

#include "gpipm/parameter_file.hpp"
#include "gpipm/parameter_msg.hpp"
#include "gpipm/time.hpp"

namespace gpipm {

namespace msg = gpipm_interfaces::msg;

// ~/list_parameters and ~/get_parameters, answered from the node's ParameterStore.
class ParameterServices {
 public:
  explicit ParameterServices(Node& node) {
    list_ = node.create_service<msg::ListParametersRequest, msg::ListParametersReply>(
        "~/list_parameters", [&node](const msg::ListParametersRequest& req, msg::ListParametersReply& rep) {
          for (const auto& d : node.parameters().list(req.prefix)) {
            msg::ParameterDescriptor m;
            m.name = d.name;
            m.type = static_cast<uint8_t>(d.type);  // ParameterType follows the message's type codes
            m.description = d.description;
            m.read_only = d.read_only;
            rep.descriptors.push_back(std::move(m));
          }
        });
    get_ = node.create_service<msg::GetParametersRequest, msg::GetParametersReply>(
        "~/get_parameters", [&node](const msg::GetParametersRequest& req, msg::GetParametersReply& rep) {
          rep.success = true;
          try {
            for (const auto& name : req.names) {
              msg::Parameter p;
              p.name = name;
              p.value = to_msg(node.parameters().get(name));
              rep.parameters.push_back(std::move(p));
            }
          } catch (const std::exception& e) {
            rep.success = false;
            rep.error_message = e.what();
            rep.parameters.clear();
          }
        });
  }

 private:
  std::shared_ptr<Service<msg::ListParametersRequest, msg::ListParametersReply>> list_;
  std::shared_ptr<Service<msg::GetParametersRequest, msg::GetParametersReply>> get_;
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
      remaps_(std::move(id.remaps)),
      waitables_(std::make_shared<WaitableSet>()),
      logger_(fqn_.substr(1), options.log_level) {
  parameters_ = std::make_unique<ParameterStore>(fqn_, collect_overrides(options, fqn_));
  if (options.publish_logs) {
    rosout_ = std::make_shared<Publisher<rcl_interfaces::msg::Log>>(context_, "/rosout", QoS::reliable(100));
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
