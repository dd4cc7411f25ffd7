// Publish/subscribe through the real DDS stack: intra-process handover, the DDS path between two participants,
// latched history for late joiners, QoS matching rules.
#include <gtest/gtest.h>

#include <gpipm/cdr_buffer_pool.hpp>
#include <gpipm/executor.hpp>
#include <gpipm/node.hpp>
#include <sensor_msgs/msg/point_cloud2.hpp>
#include <std_msgs/msg/string.hpp>

#include <algorithm>
#include <atomic>

using namespace gpipm;
using sensor_msgs::msg::PointCloud2;
using std_msgs::msg::String;
using namespace std::chrono_literals;

namespace {
String text(const std::string& s) {
  String m;
  m.data = s;
  return m;
}
NodeOptions quiet(std::shared_ptr<Context> ctx = Context::default_context()) {
  NodeOptions o;
  o.context = std::move(ctx);
  o.publish_logs = false;
  return o;
}
}  // namespace

TEST(IntraProcess, SubscriberReceivesThePublishedObjectItself) {
  Node node("intra_node", "/t1", quiet());
  SingleThreadedExecutor ex;
  ex.add_node(node);
  std::shared_ptr<const PointCloud2> received;
  auto sub = node.create_subscription<PointCloud2>("cloud", QoS::reliable(2),
                                                   [&](const std::shared_ptr<const PointCloud2>& m) { received = m; });
  auto pub = node.create_publisher<PointCloud2>("cloud", QoS::reliable(2));
  auto cloud = std::make_shared<PointCloud2>();
  cloud->data.resize(640 * 480 * 16, 7);
  std::shared_ptr<const PointCloud2> sent = cloud;
  pub->publish(sent);
  ASSERT_TRUE(ex.spin_until([&] { return received != nullptr; }, 2s));
  EXPECT_EQ(received.get(), sent.get()) << "intra-process delivery must hand over the same object";
  EXPECT_EQ(sub->received_count(), 1u);
}

TEST(IntraProcess, DeliveredExactlyOnceWhenDdsAlsoCarriesIt) {
  // A second participant listens too, so the publisher also writes to DDS; the local subscription must still
  // see each message once (DDS readers ignore their own participant's writers).
  auto other = std::make_shared<Context>(Context::Options{});
  Node local("once_local", "/t2", quiet());
  Node remote("once_remote", "/t2", quiet(other));
  SingleThreadedExecutor ex_local, ex_remote(other);
  ex_local.add_node(local);
  ex_remote.add_node(remote);
  std::atomic<int> local_count{0}, remote_count{0};
  auto s1 = local.create_subscription<String>("chat", QoS::reliable(), [&](const String&) { ++local_count; });
  auto s2 = remote.create_subscription<String>("chat", QoS::reliable(), [&](const String&) { ++remote_count; });
  auto pub = local.create_publisher<String>("chat", QoS::reliable());
  ASSERT_TRUE(pub->wait_for_subscriptions(2, 5s)) << "remote reader never matched";
  for (int i = 0; i < 5; ++i) pub->publish(text("m" + std::to_string(i)));
  ASSERT_TRUE(ex_remote.spin_until([&] { return remote_count == 5; }, 5s));
  ex_local.spin_until([] { return false; }, 200ms);
  EXPECT_EQ(local_count, 5);
  EXPECT_EQ(remote_count, 5);
}

TEST(Dds, MessagesCrossParticipantsByteForByte) {
  auto other = std::make_shared<Context>(Context::Options{});
  Node a("dds_a", "/t3", quiet());
  Node b("dds_b", "/t3", quiet(other));
  SingleThreadedExecutor ex(other);
  ex.add_node(b);
  std::shared_ptr<const PointCloud2> got;
  auto sub = b.create_subscription<PointCloud2>("cloud", QoS::reliable(2),
                                                [&](const std::shared_ptr<const PointCloud2>& m) { got = m; });
  auto pub = a.create_publisher<PointCloud2>("cloud", QoS::reliable(2));
  ASSERT_TRUE(pub->wait_for_subscriptions(1, 5s));
  PointCloud2 c;
  c.header.frame_id = "camera";
  c.width = 640;
  c.height = 480;
  c.point_step = 16;
  c.row_step = 640 * 16;
  c.data.resize(640 * 480 * 16);
  for (size_t i = 0; i < c.data.size(); ++i) c.data[i] = static_cast<uint8_t>(i * 31);
  pub->publish(c);
  ASSERT_TRUE(ex.spin_until([&] { return got != nullptr; }, 5s));
  EXPECT_EQ(*got, c);
}

