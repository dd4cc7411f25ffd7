// The launcher with real processes: two containers exchanging clouds over DDS, clean SIGINT shutdown, children
// that end with a killed launcher, respawn of a crashing container, publishers and subscriptions told of a killed
// peer, and the reports a user gets for a broken launch file, a crashing component process and a failing component.
#include <gtest/gtest.h>
#include <signal.h>

#include <gpipm/executor.hpp>
#include <gpipm/node.hpp>
#include <gpipm_container/child_process.hpp>
#include <sensor_msgs/msg/point_cloud2.hpp>
#include <std_msgs/msg/string.hpp>

#include <atomic>
#include <cstdio>
#include <mutex>
#include <thread>

#include "process_helpers.hpp"

using namespace gpipm;
using namespace gpipm::system_tests;
using namespace std::chrono_literals;

TEST(Launch, TwoContainersExchangeCloudsOverDds) {
  Background launcher({gpipm_exe(), "launch", workspace_file("bringup/cloud_demo.launch.yaml"), "--duration", "8",
                       "rate:=10.0"},
                      "launch");
  // A third process (this test) listens too: the clouds really travel over DDS.
  NodeOptions o;
  o.publish_logs = false;
  Node listener("system_test_listener", "/", o);
  SingleThreadedExecutor ex;
  ex.add_node(listener);
  std::atomic<int> clouds{0};
  std::vector<std::string> reports;
  auto s1 = listener.create_subscription<sensor_msgs::msg::PointCloud2>("/sensor/points", QoS::reliable(2),
                                                           [&](const sensor_msgs::msg::PointCloud2& c) {
                                                             if (c.width == 640 && c.height == 480) ++clouds;
                                                           });
  auto s2 = listener.create_subscription<std_msgs::msg::String>("/cloud_monitor/report", QoS::reliable(10),
                                                      [&](const std_msgs::msg::String& r) { reports.push_back(r.data); });
  ex.spin_until([&] { return !launcher.running(); }, 30s);
  const int code = launcher.stop(SIGINT, 10s);
  const std::string out = launcher.output();
  EXPECT_EQ(code, 0) << out;
  EXPECT_TRUE(contains(out, "loaded gpipm_perception::PcdPublisher as /sensor/cloud_source")) << out;
  EXPECT_TRUE(contains(out, "loaded gpipm_perception::CloudMonitor as /cloud_monitor")) << out;
  EXPECT_GE(clouds.load(), 20) << "this process should have received ~60 clouds in 8 s at 10 Hz";
  // The monitor in the second container reports what it received from the first.
  bool nonzero_rate = false;
  for (const auto& r : reports) {
    double rate = 0;
    if (std::sscanf(r.c_str(), "%lf clouds/s", &rate) == 1 && rate > 5) nonzero_rate = true;
  }
  EXPECT_TRUE(nonzero_rate) << "reports: " << (reports.empty() ? "none" : reports.back()) << "\n" << out;
}

TEST(Launch, SigintShutsEverythingDownWithinFiveSecondsWithExitCodeZero) {
  Background launcher({gpipm_exe(), "launch", workspace_file("bringup/cloud_demo.launch.yaml")}, "launch");
  ASSERT_TRUE(launcher.wait_for_text("loaded gpipm_perception::CloudMonitor", 30s)) << launcher.output();
  // Stopped while clouds flow: once one has reached this process too.
  NodeOptions o;
  o.publish_logs = false;
  Node listener("sigint_test_listener", "/", o);
  SingleThreadedExecutor ex;
  ex.add_node(listener);
  bool flowing = false;
  auto clouds = listener.create_subscription<sensor_msgs::msg::PointCloud2>(
      "/sensor/points", QoS::reliable(2), [&](const sensor_msgs::msg::PointCloud2&) { flowing = true; });
  ASSERT_TRUE(ex.spin_until([&] { return flowing; }, 20s)) << "no cloud on /sensor/points\n" << launcher.output();
  double seconds = 0;
  const int code = launcher.stop(SIGINT, 10s, &seconds);
  const std::string out = launcher.output();
  EXPECT_EQ(code, 0) << out;
  EXPECT_LT(seconds, 5.0) << out;
  // Every child it started is gone.
  const auto children = started_processes(out);
  for (const auto& [name, pid] : children) EXPECT_NE(::kill(pid, 0), 0) << name << " (" << pid << ") still alive";
  EXPECT_EQ(children.size(), 2u) << out;
}

