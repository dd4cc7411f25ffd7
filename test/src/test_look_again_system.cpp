// The demo with a policy that looks before it pushes (looks:=1): the coordinator sends LOOK_AGAIN for an uncertain
// object, the simulated arm answers it without touching the table and tells the sensor where it put the camera,
// the sensor's next frame is taken from there (its pose on /tf at the frame's stamp), the scene model fuses that
// view, the frames of the other cycles are from home, and the session still sorts the table empty; replayed, each
// of its decisions is taken again.
#include <gtest/gtest.h>

#include <gpipm_interfaces/msg/action_result.hpp>
#include <gpipm_interfaces/msg/scene_state.hpp>
#include <gpipm_interfaces/msg/sorting_action.hpp>
#include <sensor_msgs/msg/point_cloud2.hpp>
#include <tf2_msgs/msg/tf_message.hpp>

#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "gpipm_bag/mcap_reader.hpp"
#include "gpipm_bag/recorded_message.hpp"
#include "process_helpers.hpp"
#include "session_replay.hpp"
#include "sorting_test_data.hpp"

using namespace gpipm;
using namespace gpipm::system_tests;
using namespace std::chrono_literals;
namespace msg = gpipm_interfaces::msg;

namespace {

using Stamp = std::pair<int32_t, uint32_t>;

template <class Header>
Stamp stamp_of(const Header& h) {
  return {h.stamp.sec, h.stamp.nanosec};
}

// What a recorded session shows of its looks: the actions, their results, the clouds' frames in order, the camera
// poses on /tf, and the views the scene model fused.
struct Recording {
  std::vector<msg::SortingAction> actions;
  std::map<uint64_t, msg::ActionResult> results;  // by action id
  std::vector<std::pair<Stamp, std::string>> clouds;  // stamp, frame
  std::map<Stamp, geometry_msgs::msg::TransformStamped> look_poses;
  std::vector<geometry_msgs::msg::TransformStamped> home_poses;
  std::set<Stamp> states;
};

Recording read_recording(const std::string& file) {
  const bag::McapReader reader(file);
  Recording r;
  reader.read_messages([&](const bag::MessageView& m) {
    const std::string& topic = m.channel->topic;
    if (topic == "/sim/action") r.actions.push_back(bag::decode_recorded<msg::SortingAction>(m, file));
    if (topic == "/sim/result") {
      const auto a = bag::decode_recorded<msg::ActionResult>(m, file);
      r.results[a.action_id] = a;
    }
    if (topic == "/sensor/points") {
      const auto c = bag::decode_recorded<sensor_msgs::msg::PointCloud2>(m, file);
      r.clouds.push_back({stamp_of(c.header), c.header.frame_id});
    }
    if (topic == "/tf")
      for (const auto& t : bag::decode_recorded<tf2_msgs::msg::TFMessage>(m, file).transforms)
        if (t.child_frame_id == "camera_look") r.look_poses[stamp_of(t.header)] = t;
    if (topic == "/tf_static")
      for (const auto& t : bag::decode_recorded<tf2_msgs::msg::TFMessage>(m, file).transforms)
        if (t.child_frame_id == "camera") r.home_poses.push_back(t);
    if (topic == "/scene/state") r.states.insert(stamp_of(bag::decode_recorded<msg::SceneState>(m, file).header));
    return true;
  }, bag::ReadOrder::log_time);
  return r;
}

double distance(const geometry_msgs::msg::Vector3& a, const geometry_msgs::msg::Vector3& b) {
  return std::sqrt((a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y) + (a.z - b.z) * (a.z - b.z));
}

class LookAgainSystem : public SmallSortingSetupTest {};

}  // namespace

TEST_F(LookAgainSystem, DemoLooksAtAnUncertainObjectFromAnotherSideAndStillSortsTheTableEmpty) {
  // Threshold 1: every object is uncertain; looks:=1 looks at each once before isolating it.
  const CommandResult run = run_command(
      launch_in_workspace({"bringup/sorting_sim.launch.yaml", "model:=" + path("m.gpm"), "codebook:=" + path("cb.txt"),
                           "world:=" + path("world.yaml"), "record:=" + path("looks.mcap"), "threshold:=1.0",
                           "looks:=1"}),
      300s);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_TRUE(contains(run.output, "sorting finished: the table is empty")) << run.output;
  const Recording r = read_recording(path("looks.mcap"));

  // A LOOK_AGAIN at a track's position, answered with success; the world was not changed by it.
  std::vector<msg::SortingAction> looks;
  for (const auto& a : r.actions)
    if (a.kind == msg::SortingAction::LOOK_AGAIN) looks.push_back(a);
  ASSERT_FALSE(looks.empty()) << run.output;
  for (const auto& a : looks) {
    ASSERT_EQ(r.results.count(a.action_id), 1u) << "no result for look " << a.action_id;
    EXPECT_TRUE(r.results.at(a.action_id).success) << r.results.at(a.action_id).message;
    EXPECT_TRUE(contains(r.results.at(a.action_id).message, "looked again")) << r.results.at(a.action_id).message;
  }

  // Each look's next frame is from the look-again pose (on /tf at its stamp, away from home) and was fused; the
  // frame after it is from home again.
  ASSERT_EQ(r.home_poses.size(), 1u);
  std::size_t looked = 0;
  for (std::size_t i = 0; i < r.clouds.size(); ++i) {
    if (r.clouds[i].second != "camera_look") continue;
    ++looked;
    const auto pose = r.look_poses.find(r.clouds[i].first);
    ASSERT_NE(pose, r.look_poses.end()) << "no camera pose on /tf at the look-again frame's stamp";
    EXPECT_GT(distance(pose->second.transform.translation, r.home_poses[0].transform.translation), 0.2);
    EXPECT_EQ(r.states.count(r.clouds[i].first), 1u) << "the scene model did not fuse the look-again view";
  }
  // One frame from another side per look (two looks in a row: two such frames), every other one from home.
  EXPECT_EQ(looked, looks.size());
  ASSERT_FALSE(r.clouds.empty());
  EXPECT_EQ(r.clouds.back().second, "camera") << "the empty table was seen from home";
  EXPECT_TRUE(contains(run.output, "all processes ended cleanly")) << run.output;

  // Replayed in follow mode (its camera poses on /tf played too): every view it decided on gets a decision again.
  std::string compared;
  replay_session(path("looks.mcap"), path("looks_replay.mcap"),
                 {"model:=" + path("m.gpm"), "codebook:=" + path("cb.txt"), "threshold:=1.0", "looks:=1"}, compared);
  EXPECT_TRUE(contains(compared, "(0 views without a decision in the replay")) << compared;
  std::printf("replay: %s", compared.c_str());
}
