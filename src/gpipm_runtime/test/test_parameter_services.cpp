// A node's ROS 2 parameter services (rcl_interfaces), called over DDS from another participant as `ros2 param`
// would: list with prefixes and depth, get, types, describe, set one by one and atomically, and /parameter_events.
#include <gtest/gtest.h>

#include <gpipm/executor.hpp>
#include <gpipm/node.hpp>
#include <gpipm/parameter_msg.hpp>
#include <rcl_interfaces/msg/parameter_event.hpp>
#include <rcl_interfaces/srv/describe_parameters.hpp>
#include <rcl_interfaces/srv/get_parameter_types.hpp>
#include <rcl_interfaces/srv/get_parameters.hpp>
#include <rcl_interfaces/srv/list_parameters.hpp>
#include <rcl_interfaces/srv/set_parameters.hpp>
#include <rcl_interfaces/srv/set_parameters_atomically.hpp>

#include <thread>

using namespace gpipm;
using namespace std::chrono_literals;
namespace ri = rcl_interfaces;
using PT = ri::msg::ParameterType;

namespace {

NodeOptions quiet(std::shared_ptr<Context> ctx = nullptr) {
  NodeOptions o;
  o.publish_logs = false;
  o.context = std::move(ctx);
  return o;
}

ri::msg::Parameter param(const std::string& name, const ParameterValue& v) { return {name, to_msg(v)}; }

class ParameterServicesTest : public ::testing::Test {
 protected:
  void SetUp() override {
    server_ctx_ = std::make_shared<Context>(Context::Options{});
    node_ = std::make_unique<Node>("camera", "/sensors", quiet(server_ctx_));
    node_->declare_parameter<double>("rate", 30.0, "frames per second");
    node_->declare_parameter<std::string>("filter.mode", "box");
    node_->declare_parameter<int64_t>("filter.window.size", 5);
    node_->declare_parameter<std::string>("frame", "camera_link", "", true);
    ex_ = std::make_unique<SingleThreadedExecutor>(server_ctx_);
    ex_->add_node(*node_);
    spinner_ = std::thread([this] { ex_->spin(); });
    client_node_ = std::make_unique<Node>("param_client", "/", quiet());
  }
  void TearDown() override {
    ex_->cancel();
    spinner_.join();
  }
  template <class Srv>
  typename Srv::Response call(const std::string& service, const typename Srv::Request& rq) {
    auto c = client_node_->create_client<typename Srv::Request, typename Srv::Response>("/sensors/camera/" + service);
    return c->call(rq, 10s);
  }

  std::shared_ptr<Context> server_ctx_;
  std::unique_ptr<Node> node_;
  std::unique_ptr<SingleThreadedExecutor> ex_;
  std::thread spinner_;
  std::unique_ptr<Node> client_node_;
};

}  // namespace

TEST_F(ParameterServicesTest, ListGetTypesAndDescribe) {
  ri::srv::ListParameters::Request all;
  auto listed = call<ri::srv::ListParameters>("list_parameters", all).result;
  for (const char* name : {"rate", "filter.mode", "filter.window.size", "frame", "use_sim_time"})
    EXPECT_NE(std::find(listed.names.begin(), listed.names.end(), name), listed.names.end()) << name;
  EXPECT_NE(std::find(listed.prefixes.begin(), listed.prefixes.end(), "filter"), listed.prefixes.end());
  ri::srv::ListParameters::Request under;
  under.prefixes = {"filter"};
  under.depth = 1;
  listed = call<ri::srv::ListParameters>("list_parameters", under).result;
  EXPECT_EQ(listed.names, (std::vector<std::string>{"filter.mode"}));  // filter.window.size is two levels below

  ri::srv::GetParameters::Request get;
  get.names = {"rate", "nope", "filter.window.size"};
  const auto values = call<ri::srv::GetParameters>("get_parameters", get).values;
  ASSERT_EQ(values.size(), 3u);
  EXPECT_EQ(values[0].type, PT::PARAMETER_DOUBLE);
  EXPECT_EQ(values[0].double_value, 30.0);
  EXPECT_EQ(values[1].type, PT::PARAMETER_NOT_SET);
  EXPECT_EQ(values[2].integer_value, 5);

  ri::srv::GetParameterTypes::Request types;
  types.names = {"filter.mode", "nope"};
  EXPECT_EQ(call<ri::srv::GetParameterTypes>("get_parameter_types", types).types,
            (std::vector<uint8_t>{PT::PARAMETER_STRING, PT::PARAMETER_NOT_SET}));

  ri::srv::DescribeParameters::Request describe;
  describe.names = {"rate", "frame"};
  const auto d = call<ri::srv::DescribeParameters>("describe_parameters", describe).descriptors;
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(d[0].name, "rate");
  EXPECT_EQ(d[0].description, "frames per second");
  EXPECT_EQ(d[0].type, PT::PARAMETER_DOUBLE);
  EXPECT_TRUE(d[1].read_only);
}

TEST_F(ParameterServicesTest, SetOneByOneAtomicallyAndAnnounceTheChange) {
  std::vector<ri::msg::ParameterEvent> events;
  SingleThreadedExecutor client_ex;
  client_ex.add_node(*client_node_);
  auto sub = client_node_->create_subscription<ri::msg::ParameterEvent>(
      "/parameter_events", QoS::reliable(100), [&](const ri::msg::ParameterEvent& e) { events.push_back(e); });
  ASSERT_TRUE(client_ex.spin_until([&] { return sub->remote_publisher_count() > 0; }, 10s));

  ri::srv::SetParameters::Request set;
  set.parameters = {param("rate", ParameterValue(15.0)), param("rate", ParameterValue(std::string("fast"))),
                    param("frame", ParameterValue(std::string("x"))), param("nope", ParameterValue(1.0))};
  const auto results = call<ri::srv::SetParameters>("set_parameters", set).results;
  ASSERT_EQ(results.size(), 4u);
  EXPECT_TRUE(results[0].successful) << results[0].reason;
  EXPECT_FALSE(results[1].successful);  // a string for a double
  EXPECT_FALSE(results[2].reason.empty());  // read-only
  EXPECT_FALSE(results[3].successful);      // not declared
  EXPECT_EQ(node_->get_parameter("rate").get<double>(), 15.0);

  // All or none: the bad second one leaves the first unchanged.
  ri::srv::SetParametersAtomically::Request atomic;
  atomic.parameters = {param("rate", ParameterValue(60.0)), param("frame", ParameterValue(std::string("y")))};
  const auto r = call<ri::srv::SetParametersAtomically>("set_parameters_atomically", atomic).result;
  EXPECT_FALSE(r.successful);
  EXPECT_EQ(node_->get_parameter("rate").get<double>(), 15.0);
  atomic.parameters = {param("rate", ParameterValue(60.0)), param("filter.mode", ParameterValue(std::string("gauss")))};
  EXPECT_TRUE(call<ri::srv::SetParametersAtomically>("set_parameters_atomically", atomic).result.successful);
  EXPECT_EQ(node_->get_parameter("filter.mode").get<std::string>(), "gauss");

  ASSERT_TRUE(client_ex.spin_until([&] { return events.size() >= 2; }, 10s));
  EXPECT_EQ(events[0].node, "/sensors/camera");
  ASSERT_EQ(events[0].changed_parameters.size(), 1u);
  EXPECT_EQ(events[0].changed_parameters[0].name, "rate");
  EXPECT_EQ(events[0].changed_parameters[0].value.double_value, 15.0);
  EXPECT_EQ(events[1].changed_parameters.size(), 2u);
}
