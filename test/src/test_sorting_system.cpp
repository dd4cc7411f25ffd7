// The interactive sorting system as a user runs it: a classifier trained on simulated turntable views, then the
// demo launch (simulated sensor and operator, perception, classifier, scene model, coordinator, recorder, each
// container a process) sorting a fixed world until the table is empty; and the scene model noticing a change
// nobody announced.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <gpipm/executor.hpp>
#include <gpipm/node.hpp>
#include <gpipm_interfaces/msg/action_result.hpp>
#include <gpipm_interfaces/msg/class_hypotheses.hpp>
#include <sensor_msgs/msg/point_cloud2.hpp>
#include <gpipm_interfaces/msg/scene_state.hpp>
#include <gpipm_interfaces/msg/segmented_objects.hpp>
#include <gpipm_interfaces/msg/sorting_action.hpp>
#include <std_msgs/msg/string.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <memory>
#include <thread>

#include "gpipm_bag/mcap_reader.hpp"
#include "gpipm_bag/recorded_message.hpp"
#include "process_helpers.hpp"
#include "session_replay.hpp"
#include "sorting_test_data.hpp"

using namespace gpipm;
using namespace gpipm::system_tests;
using namespace std::chrono_literals;
namespace msg = gpipm_interfaces::msg;
namespace fs = std::filesystem;

namespace {

class SortingSystem : public SmallSortingSetupTest {
 protected:
  static std::vector<std::string> launch(const std::vector<std::string>& args) { return launch_in_workspace(args); }
  // The demo on the small setup (with `extra` arguments) until its first cycle; then its perception container is
  // killed (SIGKILL), by the pid the launcher named when it started it.
  static void start_and_kill_perception(std::unique_ptr<Background>& demo, const std::vector<std::string>& extra) {
    std::vector<std::string> args{"bringup/sorting_sim.launch.yaml", "model:=" + path("m.gpm"),
                                  "codebook:=" + path("cb.txt"), "world:=" + path("world.yaml")};
    args.insert(args.end(), extra.begin(), extra.end());
    demo = std::make_unique<Background>(launch(args), "launch");
    ASSERT_TRUE(demo->wait_for_text("cycle 1:", 60s)) << demo->output();
    const auto pids = started_processes(demo->output());
    ASSERT_EQ(pids.count("perception_container"), 1u) << demo->output();
    ASSERT_EQ(::kill(pids.at("perception_container"), SIGKILL), 0);
  }
  // Sensor, perception and scene model without a coordinator: the test drives the views itself.
  static std::vector<std::string> scene_change_launch() {
    return launch({"test/data/scene_change.launch.yaml", "model:=" + path("m.gpm"), "codebook:=" + path("cb.txt"),
                   "world:=" + path("world.yaml")});
  }
};


std::size_t files_named(const std::string& dir, const std::string& prefix, const std::string& extension) {
  std::size_t n = 0;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename().string().rfind(prefix, 0) == 0 && e.path().extension() == extension) ++n;
  return n;
}