TEST(Launch, AKilledLauncherTakesItsChildrenWithIt) {
  Background launcher({gpipm_exe(), "launch", workspace_file("bringup/cloud_demo.launch.yaml")}, "launch");
  ASSERT_TRUE(launcher.wait_for_text("loaded gpipm_perception::CloudMonitor", 30s)) << launcher.output();
  const auto children = started_processes(launcher.output());
  ASSERT_EQ(children.size(), 2u) << launcher.output();
  ::kill(launcher.pid(), SIGKILL);  // no chance to stop them itself
  launcher.stop(0, 10s);
  // The kernel tells each child (SIGTERM): they shut down instead of running on as orphans.
  const auto end = std::chrono::steady_clock::now() + 10s;
  for (const auto& [name, pid] : children) {
    while (::kill(pid, 0) == 0 && std::chrono::steady_clock::now() < end) std::this_thread::sleep_for(50ms);
    EXPECT_NE(::kill(pid, 0), 0) << name << " (" << pid << ") outlived the launcher";
  }
}

TEST(Launch, ACrashingContainerIsRespawnedWithItsComponentsUpToItsLimit) {
  const auto r = run_command({gpipm_exe(), "launch", data_file("crash_respawn.launch.yaml")}, 60s);
  EXPECT_FALSE(r.timed_out) << r.output;
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "killed by signal 6 (Aborted); respawning in 0.2 s; last lines:")) << r.output;
  EXPECT_TRUE(contains(r.output, "restarted container 'crash_container' (pid ")) << r.output;
  EXPECT_TRUE(contains(r.output, "components of 'crash_container' loaded again (restart 1)")) << r.output;
  EXPECT_TRUE(contains(r.output, "components of 'crash_container' loaded again (restart 2)")) << r.output;
  EXPECT_FALSE(contains(r.output, "restart 3")) << r.output;
  EXPECT_TRUE(contains(r.output, "not respawned again after 2 restarts")) << r.output;
  EXPECT_TRUE(contains(r.output, "required process 'crash_container' failed")) << r.output;
}

TEST(Launch, PublishersAndSubscriptionsAreToldWhenAPeerProcessIsKilled) {
  Background launcher({gpipm_exe(), "launch", workspace_file("bringup/cloud_demo.launch.yaml"), "rate:=5.0"},
                      "launch");
  ASSERT_TRUE(launcher.wait_for_text("loaded gpipm_perception::CloudMonitor", 30s)) << launcher.output();
  NodeOptions o;
  o.publish_logs = false;
  Node watcher("peer_watcher", "/", o);
  std::mutex m;
  std::vector<PeerChange> from_sub, from_pub;
  // The sensor container publishes /sensor/points; the monitor container subscribes to it (so it matches ours too).
  auto sub = watcher.create_subscription<sensor_msgs::msg::PointCloud2>("/sensor/points", QoS::reliable(2),
                                                          [](const sensor_msgs::msg::PointCloud2&) {});
  auto pub = watcher.create_publisher<sensor_msgs::msg::PointCloud2>("/sensor/points", QoS::reliable(2));
  sub->on_peers_changed([&](const PeerChange& c) {
    std::lock_guard<std::mutex> lock(m);
    from_sub.push_back(c);
  });
  pub->on_peers_changed([&](const PeerChange& c) {
    std::lock_guard<std::mutex> lock(m);
    from_pub.push_back(c);
  });
  const auto deadline = std::chrono::steady_clock::now() + 20s;
  while ((sub->remote_publisher_count() == 0 || pub->remote_subscription_count() == 0) &&
         std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(20ms);
  ASSERT_GE(sub->remote_publisher_count(), 1u);
  ASSERT_GE(pub->remote_subscription_count(), 1u);
  // Both containers die without a word (no participant deletion): DDS declares them lost when their lease ends.
  const auto killed = std::chrono::steady_clock::now();
  for (const auto& [name, pid] : started_processes(launcher.output())) ::kill(pid, SIGKILL);
  // (Processes of an earlier test that are still ending may be matched too: wait for no peer at all.)
  while ((sub->remote_publisher_count() > 0 || pub->remote_subscription_count() > 0) &&
         std::chrono::steady_clock::now() - killed < 30s)
    std::this_thread::sleep_for(20ms);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - killed).count();
  EXPECT_GE(sub->lost_publisher_count(), 1u);
  EXPECT_GE(pub->lost_subscription_count(), 1u);
  std::lock_guard<std::mutex> lock(m);
  ASSERT_FALSE(from_sub.empty());
  ASSERT_FALSE(from_pub.empty());
  EXPECT_EQ(from_sub.back().topic, "/sensor/points");
  EXPECT_TRUE(from_sub.back().change < 0 || from_sub.back().liveliness_lost);
  EXPECT_EQ(from_sub.back().matched, 0);
  EXPECT_LT(from_pub.back().change, 0);
  EXPECT_EQ(from_pub.back().matched, 0);
  std::printf("peers lost %.1f s after the kill (the loopback profile's lease is Cyclone's default)\n", seconds);
  launcher.stop(SIGINT, 10s);
}

