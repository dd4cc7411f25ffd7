// Executors, timers, request/reply and the callback gate that unloading relies on.
#include <gtest/gtest.h>

#include <gpipm/executor.hpp>
#include <gpipm/node.hpp>
#include <gpipm/testing/wait_until.hpp>
#include <composition_interfaces/srv/list_nodes.hpp>
#include <std_msgs/msg/string.hpp>

#include <atomic>
#include <thread>

using namespace gpipm;
using std_msgs::msg::String;
using namespace std::chrono_literals;
using composition_interfaces::srv::ListNodes;
using gpipm::testing::wait_until;

namespace {
NodeOptions quiet() {
  NodeOptions o;
  o.publish_logs = false;
  return o;
}
}  // namespace

TEST(Timer, FiresAtItsPeriod) {
  Node n("timer_node", "/e1", quiet());
  SingleThreadedExecutor ex;
  ex.add_node(n);
  int ticks = 0;
  auto t = n.create_wall_timer(20ms, [&] { ++ticks; });
  const auto start = std::chrono::steady_clock::now();
  ex.spin_until([&] { return ticks >= 10; }, 3s);
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_GE(ticks, 10);
  EXPECT_GT(elapsed, 0.18);  // ten periods of 20 ms cannot be faster than ~200 ms
  EXPECT_LT(elapsed, 1.5);
}

TEST(MultiThreadedExecutor, RunsCallbacksInParallelButEachSubscriptionInOrder) {
  Node n("mt_node", "/e2", quiet());
  MultiThreadedExecutor ex(Context::default_context(), 4);
  ex.add_node(n);
  std::atomic<int> concurrent{0}, max_concurrent{0};
  std::mutex m;
  std::vector<int> order;
  auto slow = n.create_wall_timer(5ms, [&] {
    const int c = ++concurrent;
    max_concurrent = std::max(max_concurrent.load(), c);
    std::this_thread::sleep_for(30ms);
    --concurrent;
  });
  auto slow2 = n.create_wall_timer(5ms, [&] {
    const int c = ++concurrent;
    max_concurrent = std::max(max_concurrent.load(), c);
    std::this_thread::sleep_for(30ms);
    --concurrent;
  });
  auto sub = n.create_subscription<String>("seq", QoS::keep_all(), [&](const String& s) {
    std::lock_guard<std::mutex> lock(m);
    order.push_back(std::stoi(s.data));
  });
  auto pub = n.create_publisher<String>("seq", QoS::keep_all());
  std::thread spinner([&] { ex.spin(); });
  for (int i = 0; i < 200; ++i) {
    String s;
    s.data = std::to_string(i);
    pub->publish(s);
  }
  wait_until(
      [&] {
        std::lock_guard<std::mutex> lock(m);
        return order.size() >= 200;
      },
      2s);
  std::this_thread::sleep_for(100ms);  // a window for a duplicate to show up: there must be none
  ex.cancel();
  spinner.join();
  ASSERT_EQ(order.size(), 200u);
  for (int i = 0; i < 200; ++i) EXPECT_EQ(order[static_cast<size_t>(i)], i);
  EXPECT_GE(max_concurrent.load(), 2) << "two slow timers never overlapped on a 4-thread pool";
}

TEST(CallbackGate, StoppedNodeRunsNoMoreCallbacks) {
  auto n = std::make_unique<Node>("gate_node", "/e3", quiet());
  SingleThreadedExecutor ex;
  ex.add_node(*n);
  std::atomic<int> ticks{0};
  auto t = n->create_wall_timer(5ms, [&] { ++ticks; });
  ex.spin_until([&] { return ticks >= 3; }, 2s);
  n->stop_callbacks();
  const int at_stop = ticks;
  ex.spin_until([] { return false; }, 100ms);
  EXPECT_EQ(ticks, at_stop);
}

TEST(CallbackGate, DestroyingANodeWaitsForItsRunningCallback) {
  auto n = std::make_unique<Node>("gate_wait", "/e4", quiet());
  MultiThreadedExecutor ex(Context::default_context(), 2);
  ex.add_node(*n);
  std::atomic<bool> in_callback{false}, finished{false};
  auto t = n->create_wall_timer(5ms, [&] {
    in_callback = true;
    std::this_thread::sleep_for(200ms);
    finished = true;
  });
  std::thread spinner([&] { ex.spin(); });
  EXPECT_TRUE(wait_until([&] { return in_callback.load(); }, 5s)) << "the timer never fired";
  t.reset();
  n.reset();  // must block until the running callback finished
  EXPECT_TRUE(finished.load());
  ex.cancel();
  spinner.join();
}

TEST(Service, CallGetsItsReplyAcrossParticipants) {
  auto other = std::make_shared<Context>(Context::Options{});
  NodeOptions so = quiet();
  so.context = other;
  Node server("srv", "/e5", so);
  SingleThreadedExecutor ex(other);
  ex.add_node(server);
  auto s = server.create_service<ListNodes::Request, ListNodes::Response>(
      "~/list", [](const ListNodes::Request&, ListNodes::Response& rep) {
        rep.full_node_names = {"/a", "/b"};
        rep.unique_ids = {1, 2};
      });
  std::thread spinner([&] { ex.spin(); });
  Node client_node("cli", "/e5", quiet());
  auto client = client_node.create_client<ListNodes::Request, ListNodes::Response>("/e5/srv/list");
  ASSERT_TRUE(client->wait_for_service(5s));
  for (int i = 0; i < 3; ++i) {
    const auto rep = client->call({}, 5s);
    EXPECT_EQ(rep.full_node_names, (std::vector<std::string>{"/a", "/b"}));
  }
  ex.cancel();
  spinner.join();
}