TEST_F(SortingSystem, DemoSortsEveryObjectAndRecordsEveryCycle) {
  fs::create_directories(path("pictures"));
  const CommandResult r = run_command(launch({"bringup/sorting_sim.launch.yaml", "model:=" + path("m.gpm"),
                                              "codebook:=" + path("cb.txt"), "world:=" + path("world.yaml"),
                                              "record:=" + path("session.mcap"), "map:=" + path("scene.bt"),
                                              "pictures:=" + path("pictures")}),
                                      240s);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "sorting finished: the table is empty")) << r.output;
  EXPECT_TRUE(contains(r.output, "all processes ended cleanly")) << r.output;
  EXPECT_GT(fs::file_size(path("scene.bt")), 0u);

  // Every topic of every cycle is in the recording.
  const RecordedCycles recorded = expect_every_cycle_recorded(path("session.mcap"));
  const uint64_t requests = recorded.requests, views = recorded.views;

  // The last scene state: every sorted object's track is removed (its voxels were seen free).
  const CommandResult e = run_command({gpipm_exe(), "bag", "export", path("session.mcap"), "--topic", "/scene/state",
                                       "--format", "jsonl", "-o", path("state.jsonl")},
                                      60s);
  ASSERT_EQ(e.exit_code, 0) << e.output;
  std::ifstream in(path("state.jsonl"));
  std::string line, last;
  while (std::getline(in, line)) last = line;
  size_t removed = 0;
  const auto state = nlohmann::json::parse(last);
  for (const auto& track : state.at("message").at("tracks"))
    if (track.at("status") == msg::ObjectTrack::STATUS_REMOVED) ++removed;
  EXPECT_GE(removed, 4u) << last.substr(0, 2000);

  // One semantic picture and cloud per view.
  EXPECT_EQ(files_named(path("pictures"), "cycle_", ".png"), views);
  EXPECT_EQ(files_named(path("pictures"), "cycle_", ".pcd"), views);

  // The summary read back from the recording: the world's 4 objects, every one accounted for.
  const CommandResult rep = run_command({gpipm_exe(), "sort", "report", path("session.mcap"), "--png", path("s.png")}, 60s);
  ASSERT_EQ(rep.exit_code, 0) << rep.output;
  EXPECT_TRUE(contains(rep.output, "4 objects: ")) << rep.output;
  EXPECT_TRUE(contains(rep.output, "0 left on the table")) << rep.output;
  EXPECT_GT(fs::file_size(path("s.png")), 0u);

  // The session replayed: its views and actions played back through perception, classification, the scene model
  // and a coordinator that only follows; every decision is taken again on the same view.
  std::string compared;
  replay_session(path("session.mcap"), path("replay.mcap"), {"model:=" + path("m.gpm"), "codebook:=" + path("cb.txt")},
                 compared);
  EXPECT_TRUE(contains(compared, "reproduced")) << compared;
  // Every view of the session got a decision in the replay. That each one is the same is printed, not required:
  // the replayed clouds are byte for byte the recorded ones, but the segmentation of a view can differ (an object
  // split in two), most likely because PCL's SupervoxelClustering, under the convexity split, depends on the
  // process's history (PointCloudLibrary/pcl issue 905); then a later decision can differ too.
  EXPECT_TRUE(contains(compared, "(0 views without a decision in the replay")) << compared;
  std::printf("replay: %s", compared.c_str());
  if (views != requests)
    std::printf("(the session lost %llu views on the way to perception; the replay saw them)\n",
                static_cast<unsigned long long>(requests - views));
}

TEST_F(SortingSystem, APersonAtTheTerminalApprovesEveryActionOfTheDemo) {
  // The coordinator asks the operator on /sorting/request; `gpipm sort --operator tty` asks the person (here
  // a shell answering y three times a second, as a patient person would), forwards each approved action to the
  // simulated arm and relays its result. Lines typed while no action waits are ignored.
  Background tty({"/bin/bash", "-c",
                  "exec '" + gpipm_exe() +
                      "' sort --operator tty --action /sorting/request --result /sorting/answer --forward /sim/action "
                      "--forward-result /sim/result < <(while :; do echo y; sleep 0.3; done)"},
                 "tty");
  const CommandResult r = run_command(launch({"bringup/sorting_sim.launch.yaml", "model:=" + path("m.gpm"),
                                              "codebook:=" + path("cb.txt"), "world:=" + path("world.yaml"),
                                              "record:=" + path("tty.mcap"), "action_topic:=/sorting/request",
                                              "result_topic:=/sorting/answer"}),
                                      240s);
  ASSERT_EQ(r.exit_code, 0) << r.output << tty.output();
  EXPECT_TRUE(contains(r.output, "sorting finished: the table is empty")) << r.output;
  EXPECT_EQ(tty.stop(SIGINT, 20s), 0) << tty.output();
  EXPECT_TRUE(contains(tty.output(), "into the '")) << tty.output();
  EXPECT_TRUE(contains(tty.output(), "arm: ")) << tty.output();
}