TEST(Launch, BrokenLaunchFileNamesFileLineAndKey) {
  const auto r = run_command({gpipm_exe(), "launch", data_file("bad_key.launch.yaml")}, 20s);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_TRUE(contains(r.output, "bad_key.launch.yaml:9")) << r.output;
  EXPECT_TRUE(contains(r.output, "plgin")) << r.output;
  EXPECT_FALSE(contains(r.output, "started container")) << "nothing may start from a broken file\n" << r.output;
}

TEST(Launch, CrashingComponentProcessIsReportedWithStatusAndLastLines) {
  const auto r = run_command({gpipm_exe(), "launch", data_file("crash.launch.yaml")}, 40s);
  EXPECT_FALSE(r.timed_out) << r.output;
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "process 'crash_container'")) << r.output;
  EXPECT_TRUE(contains(r.output, "killed by signal 6")) << r.output;
  EXPECT_TRUE(contains(r.output, "last lines:")) << r.output;
  EXPECT_TRUE(contains(r.output, "crashing now (on purpose)")) << r.output;
}

TEST(Launch, ComponentWhoseConstructorThrowsFailsTheLaunchWithTheReason) {
  const auto r = run_command({gpipm_exe(), "launch", data_file("thrower.launch.yaml")}, 40s);
  EXPECT_FALSE(r.timed_out) << r.output;
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "Thrower refuses to start (on purpose)")) << r.output;
}

TEST(Launch, MisspelledParameterIsRefusedNamingFileLineAndSuggestion) {
  const auto r = run_command({gpipm_exe(), "launch", data_file("typo_param.launch.yaml")}, 40s);
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "unknown parameter 'prefx'")) << r.output;
  EXPECT_TRUE(contains(r.output, "typo.params.yaml:4")) << r.output;
  EXPECT_TRUE(contains(r.output, "did you mean 'prefix'")) << r.output;
}

TEST(Launch, PrintShowsThePlanWithoutStartingAnything) {
  const auto r = run_command({gpipm_exe(), "launch", workspace_file("bringup/cloud_demo.launch.yaml"), "--print",
                              "rate:=3.0"},
                             20s);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "sensor_container")) << r.output;
  EXPECT_TRUE(contains(r.output, "gpipm_perception::PcdPublisher")) << r.output;
  EXPECT_TRUE(contains(r.output, "3")) << r.output;
  EXPECT_FALSE(contains(r.output, "started container")) << r.output;
}