TEST(Latched, LateJoinerGetsTheConfiguredDepthNotOneSample) {
  auto other = std::make_shared<Context>(Context::Options{});
  Node a("latch_pub", "/t4", quiet());
  auto pub = a.create_publisher<String>("state", QoS::latched(3));
  for (int i = 0; i < 5; ++i) pub->publish(text(std::to_string(i)));
  // Remote late joiner (DDS durability service history).
  Node b("latch_sub", "/t4", quiet(other));
  SingleThreadedExecutor ex(other);
  ex.add_node(b);
  std::vector<std::string> remote;
  auto sub = b.create_subscription<String>("state", QoS::latched(3), [&](const String& m) { remote.push_back(m.data); });
  ASSERT_TRUE(ex.spin_until([&] { return remote.size() >= 3; }, 5s));
  EXPECT_EQ(remote, (std::vector<std::string>{"2", "3", "4"}));
  // Local late joiner (intra-process retained history).
  SingleThreadedExecutor ex_local;
  ex_local.add_node(a);
  std::vector<std::string> local;
  auto sub2 = a.create_subscription<String>("state", QoS::latched(3), [&](const String& m) { local.push_back(m.data); });
  ASSERT_TRUE(ex_local.spin_until([&] { return local.size() >= 3; }, 2s));
  EXPECT_EQ(local, (std::vector<std::string>{"2", "3", "4"}));
}

TEST(QosMatching, ReliableSubscriptionDoesNotMatchBestEffortPublisher) {
  Node n("qos_node", "/t5", quiet());
  SingleThreadedExecutor ex;
  ex.add_node(n);
  int reliable_got = 0, best_effort_got = 0;
  auto s1 = n.create_subscription<String>("x", QoS::reliable(), [&](const String&) { ++reliable_got; });
  auto s2 = n.create_subscription<String>("x", QoS::sensor_data(), [&](const String&) { ++best_effort_got; });
  auto pub = n.create_publisher<String>("x", QoS::sensor_data());
  pub->publish(text("a"));
  ex.spin_until([&] { return best_effort_got == 1; }, 2s);
  ex.spin_until([] { return false; }, 100ms);
  EXPECT_EQ(best_effort_got, 1);
  EXPECT_EQ(reliable_got, 0);
}

TEST(QosMatching, KeepLastDropsTheOldestAndCountsIt) {
  Node n("depth_node", "/t6", quiet());
  SingleThreadedExecutor ex;
  ex.add_node(n);
  std::vector<std::string> got;
  auto sub = n.create_subscription<String>("x", QoS::reliable(2), [&](const String& m) { got.push_back(m.data); });
  auto pub = n.create_publisher<String>("x", QoS::reliable(2));
  for (int i = 0; i < 5; ++i) pub->publish(text(std::to_string(i)));
  ex.spin_until([&] { return got.size() >= 2; }, 2s);
  EXPECT_EQ(got, (std::vector<std::string>{"3", "4"}));
  EXPECT_EQ(sub->dropped_count(), 3u);
}

TEST(Topics, SameTopicWithAnotherTypeIsRefusedWithBothTypeNames) {
  Node n("type_node", "/t7", quiet());
  auto pub = n.create_publisher<String>("mixed");
  try {
    auto pub2 = n.create_publisher<PointCloud2>("mixed");
    FAIL() << "no error";
  } catch (const std::exception& e) {
    const std::string w = e.what();
    EXPECT_NE(w.find("String"), std::string::npos) << w;
    EXPECT_NE(w.find("PointCloud2"), std::string::npos) << w;
  }
}

TEST(Topics, RemapRulesRedirectTopics) {
  NodeOptions o = quiet();
  o.remap("cloud:=/camera/points");
  Node n("remap_node", "/robot", o);
  EXPECT_EQ(n.resolve_name("cloud"), "/camera/points");
  EXPECT_EQ(n.resolve_name("other"), "/robot/other");
  EXPECT_EQ(n.resolve_name("~/status"), "/robot/remap_node/status");
}

TEST(Dds, RecycledMessagesNeverOverwriteOnesStillHeld) {
  auto other = std::make_shared<Context>(Context::Options{});
  Node a("recycle_a", "/t8", quiet());
  Node b("recycle_b", "/t8", quiet(other));
  SingleThreadedExecutor ex(other);
  ex.add_node(b);
  std::vector<std::shared_ptr<const PointCloud2>> held;  // kept beyond the callback
  int checked_in_callback = 0, bad = 0;
  auto sub = b.create_subscription<PointCloud2>("cloud", QoS::keep_all(), [&](const std::shared_ptr<const PointCloud2>& m) {
    const uint32_t i = m->width;
    const bool ok = m->data.size() == 1000u + 997u * i &&
                    std::all_of(m->data.begin(), m->data.end(), [&](uint8_t v) { return v == static_cast<uint8_t>(i); });
    bad += !ok;
    if (i % 2 == 0) held.push_back(m);  // every other message is kept, the rest can be recycled
    ++checked_in_callback;
  });
  auto pub = a.create_publisher<PointCloud2>("cloud", QoS::keep_all());
  ASSERT_TRUE(pub->wait_for_subscriptions(1, 5s));
  for (uint32_t i = 0; i < 40; ++i) {
    PointCloud2 c;
    c.width = i;
    c.data.assign(1000u + 997u * i, static_cast<uint8_t>(i));  // sizes differ: buffers grow and shrink
    pub->publish(c);
    if (i % 10 == 9) ex.spin_until([&] { return checked_in_callback > static_cast<int>(i) - 3; }, 2s);
  }
  ASSERT_TRUE(ex.spin_until([&] { return checked_in_callback == 40; }, 5s));
  EXPECT_EQ(bad, 0);
  for (const auto& m : held) {
    const uint32_t i = m->width;
    EXPECT_EQ(m->data.size(), 1000u + 997u * i);
    EXPECT_TRUE(std::all_of(m->data.begin(), m->data.end(), [&](uint8_t v) { return v == static_cast<uint8_t>(i); }))
        << "a held message was overwritten by a later one (" << i << ")";
  }
}