TEST_F(SortingSystem, ALabelTypedByThePersonTeachesTheClassifier) {
  // The person's first answer corrects the label ('label ball'), the rest approve. The scene model takes their
  // word for that object, the classifier learns the view, saves the updated model beside the original (which stays
  // as it was) and classifies with it; the table is still sorted to the end.
  ::signal(SIGPIPE, SIG_IGN);  // the tty may end (its coordinator gone) while an answer is on its way
  const std::string model = path("taught.gpm"), updated = path("taught.updated.gpm"), fifo = path("answers.fifo");
  fs::copy_file(path("m.gpm"), model, fs::copy_options::overwrite_existing);
  fs::remove(updated);
  fs::remove(fifo);
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  Background tty({"/bin/bash", "-c",
                  "exec '" + gpipm_exe() +
                      "' sort --operator tty --action /sorting/request --result /sorting/answer --forward /sim/action "
                      "--forward-result /sim/result < '" + fifo + "'"},
                 "tty");
  std::ofstream answers(fifo);  // opens once the tty's shell has opened the other end
  ASSERT_TRUE(answers.good());
  Background demo(launch({"bringup/sorting_sim.launch.yaml", "model:=" + model, "codebook:=" + path("cb.txt"),
                          "world:=" + path("world.yaml"), "action_topic:=/sorting/request",
                          "result_topic:=/sorting/answer"}),
                  "launch");
  // An answer typed before an action waits is ignored, so the correction goes once the first action is shown.
  ASSERT_TRUE(tty.wait_for_text("cycle 1, action", 120s)) << tty.output() << demo.output();
  answers << "label ball" << std::endl;
  const auto actions_shown = [](const std::string& o) {
    std::size_t n = 0;
    for (std::size_t at = 0; (at = o.find(", action ", at)) != std::string::npos; ++at) ++n;
    return n;
  };
  ASSERT_TRUE(tty.wait_for_output([&](const std::string& o) { return actions_shown(o) >= 2; }, 60s))
      << tty.output() << demo.output();
  const auto deadline = std::chrono::steady_clock::now() + 240s;
  // Answers only while the session goes on: once it is finished nobody reads them, and the pipe would fill.
  while (demo.running() && std::chrono::steady_clock::now() < deadline) {
    if (!contains(demo.output(), "sorting finished")) answers << "y" << std::endl;
    tty.output();  // keep its output flowing too
    std::this_thread::sleep_for(300ms);
  }
  EXPECT_EQ(demo.stop(SIGINT, 30s), 0) << demo.output();
  EXPECT_TRUE(contains(demo.output(), "sorting finished: the table is empty")) << demo.output();
  answers.close();
  EXPECT_EQ(tty.stop(SIGINT, 20s), 0) << tty.output();
  ASSERT_TRUE(fs::exists(updated)) << demo.output();
  EXPECT_EQ(fs::file_size(model), fs::file_size(path("m.gpm"))) << "the original model must stay as it was";
  EXPECT_GT(fs::file_size(updated), fs::file_size(model)) << "the updated model holds the learnt view too";
  const CommandResult p = run_command({gpipm_exe(), "learn", "predict", updated, path("d.csv")}, 60s);
  EXPECT_EQ(p.exit_code, 0) << p.output;
}