// What would fail only once processes run is refused by --print, every problem at once, each with its line.
TEST(Launch, PrintRefusesAPlanThatCouldNotStartNamingEveryProblem) {
  const auto r = run_command({gpipm_exe(), "launch", "--print", data_file("bad_plan.launch.yaml"), "--prefix",
                              "nosuch=valgrind", "--prefix", "bad_container=no_such_tool_gpipm"},
                             20s);
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_FALSE(contains(r.output, "container /bad_container")) << "a plan was printed:\n" << r.output;
  for (const std::string expected :
       {"bad_plan.launch.yaml:8: component 'gpipm_perception::NoSuchClass' not found",  // unknown class
        "bad_plan.launch.yaml:9: component 'nosuch_package::X'",                       // unknown package
        "remap 'cloud' -> 'a b'",                                                      // a remap to a bad name
        "parameter 'rate' of node /pub (gpipm_perception::PcdPublisher) is a string, declared as double",
        "parameter 'rat' of node /pub", "did you mean 'rate'?",             // undeclared, inline
        "bad_plan.params.yaml:3: parameter 'seeed'", "did you mean 'seed'?",  // undeclared, under /**/pub
        "bad_plan.params.yaml:6: parameter 'framee_id' under '/**' is declared by none", "did you mean 'frame_id'?",
        "bad_plan.params.yaml:7: entry '/**/pubb' matches none", "did you mean 'pub'?",
        "--prefix nosuch=...", "'no_such_tool_gpipm' is not an executable on PATH"}) {
    EXPECT_TRUE(contains(r.output, expected)) << "missing: " << expected << "\n" << r.output;
  }
}

// The shipped launch files pass the same check (a shared parameter file's entry for a node a launch does not
// have is a warning, not an error).
TEST(Launch, ShippedLaunchFilesPassThePlanCheck) {
  const std::vector<std::vector<std::string>> launches = {
      {"bringup/cloud_demo.launch.yaml"},
      {"bringup/sim_perception.launch.yaml"},
      {"bringup/sorting_sim.launch.yaml", "model:=/tmp/m.gpm", "codebook:=/tmp/c.txt"},
      {"bringup/sorting_replay.launch.yaml", "model:=/tmp/m.gpm", "codebook:=/tmp/c.txt"}};
  for (auto args : launches) {
    args[0] = workspace_file(args[0]);
    args.insert(args.begin(), {gpipm_exe(), "launch", "--print"});
    const auto r = run_command(args, 20s);
    EXPECT_EQ(r.exit_code, 0) << args[3] << "\n" << r.output;
  }
}

TEST(Launch, PlainNodeThatFinishesEndsTheLaunchCleanly) {
  const auto r = run_command({gpipm_exe(), "launch", data_file("plain_node.launch.yaml")}, 40s);
  EXPECT_FALSE(r.timed_out) << r.output;
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "peer solo heard 0 of 0")) << r.output;
  EXPECT_TRUE(contains(r.output, "required process 'solo' finished")) << r.output;
}

TEST(Launch, ANodeRunsUnderItsLaunchPrefixOrTheOneGivenOnTheCommandLine) {
  const auto launch = [](std::vector<std::string> extra) {
    std::vector<std::string> argv{gpipm_exe(), "launch", data_file("prefixed_node.launch.yaml")};
    argv.insert(argv.end(), extra.begin(), extra.end());
    return run_command(argv, 40s);
  };
  // The file's prefix: a shell that names the command it was given, then runs it.
  const auto own = launch({});
  EXPECT_EQ(own.exit_code, 0) << own.output;
  EXPECT_TRUE(contains(own.output, "under the prefix: ")) << own.output;
  EXPECT_TRUE(contains(own.output, "discovery_peer 1 solo 5")) << own.output;
  EXPECT_TRUE(contains(own.output, "peer solo heard 0 of 0")) << own.output;
  // --prefix replaces it.
  const auto given = launch({"--prefix=solo=sh -c 'echo given prefix; exec \"$0\" \"$@\"'"});
  EXPECT_EQ(given.exit_code, 0) << given.output;
  EXPECT_TRUE(contains(given.output, "given prefix")) << given.output;
  EXPECT_FALSE(contains(given.output, "under the prefix")) << given.output;
  EXPECT_TRUE(contains(given.output, "peer solo heard 0 of 0")) << given.output;
  // A prefix for a name the file does not have is refused before anything starts.
  const auto wrong = launch({"--prefix=sollo=valgrind"});
  EXPECT_NE(wrong.exit_code, 0) << wrong.output;
  EXPECT_TRUE(contains(wrong.output, "has no container or node named 'sollo'")) << wrong.output;
  EXPECT_FALSE(contains(wrong.output, "started node")) << wrong.output;
}

TEST(Launch, UnsupportedExtraArgumentIsRefusedWithTheReason) {
  const auto r = run_command({gpipm_exe(), "launch", data_file("extra_arg.launch.yaml")}, 40s);
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "use_intra_process_comms: false is not supported")) << r.output;
}
