#include "session_replay.hpp"

#include <gtest/gtest.h>
#include <signal.h>

#include <gpipm/executor.hpp>
#include <gpipm/node.hpp>
#include <gpipm_interfaces/msg/action_result.hpp>
#include <gpipm_interfaces/msg/sorting_action.hpp>
#include <sensor_msgs/msg/point_cloud2.hpp>

#include <algorithm>
#include <set>

#include "gpipm_bag/mcap_reader.hpp"
#include "gpipm_bag/recorded_message.hpp"
#include "process_helpers.hpp"

namespace gpipm::system_tests {

namespace {

namespace msg = gpipm_interfaces::msg;
using namespace std::chrono_literals;
using Stamp = std::pair<int32_t, uint32_t>;

// The views (stamps) a recorded session decided an action on.
std::set<Stamp> decided_views(const std::string& file, const std::string& topic) {
  const bag::McapReader reader(file);
  std::set<Stamp> views;
  reader.read_messages([&](const bag::MessageView& m) {
    if (m.channel->topic != topic) return true;
    const auto a = bag::decode_recorded<msg::SortingAction>(m, file);
    views.insert({a.header.stamp.sec, a.header.stamp.nanosec});
    return true;
  });
  return views;
}

// Before the views are played: the recorder records what the chain publishes, the chain listens to the views
// and the arm's results.
void wait_until_ready(Background& replay) {
  ASSERT_TRUE(replay.wait_for_text("loaded gpipm_bag::BagRecorder", 60s)) << replay.output();
  ASSERT_TRUE(replay.wait_for_text("loaded gpipm_sorting::SortingCoordinator", 60s)) << replay.output();
  for (const std::string topic : {"/perception/objects", "/perception/hypotheses", "/scene/state", "/replay/action"})
    ASSERT_TRUE(replay.wait_for_text("recording " + topic + " ", 30s)) << topic << " not recorded\n" << replay.output();
}

void play_and_await_decisions(const std::string& session, Background& replay) {
  NodeOptions o;
  o.publish_logs = false;
  Node n("replay_test", "/", o);
  SingleThreadedExecutor ex;
  ex.add_node(n);
  std::set<Stamp> replayed;
  auto decisions = n.create_subscription<msg::SortingAction>(
      "/replay/action", QoS::reliable(100),
      [&](const msg::SortingAction& a) { replayed.insert({a.header.stamp.sec, a.header.stamp.nanosec}); });
  auto points = n.create_publisher<sensor_msgs::msg::PointCloud2>("/sensor/points", QoS::reliable(1));
  auto results = n.create_publisher<msg::ActionResult>("/sim/result", QoS::reliable(1));
  ASSERT_TRUE(points->wait_for_subscriptions(2, 20s)) << "segmenter and scene model on /sensor/points";
  ASSERT_TRUE(results->wait_for_subscriptions(2, 20s)) << "scene model and coordinator on /sim/result";
  ASSERT_TRUE(ex.spin_until([&] { return decisions->remote_publisher_count() > 0; }, 20s)) << "/replay/action";
  // /tf: where the arm's camera was for a look-again view.
  const CommandResult play = run_command({gpipm_exe(), "bag", "play", session, "--topic", "/sensor/points", "--topic",
                                          "/tf_static", "--topic", "/tf", "--topic", "/sim/action", "--topic",
                                          "/sim/result", "--wait-for-subscribers", "10", "--rate", "0.5",
                                          "--no-progress"},
                                         180s);
  ASSERT_EQ(play.exit_code, 0) << play.output;
  // The last view through the chain: a decision on every view the session decided on.
  const std::set<Stamp> session_views = decided_views(session, "/sim/action");
  const auto all_decided = [&] {
    return std::includes(replayed.begin(), replayed.end(), session_views.begin(), session_views.end());
  };
  EXPECT_TRUE(ex.spin_until(all_decided, 60s)) << replayed.size() << " of " << session_views.size()
                                                << " views decided in the replay\n" << replay.output();
}

}  // namespace

void replay_session(const std::string& session, const std::string& replay_file,
                    const std::vector<std::string>& launch_args, std::string& compare) {
  std::vector<std::string> args{"bringup/sorting_replay.launch.yaml", "record:=" + replay_file};
  args.insert(args.end(), launch_args.begin(), launch_args.end());
  Background replay(launch_in_workspace(args), "replay");
  wait_until_ready(replay);
  if (!::testing::Test::HasFatalFailure()) play_and_await_decisions(session, replay);
  EXPECT_EQ(replay.stop(SIGINT, 30s), 0) << replay.output();
  compare = run_command({gpipm_exe(), "sort", "compare", session, replay_file}, 60s).output;
}

}  // namespace gpipm::system_tests
