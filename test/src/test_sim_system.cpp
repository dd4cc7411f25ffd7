// The simulation's components in a container process, driven over DDS as the sorting coordinator drives them:
// SimOperator publishes the world, RgbdSensor renders it on request, actions change the world.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <gpipm/executor.hpp>
#include <gpipm/node.hpp>
#include <gpipm_interfaces/msg/action_result.hpp>
#include <sensor_msgs/msg/camera_info.hpp>
#include <sensor_msgs/msg/image.hpp>
#include <sensor_msgs/msg/point_cloud2.hpp>
#include <gpipm_interfaces/msg/sorting_action.hpp>
#include <std_msgs/msg/string.hpp>

#include <cmath>
#include <cstring>
#include <algorithm>
#include <fstream>
#include <map>
#include <set>

#include "process_helpers.hpp"

using namespace gpipm;
using namespace gpipm::system_tests;
using namespace std::chrono_literals;
namespace msg = gpipm_interfaces::msg;

namespace {

struct Placed {
  int id;
  std::string category;
  double x, y;
};

// The objects on the table in the world YAML the SimOperator publishes.
std::vector<Placed> objects_of(const std::string& yaml) {
  std::vector<Placed> out;
  const YAML::Node world = YAML::Load(yaml);
  for (const auto& o : world["objects"]) {
    const auto t = o["position"];
    out.push_back({o["id"].as<int>(), o["category"].as<std::string>(), t[0].as<double>(), t[1].as<double>()});
  }
  return out;
}

class SimSystem : public ::testing::Test {
 protected:
  void SetUp() override {
    container_ = start_container("sim_test_container");
    ASSERT_TRUE(container_);
    for (const auto& [plugin, extra] : std::vector<std::pair<std::string, std::vector<std::string>>>{
             {"gpipm_sim::SimOperator", {"--namespace", "/sim", "-p", "seed:=5", "-p", "objects:=5", "-r", "world:=/sim/world"}},
             {"gpipm_sim::RgbdSensor", {"--namespace", "/sensor", "-p", "rate:=0.0", "-p", "noise:=false", "-r", "world:=/sim/world"}}}) {
      std::vector<std::string> argv = {gpipm_exe(), "component", "load", "/sim_test_container", "gpipm_sim", plugin};
      argv.insert(argv.end(), extra.begin(), extra.end());
      const CommandResult r = run_command(argv, 30s);
      ASSERT_EQ(r.exit_code, 0) << r.output << container_->output();
    }
  }
  std::unique_ptr<Background> container_;
};

TEST_F(SimSystem, RendersOnTriggerAndExecutesActions) {
  NodeOptions o;
  o.publish_logs = false;
  Node n("sim_test_peer", "/", o);
  SingleThreadedExecutor ex;
  ex.add_node(n);
  std::string world;
  std::vector<sensor_msgs::msg::PointCloud2> clouds;
  std::vector<sensor_msgs::msg::Image> truths;
  std::vector<msg::ActionResult> results;
  auto world_sub = n.create_subscription<std_msgs::msg::String>("/sim/world", QoS::latched(), [&](const std_msgs::msg::String& m) { world = m.data; });
  auto cloud_sub = n.create_subscription<sensor_msgs::msg::PointCloud2>("/sensor/points", QoS::reliable(5),
                                                           [&](const sensor_msgs::msg::PointCloud2& m) { clouds.push_back(m); });
  auto truth_sub = n.create_subscription<sensor_msgs::msg::Image>("/sensor/ground_truth", QoS::reliable(5),
                                                     [&](const sensor_msgs::msg::Image& m) { truths.push_back(m); });
  auto result_sub = n.create_subscription<msg::ActionResult>("/sim/result", QoS::reliable(10),
                                                             [&](const msg::ActionResult& m) { results.push_back(m); });
  auto trigger = n.create_publisher<std_msgs::msg::String>("/sensor/trigger", QoS::reliable(10));
  auto action = n.create_publisher<msg::SortingAction>("/sim/action", QoS::reliable(10));
  ASSERT_TRUE(ex.spin_until([&] { return !world.empty(); }, 10s)) << container_->output();
  const auto placed = objects_of(world);
  ASSERT_EQ(placed.size(), 5u);
  ASSERT_TRUE(trigger->wait_for_subscriptions(1, 10s));
  ASSERT_TRUE(ex.spin_until([&] { return cloud_sub->remote_publisher_count() > 0 && truth_sub->remote_publisher_count() > 0; }, 10s));

  trigger->publish(std_msgs::msg::String{"observe"});
  ASSERT_TRUE(ex.spin_until([&] { return !clouds.empty() && !truths.empty(); }, 10s)) << container_->output();
  EXPECT_EQ(clouds[0].width, 640u);
  EXPECT_EQ(clouds[0].height, 480u);
  EXPECT_EQ(clouds[0].data.size(), 640u * 480u * 16u);
  // Every placed object is seen by some pixel of the ground-truth image.
  std::set<int32_t> seen;
  for (size_t i = 0; i + 4 <= truths[0].data.size(); i += 4) {
    int32_t id;
    std::memcpy(&id, &truths[0].data[i], 4);
    seen.insert(id);
  }
  for (const auto& p : placed) EXPECT_TRUE(seen.count(p.id)) << "object " << p.id << " (" << p.category << ") not visible";

  // Sort the first object into its category's bin: accepted, and the world has one object fewer.
  ASSERT_TRUE(action->wait_for_subscriptions(1, 10s));
  msg::SortingAction a;
  a.action_id = 1;
  a.kind = msg::SortingAction::SORT;
  a.bin = placed[0].category;
  a.track_id = 7;
  a.target.x = placed[0].x;
  a.target.y = placed[0].y;
  world.clear();
  action->publish(a);
  ASSERT_TRUE(ex.spin_until([&] { return !results.empty() && !world.empty(); }, 10s)) << container_->output();
  EXPECT_TRUE(results[0].success) << results[0].message;
  EXPECT_EQ(results[0].action_id, 1u);
  EXPECT_EQ(results[0].track_id, 7u);
  EXPECT_EQ(objects_of(world).size(), 4u);
  const YAML::Node after = YAML::Load(world);
  ASSERT_EQ(after["removed"].size(), 1u) << world;
  EXPECT_EQ(after["removed"][0]["bin"].as<std::string>(), placed[0].category);

  // A target where nothing stands is refused with the reason.
  a.action_id = 2;
  a.target.x = 5.0;
  a.target.y = 5.0;
  action->publish(a);
  ASSERT_TRUE(ex.spin_until([&] { return results.size() >= 2; }, 10s));
  EXPECT_FALSE(results[1].success);
  EXPECT_NE(results[1].message.find("no object within"), std::string::npos) << results[1].message;

  // After the action the camera no longer sees the sorted object.
  clouds.clear();
  truths.clear();
  trigger->publish(std_msgs::msg::String{"observe"});
  ASSERT_TRUE(ex.spin_until([&] { return !truths.empty(); }, 10s));
  bool still_seen = false;
  for (size_t i = 0; i + 4 <= truths[0].data.size(); i += 4) {
    int32_t id;
    std::memcpy(&id, &truths[0].data[i], 4);
    still_seen |= id == placed[0].id;
  }
  EXPECT_FALSE(still_seen);
}

}  // namespace