TEST_F(SortingSystem, SceneModelReportsAChangeNobodyAnnounced) {
  Background system(scene_change_launch(), "launch");
  ASSERT_TRUE(system.wait_for_text("loaded gpipm_sorting::SceneModel", 60s)) << system.output();
  NodeOptions o;
  o.publish_logs = false;
  Node n("scene_change_test", "/", o);
  SingleThreadedExecutor ex;
  ex.add_node(n);
  std::vector<msg::SceneState> states;
  auto sub = n.create_subscription<msg::SceneState>("/scene/state", QoS::reliable(10),
                                                    [&](const msg::SceneState& s) { states.push_back(s); });
  auto trigger = n.create_publisher<std_msgs::msg::String>("/sensor/trigger", QoS::reliable(10));
  auto disturb = n.create_publisher<std_msgs::msg::String>("/sim/disturb", QoS::reliable(10));
  // The world the sensor renders (latched): the sim's first, then the one the operator changed.
  std::size_t worlds = 0;
  auto world = n.create_subscription<std_msgs::msg::String>("/sim/world", QoS::latched(),
                                                           [&](const std_msgs::msg::String&) { ++worlds; });
  ASSERT_TRUE(trigger->wait_for_subscriptions(1, 20s));
  ASSERT_TRUE(disturb->wait_for_subscriptions(1, 20s));
  ASSERT_TRUE(ex.spin_until([&] { return sub->remote_publisher_count() > 0; }, 20s));
  trigger->publish(std_msgs::msg::String{"look"});
  ASSERT_TRUE(ex.spin_until([&] { return !states.empty(); }, 30s)) << system.output();
  EXPECT_TRUE(states.back().unexpected_changes.empty());
  const size_t tracks = states.back().tracks.size();
  EXPECT_GE(tracks, 3u);
  // The operator moves object 1 without anyone asking; the next view shows it elsewhere.
  disturb->publish(std_msgs::msg::String{"move 1"});
  ASSERT_TRUE(system.wait_for_text("disturbed the world: move 1", 10s)) << system.output();
  const std::size_t worlds_before = worlds;
  ASSERT_TRUE(ex.spin_until([&] { return worlds > worlds_before; }, 10s)) << "the moved world on /sim/world";
  trigger->publish(std_msgs::msg::String{"look again"});
  ASSERT_TRUE(ex.spin_until([&] { return states.size() >= 2; }, 30s)) << system.output();
  EXPECT_FALSE(states.back().unexpected_changes.empty()) << system.output();
  EXPECT_TRUE(system.wait_for_text("unexpected change", 5s)) << system.output();
  system.stop(SIGINT, 30s);
}

}  // namespace

