// Transforms over /tf and /tf_static between participants, and a node following /clock.
#include <gtest/gtest.h>

#include <gpipm/executor.hpp>
#include <gpipm/node.hpp>
#include <gpipm/transforms.hpp>
#include <rosgraph_msgs/msg/clock.hpp>

using namespace gpipm;
using namespace std::chrono_literals;

namespace {
NodeOptions quiet(std::shared_ptr<Context> ctx = Context::default_context()) {
  NodeOptions o;
  o.context = std::move(ctx);
  o.publish_logs = false;
  return o;
}
StampedTransform make(const std::string& parent, const std::string& child, double x, double t) {
  StampedTransform s;
  s.parent = parent;
  s.child = child;
  s.stamp = Time::from_seconds(t);
  s.transform = Eigen::Isometry3d::Identity();
  s.transform.translation() = Eigen::Vector3d(x, 0, 0);
  return s;
}
}  // namespace

TEST(Transforms, ListenerInAnotherParticipantSeesStaticAndDynamicTransforms) {
  auto other = std::make_shared<Context>(Context::Options{});
  Node talker("tf_talker", "/", quiet());
  StaticTransformBroadcaster statics(talker);
  TransformBroadcaster dynamics(talker);
  statics.send(make("base", "camera", 0.5, 0));  // before the listener exists: latched

  Node listener_node("tf_listener", "/", quiet(other));
  TransformBuffer buffer;
  TransformListener listener(listener_node, buffer);
  SingleThreadedExecutor ex(other);
  ex.add_node(listener_node);
  ASSERT_TRUE(ex.spin_until([&] { return buffer.can_transform("base", "camera", Time{}); }, 5s))
      << "latched /tf_static never arrived";
  for (int i = 0; i < 50 && !buffer.can_transform("world", "base", Time::from_seconds(1.5)); ++i) {
    dynamics.send({make("world", "base", 1.0, 1.0), make("world", "base", 2.0, 2.0)});
    ex.spin_until([] { return false; }, 50ms);
  }
  const auto t = buffer.lookup("world", "camera", Time::from_seconds(1.5));
  EXPECT_NEAR(t.transform.translation().x(), 1.5 + 0.5, 1e-9);  // interpolated base plus static camera offset
}

TEST(Clock, NodeWithUseSimTimeFollowsTheClockTopic) {
  NodeOptions o = quiet();
  o.parameter("use_sim_time", true);
  Node n("sim_time_node", "/", o);
  EXPECT_TRUE(n.get_clock()->is_simulated());
  EXPECT_EQ(n.now().nanoseconds, 0);
  Node player("clock_player", "/", quiet());
  auto pub = player.create_publisher<rosgraph_msgs::msg::Clock>("/clock", QoS::reliable(1));
  SingleThreadedExecutor ex;
  ex.add_node(n);
  rosgraph_msgs::msg::Clock c;
  c.clock.sec = 42;
  c.clock.nanosec = 500;
  pub->publish(c);
  ASSERT_TRUE(ex.spin_until([&] { return n.now().nanoseconds > 0; }, 2s));
  EXPECT_EQ(n.now(), Time::from_sec_nanosec(42, 500));
}