namespace {

TEST(SimCommand, DatasetWritesOneLabelledRowPerViewThatLearnCanEvaluate) {
  const std::string csv = "/tmp/gpipm_sim_dataset_" + std::to_string(::getpid()) + ".csv";
  const CommandResult r = run_command({gpipm_exe(), "sim", "dataset", "-o", csv, "--categories", "can,bowl", "--instances",
                                       "2", "--poses", "1", "--elevations", "45", "--azimuths", "3", "--words", "16"},
                                      240s);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "[dataset] 12 / 12 views")) << r.output;  // progress is shown
  std::ifstream in(csv);
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header.substr(header.size() - 12), ",label,group");
  std::map<std::string, int> per_group;
  for (std::string line; std::getline(in, line);) {
    const auto comma = line.rfind(',');
    per_group[line.substr(comma + 1)]++;
    EXPECT_EQ(std::count(line.begin(), line.end(), ','), 17) << line;  // 16 words, label, group
  }
  EXPECT_EQ(per_group.size(), 4u);  // can_0, can_1, bowl_0, bowl_1
  for (const auto& [g, n] : per_group) EXPECT_EQ(n, 3) << g;
  const CommandResult e = run_command({gpipm_exe(), "learn", "evaluate", csv, "--grouped"}, 120s);
  EXPECT_EQ(e.exit_code, 0) << e.output;
  EXPECT_TRUE(contains(e.output, "leave-one-group-out (4 groups)")) << e.output;
  std::remove(csv.c_str());
}

TEST(SimCommand, BadInputIsNamed) {
  const CommandResult category = run_command({gpipm_exe(), "sim", "dataset", "-o", "/tmp/x.csv", "--categories", "teapot"}, 30s);
  EXPECT_EQ(category.exit_code, 2);
  EXPECT_TRUE(contains(category.output, "unknown category 'teapot'")) << category.output;
  EXPECT_TRUE(contains(category.output, "mug")) << category.output;
  const std::string bad = "/tmp/gpipm_bad_world_" + std::to_string(::getpid()) + ".yaml";
  std::ofstream(bad) << "name: x\ntable: {size: [1.2, 0.8], height: 0.75}\nobjects:\n  - id: 1\n    category: teapot\n";
  const CommandResult world = run_command({gpipm_exe(), "sim", "render", "--world", bad, "-o", "/tmp/never"}, 30s);
  EXPECT_EQ(world.exit_code, 1);
  EXPECT_TRUE(contains(world.output, bad)) << world.output;
  EXPECT_TRUE(contains(world.output, "teapot")) << world.output;
  std::remove(bad.c_str());
}

}  // namespace