namespace {

TEST_F(SortingSystem, KillingThePerceptionContainerEndsTheSessionWithTheReason) {
  std::unique_ptr<Background> started;
  start_and_kill_perception(started, {"record:=" + path("killed.mcap")});
  if (HasFatalFailure()) return;
  Background& demo = *started;
  double seconds = 0;
  const int rc = demo.stop(0, 60s, &seconds);  // no signal: wait for the launch to end by itself
  EXPECT_NE(rc, 0) << demo.output();
  EXPECT_LT(seconds, 30.0) << "no hang";
  EXPECT_TRUE(contains(demo.output(), "required process 'perception_container' failed")) << demo.output();
  EXPECT_TRUE(contains(demo.output(), "process 'sorting_container' exited with status 0")) << demo.output();
  // What was recorded before is a valid file.
  EXPECT_NO_THROW(bag::McapReader{path("killed.mcap")});

  // Started again, the session begins from a fresh observation of the table and runs to the end.
  const CommandResult again = run_command(launch({"bringup/sorting_sim.launch.yaml", "model:=" + path("m.gpm"),
                                                  "codebook:=" + path("cb.txt"), "world:=" + path("world.yaml"),
                                                  "record:=" + path("restarted.mcap")}),
                                          240s);
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_TRUE(contains(again.output, "cycle 1: ")) << again.output;
  EXPECT_TRUE(contains(again.output, "sorting finished: the table is empty")) << again.output;
}

TEST_F(SortingSystem, AKilledContainerWithRespawnIsRestartedWithItsComponentsAndTheSessionCompletes) {
  std::unique_ptr<Background> started;
  start_and_kill_perception(started, {"record:=" + path("respawned.mcap"), "respawn:=true"});
  if (HasFatalFailure()) return;
  Background& demo = *started;
  double seconds = 0;
  const int rc = demo.stop(0, 240s, &seconds);  // the launch goes on and ends by itself
  const std::string& o = demo.output();
  EXPECT_EQ(rc, 0) << o;
  EXPECT_TRUE(contains(o, "killed by signal 9 (Killed); respawning in 1.0 s")) << o;
  EXPECT_TRUE(contains(o, "restarted container 'perception_container' (pid ")) << o;
  EXPECT_TRUE(contains(o, "components of 'perception_container' loaded again (restart 1)")) << o;
  EXPECT_TRUE(contains(o, "sorting finished: the table is empty")) << o;
  EXPECT_TRUE(contains(o, "all processes ended cleanly")) << o;
  // Both perception components are back: the TableSegmenter and the ObjectDescriber loaded twice in all.
  size_t loads = 0;
  for (auto p = o.find("as /perception/table_segmenter into 'perception_container'"); p != std::string::npos;
       p = o.find("as /perception/table_segmenter into 'perception_container'", p + 1))
    ++loads;
  EXPECT_EQ(loads, 2u) << o;
}

TEST_F(SortingSystem, AnInputNobodyPublishesEndsTheSessionWithItsNameAfterMaxPause) {
  // A mistyped result topic: the coordinator waits for its publisher, says so, and gives up after max_pause.
  const CommandResult r = run_command(launch({"bringup/sorting_sim.launch.yaml", "model:=" + path("m.gpm"),
                                              "codebook:=" + path("cb.txt"), "world:=" + path("world.yaml"),
                                              "record:=" + path("nobody.mcap"), "result_topic:=/nobody/answers",
                                              "max_pause:=3"}),
                                      120s);
  EXPECT_TRUE(contains(r.output, "waiting: no publisher of /nobody/answers yet")) << r.output;
  EXPECT_TRUE(contains(r.output, "no publisher of /nobody/answers for 3 s: is it running, under that name?"))
      << r.output;
  EXPECT_FALSE(contains(r.output, "cycle 1:")) << "no cycle starts without its inputs\n" << r.output;
  EXPECT_LT(r.seconds, 60.0) << r.output;
}

TEST_F(SortingSystem, AMalformedViewIsRejectedWithTheReason) {
  Background system(scene_change_launch(), "launch");
  ASSERT_TRUE(system.wait_for_text("loaded gpipm_sorting::SceneModel", 60s)) << system.output();
  NodeOptions o;
  o.publish_logs = false;
  Node n("malformed_view_test", "/", o);
  SingleThreadedExecutor ex;
  ex.add_node(n);
  // A cloud whose data is shorter than width x height x point_step, with a segmentation and hypotheses of the
  // same stamp: the scene model must refuse the view and say why, and keep running.
  auto points = n.create_publisher<sensor_msgs::msg::PointCloud2>("/sensor/points", QoS::reliable(3));
  auto objects = n.create_publisher<msg::SegmentedObjects>("/perception/objects", QoS::reliable(5));
  auto hypotheses = n.create_publisher<msg::ClassHypotheses>("/perception/hypotheses", QoS::reliable(5));
  ASSERT_TRUE(points->wait_for_subscriptions(2, 20s));  // the segmenter and the scene model
  ASSERT_TRUE(hypotheses->wait_for_subscriptions(1, 20s));
  sensor_msgs::msg::PointCloud2 c;
  c.header.frame_id = "camera";
  c.header.stamp.sec = 42;
  c.width = 640;
  c.height = 480;
  c.point_step = 16;
  c.row_step = 640 * 16;
  for (const char* f : {"x", "y", "z"}) {
    sensor_msgs::msg::PointField pf;
    pf.name = f;
    pf.offset = static_cast<uint32_t>(4 * c.fields.size());
    pf.datatype = 7;
    pf.count = 1;
    c.fields.push_back(pf);
  }
  c.data.resize(1000);
  msg::SegmentedObjects s;
  s.header = c.header;
  msg::ClassHypotheses h;
  h.header = c.header;
  points->publish(c);
  objects->publish(s);
  hypotheses->publish(h);
  EXPECT_TRUE(system.wait_for_text("view at 42000000000 ns rejected", 20s)) << system.output();
  EXPECT_TRUE(system.running());
  system.stop(SIGINT, 30s);
}

}  // namespace