TEST(IntraProcess, LoanedMessagesComeBackOnlyWhenNobodyHoldsThem) {
  Node node("loan_node", "/t9", quiet());
  SingleThreadedExecutor ex;
  ex.add_node(node);
  std::vector<std::shared_ptr<const PointCloud2>> held;
  auto sub = node.create_subscription<PointCloud2>("cloud", QoS::reliable(10),
                                                   [&](const std::shared_ptr<const PointCloud2>& m) { held.push_back(m); });
  auto pub = node.create_publisher<PointCloud2>("cloud", QoS::reliable(10));
  auto publish = [&](uint8_t value) {
    std::shared_ptr<PointCloud2> m = pub->loan();
    m->width = value;
    m->data.assign(4096, value);
    const PointCloud2* address = m.get();
    pub->publish(std::shared_ptr<const PointCloud2>(std::move(m)));
    EXPECT_TRUE(ex.spin_until([&] { return !held.empty() && held.back()->width == value; }, 2s));
    return address;
  };
  const PointCloud2* first = publish(1);
  const PointCloud2* second = publish(2);
  EXPECT_NE(first, second) << "a message the subscription still holds was lent again";
  EXPECT_TRUE(std::all_of(held[0]->data.begin(), held[0]->data.end(), [](uint8_t v) { return v == 1; }));

  held.clear();  // now only the publisher's pool holds them: the next loan is one of them, its buffer kept
  std::shared_ptr<PointCloud2> again = pub->loan();
  EXPECT_TRUE(again.get() == first || again.get() == second);
  EXPECT_GE(again->data.capacity(), 4096u);
}

// A publisher that serializes into pooled blocks: typed readers in another participant get every message intact,
// a late joiner gets the latched history, and the pool's blocks are all there from the first sample on.
TEST(Dds, APublisherWithABufferPoolReachesTypedReadersAndStopsAllocating) {
  auto other = std::make_shared<Context>(Context::Options{});
  Node a("pool_pub", "/t10", quiet());
  Node b("pool_sub", "/t10", quiet(other));
  SingleThreadedExecutor ex(other);
  ex.add_node(b);
  std::vector<std::shared_ptr<const PointCloud2>> got;
  auto sub = b.create_subscription<PointCloud2>("cloud", QoS::reliable(2),
                                                [&](const std::shared_ptr<const PointCloud2>& m) { got.push_back(m); });
  auto pub = a.create_publisher<PointCloud2>("cloud", QoS::reliable(2), PublisherOptions{true});
  ASSERT_NE(pub->buffer_pool(), nullptr);
  ASSERT_TRUE(pub->wait_for_subscriptions(1, 5s));
  auto cloud = [](uint32_t i) {
    PointCloud2 c;
    c.header.frame_id = "camera_" + std::to_string(i);
    c.width = i;
    c.height = 1;
    c.point_step = 16;
    c.is_dense = i % 2 == 0;
    c.data.assign(300000 + (i % 3), static_cast<uint8_t>(i));  // sizes differ by a byte or two: padding varies
    return c;
  };
  uint64_t allocated_when_warm = 0;
  for (uint32_t i = 0; i < 30; ++i) {
    pub->publish(cloud(i));
    ASSERT_TRUE(ex.spin_until([&] { return got.size() == i + 1; }, 5s)) << "message " << i;
    if (i == 9) allocated_when_warm = pub->buffer_pool()->allocated_count();
  }
  for (uint32_t i = 0; i < 30; ++i) {
    const PointCloud2 expected = cloud(i);
    EXPECT_EQ(got[i]->header.frame_id, expected.header.frame_id);
    EXPECT_EQ(got[i]->width, i);
    EXPECT_EQ(got[i]->is_dense, expected.is_dense);
    EXPECT_EQ(got[i]->data, expected.data) << "message " << i;
  }
  EXPECT_EQ(sub->rejected_count(), 0u);
  EXPECT_EQ(allocated_when_warm, 3u) << "the pool holds the history's depth plus one, all from the first sample";
  EXPECT_EQ(pub->buffer_pool()->allocated_count(), allocated_when_warm) << "blocks allocated after the warm-up";

  auto latched = a.create_publisher<String>("state", QoS::latched(2), PublisherOptions{true});
  for (int i = 0; i < 4; ++i) latched->publish(text("state " + std::to_string(i)));
  std::vector<std::string> late;
  auto late_sub = b.create_subscription<String>("state", QoS::latched(2), [&](const String& m) { late.push_back(m.data); });
  ASSERT_TRUE(ex.spin_until([&] { return late.size() >= 2; }, 5s));
  EXPECT_EQ(late, (std::vector<std::string>{"state 2", "state 3"}));
}