TEST(Service, CallToAbsentServiceTimesOutNamingIt) {
  Node n("cli2", "/e6", quiet());
  auto client = n.create_client<ListNodes::Request, ListNodes::Response>("/nobody/home");
  const auto start = std::chrono::steady_clock::now();
  try {
    client->call({}, 300ms);
    FAIL() << "no timeout";
  } catch (const TimeoutError& e) {
    EXPECT_NE(std::string(e.what()).find("/nobody/home"), std::string::npos) << e.what();
  }
  EXPECT_LT(std::chrono::steady_clock::now() - start, 2s);
}

TEST(Parameters, NodeParameterServiceAnswersGet) {
  NodeOptions o = quiet();
  o.parameter("rate", 12.5);
  Node n("param_node", "/e7", o);
  EXPECT_DOUBLE_EQ(n.declare_parameter<double>("rate", 1.0, "Hz"), 12.5);
  EXPECT_EQ(n.declare_parameter<std::string>("mode", "auto"), "auto");
  EXPECT_FALSE(n.get_clock()->is_simulated());
}

// Regression tests for the concurrency review.

TEST(Timer, ResetWakesASleepingExecutor) {
  Node n("reset_node", "/r1", quiet());
  SingleThreadedExecutor ex;
  ex.add_node(n);
  std::atomic<int> ticks{0};
  auto t = n.create_wall_timer(50ms, [&] { ++ticks; });
  t->cancel();
  std::thread spinner([&] { ex.spin(); });
  std::this_thread::sleep_for(100ms);  // the executor now waits with no deadline
  const auto start = std::chrono::steady_clock::now();
  t->reset();
  wait_until([&] { return ticks > 0; }, 2s);
  const auto late = std::chrono::steady_clock::now() - start;
  ex.cancel();
  spinner.join();
  EXPECT_GE(ticks.load(), 1);
  EXPECT_LT(late, 300ms) << "a 50 ms timer fired " << std::chrono::duration<double>(late).count() << " s after reset";
}

TEST(CallbackGate, StoppedNodeDoesNotMakeTheExecutorSpin) {
  Node n("busy_node", "/r2", quiet());
  SingleThreadedExecutor ex;
  ex.add_node(n);
  auto t = n.create_wall_timer(1ms, [] {});
  ex.spin_until([] { return false; }, 20ms);
  n.stop_callbacks();
  int rounds = 0;
  const auto end = std::chrono::steady_clock::now() + 300ms;
  while (std::chrono::steady_clock::now() < end) {
    ex.spin_once(200ms);
    ++rounds;
  }
  EXPECT_LT(rounds, 10) << "spin_once returned " << rounds << " times in 300 ms: busy loop";
}

TEST(MultiThreadedExecutor, SlowCallbackDoesNotStarveOthersOnTwoThreads) {
  Node n("starve_node", "/r3", quiet());
  MultiThreadedExecutor ex(Context::default_context(), 2);
  ex.add_node(n);
  std::atomic<bool> slow_running{false};
  std::atomic<int> fast_during_slow{0};
  auto slow = n.create_wall_timer(5ms, [&] {
    slow_running = true;
    std::this_thread::sleep_for(500ms);
    slow_running = false;
  });
  auto fast = n.create_wall_timer(10ms, [&] {
    if (slow_running) ++fast_during_slow;
  });
  std::thread spinner([&] { ex.spin(); });
  wait_until([&] { return fast_during_slow >= 20; }, 2s);
  ex.cancel();
  spinner.join();
  EXPECT_GE(fast_during_slow.load(), 20) << "the 10 ms timer barely ran while the slow one held a thread";
}

TEST(MultiThreadedExecutor, SpinReturnsOnlyAfterRunningCallbacksFinished) {
  Node n("idle_node", "/r4", quiet());
  MultiThreadedExecutor ex(Context::default_context(), 2);
  ex.add_node(n);
  std::atomic<bool> started{false}, finished{false};
  auto t = n.create_wall_timer(5ms, [&] {
    if (started.exchange(true)) return;
    std::this_thread::sleep_for(300ms);
    finished = true;
  });
  std::thread spinner([&] { ex.spin(); });
  EXPECT_TRUE(wait_until([&] { return started.load(); }, 5s)) << "the timer never fired";
  ex.cancel();
  spinner.join();
  EXPECT_TRUE(finished.load()) << "spin() returned while a callback was still running";
}

TEST(CallbackGate, CallbackThrowingANonStdExceptionDoesNotWedgeTheNode) {
  auto n = std::make_unique<Node>("throw_node", "/r5", quiet());
  SingleThreadedExecutor ex;
  ex.add_node(*n);
  std::atomic<int> calls{0};
  auto t = n->create_wall_timer(5ms, [&] {
    ++calls;
    throw 42;
  });
  EXPECT_NO_THROW(ex.spin_until([&] { return calls >= 2; }, 2s));
  std::atomic<bool> closed{false};
  std::thread closer([&] {
    n->stop_callbacks();
    closed = true;
  });
  wait_until([&] { return closed.load(); }, 1s);
  EXPECT_TRUE(closed.load()) << "stop_callbacks() hung";
  if (!closed) closer.detach(); else closer.join();
}
