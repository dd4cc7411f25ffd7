// The sorting demo spread over several hosts, each a network namespace on one private bridge (TestNetwork): the
// robot runs the simulated table, camera and perception, the workstation the classifier, scene model and
// coordinator, the server the recorder, and the launcher runs on a fourth, the control host. Everything goes over
// DDS with the network profile (multicast discovery on the hosts' only link); once more with DDS Security, where a
// capture of the robot's link must not find the world's text in clear (it does on plain DDS).
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>
#include <thread>

#include <gpipm_interfaces/msg/action_result.hpp>
#include <gpipm_interfaces/msg/class_hypotheses.hpp>
#include <gpipm_interfaces/msg/cycle_report.hpp>
#include <gpipm_interfaces/msg/object_descriptors.hpp>
#include <gpipm_interfaces/msg/segmented_objects.hpp>

#include "gpipm_bag/mcap_reader.hpp"
#include "gpipm_bag/recorded_message.hpp"
#include "process_helpers.hpp"
#include "sorting_test_data.hpp"
#include "test_network.hpp"

using namespace gpipm;
using namespace gpipm::system_tests;
using namespace std::chrono_literals;
namespace fs = std::filesystem;

namespace {

// What identifies each message of a recording on the topics the link-cut test checks.
struct RecordedKeys {
  using Stamp = std::pair<int32_t, uint32_t>;
  std::set<Stamp> objects, descriptors, hypotheses;  // header stamps (each view's, carried along the chain)
  std::set<uint64_t> results, reports;               // action ids
  uint64_t worlds = 0;
};

RecordedKeys recorded_keys(const std::string& file) {
  namespace msg = gpipm_interfaces::msg;
  const auto stamp = [](const std_msgs::msg::Header& h) { return RecordedKeys::Stamp{h.stamp.sec, h.stamp.nanosec}; };
  RecordedKeys k;
  bag::McapReader reader(file);
  reader.read_messages([&](const bag::MessageView& m) {
    const std::string& topic = m.channel->topic;
    if (topic == "/perception/objects") k.objects.insert(stamp(bag::decode_recorded<msg::SegmentedObjects>(m, file).header));
    if (topic == "/perception/descriptors")
      k.descriptors.insert(stamp(bag::decode_recorded<msg::ObjectDescriptors>(m, file).header));
    if (topic == "/perception/hypotheses")
      k.hypotheses.insert(stamp(bag::decode_recorded<msg::ClassHypotheses>(m, file).header));
    if (topic == "/sim/result") k.results.insert(bag::decode_recorded<msg::ActionResult>(m, file).action_id);
    if (topic == "/sorting/report") k.reports.insert(bag::decode_recorded<msg::CycleReport>(m, file).action.action_id);
    if (topic == "/sim/world") ++k.worlds;
    return true;
  });
  return k;
}

class MultiHostSystem : public SmallSortingSetupTest {
 protected:
  void SetUp() override {
    const std::string why = TestNetwork::unavailable_reason();
    if (!why.empty()) GTEST_SKIP() << why;
  }

  // gpipm launch of the demo on the control host, with every container on its host.
  static std::vector<std::string> demo_launch(const TestNetwork& net, const std::string& record,
                                              const std::vector<std::string>& extra = {}) {
    std::vector<std::string> args{"bringup/sorting_sim.launch.yaml", "dds:=network", "robot_host:=robot",
                                  "workstation_host:=workstation", "server_host:=server", "model:=" + path("m.gpm"),
                                  "codebook:=" + path("cb.txt"), "world:=" + path("world.yaml"), "record:=" + record};
    args.insert(args.end(), extra.begin(), extra.end());
    for (const char* host : {"robot", "workstation", "server"}) args.push_back(std::string("--host=") + host + "=" + net.netns(host));
    return net.on("control", launch_in_workspace(args));
  }
  // count_marker_frames.py on `ifname`, run by `on` (a host's `ip netns exec`, or nothing for this machine's own
  // namespace), once it is capturing.
  static std::unique_ptr<Background> watch(std::vector<std::string> on, const std::string& ifname,
                                           const std::string& marker) {
    const std::vector<std::string> script{"/usr/bin/python3", data_file("count_marker_frames.py"), ifname, "600", marker};
    on.insert(on.end(), script.begin(), script.end());
    auto capture = std::make_unique<Background>(on, "capture");
    EXPECT_TRUE(capture->wait_for_text("capturing on " + ifname, 20s)) << capture->output();
    return capture;
  }
  // Frames on the robot's link, and those with the world's YAML text ("orientation:" of each object) in clear.
  static std::unique_ptr<Background> watch_robot_link(const TestNetwork& net) {
    return watch(net.on("robot", {}), "gpipm0", "orientation:");
  }
  // Frames on this machine's own interfaces but loopback, and those holding a DDS (RTPS) message.
  static std::unique_ptr<Background> watch_machine() { return watch({}, "not-lo", "RTPS"); }
  static std::pair<long, long> frames_and_marked(Background& capture) {
    capture.stop(SIGINT, 20s);
    const std::string& out = capture.output();
    long frames = -1, marked = -1;
    const auto at = out.find("frames ");
    if (at != std::string::npos) std::sscanf(out.c_str() + at, "frames %ld with-marker %ld", &frames, &marked);
    return {frames, marked};
  }
};


TEST_F(MultiHostSystem, ThreeHostsSortTheTableAndTheServerRecordsEveryTopic) {
  TestNetwork net({"control", "robot", "workstation", "server"});
  const auto capture = watch_robot_link(net);
  const auto machine = watch_machine();
  const auto robot_before = net.link_bytes("robot");
  const CommandResult r = run_command(demo_launch(net, path("session.mcap")), 300s);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "sorting finished: the table is empty")) << r.output;
  EXPECT_TRUE(contains(r.output, "on host 'robot'")) << r.output;
  EXPECT_TRUE(contains(r.output, "all processes ended cleanly")) << r.output;

  // The server's recording holds every topic of every cycle, as on one machine.
  const uint64_t requests = expect_every_cycle_recorded(path("session.mcap")).requests;
  EXPECT_GE(requests, 6u);

  // The clouds left the robot over its link (each is about 4.9 MB, at least one copy per view for perception on
  // the robot is local, one to the workstation's scene model and one to the server's recorder).
  const auto robot_after = net.link_bytes("robot");
  EXPECT_GT(robot_after.second - robot_before.second, 2 * requests * 4'000'000ull)
      << "robot sent " << robot_after.second - robot_before.second << " bytes";
  std::printf("robot link: %.1f MB sent, %.1f MB received over %llu views\n",
              static_cast<double>(robot_after.second - robot_before.second) / 1e6,
              static_cast<double>(robot_after.first - robot_before.first) / 1e6,
              static_cast<unsigned long long>(requests));
  // Plain DDS: the world's text crosses the link readable (the control for the secure test below).
  const auto [frames, marked] = frames_and_marked(*capture);
  EXPECT_GT(marked, 0) << frames << " frames, " << capture->output();
  std::printf("robot link, plain DDS: %ld frames, %ld with the world's text in clear\n", frames, marked);
  // Nothing of it reached the machine's own interfaces: the hosts' links exist only inside their namespaces.
  const auto [machine_frames, machine_rtps] = frames_and_marked(*machine);
  EXPECT_EQ(machine_rtps, 0) << machine->output();
  std::printf("this machine's interfaces but loopback: %ld frames, %ld DDS messages\n", machine_frames, machine_rtps);
}

TEST_F(MultiHostSystem, OnOneMachineTheDemoKeepsEveryDdsMessageOnLoopback) {
  const auto machine = watch_machine();
  const CommandResult r = run_command(
      launch_in_workspace({"bringup/sorting_sim.launch.yaml", "model:=" + path("m.gpm"), "codebook:=" + path("cb.txt"),
                           "world:=" + path("world.yaml"), "record:=" + path("loopback.mcap")}),
      300s);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "sorting finished: the table is empty")) << r.output;
  const auto [frames, rtps] = frames_and_marked(*machine);
  EXPECT_EQ(rtps, 0) << machine->output();
  std::printf("the demo on loopback; this machine's other interfaces: %ld frames, %ld DDS messages\n", frames, rtps);
}

TEST_F(MultiHostSystem, WithDdsSecurityThreeHostsSortAsBeforeAndNothingCrossesTheLinkInClear) {
  TestNetwork net({"control", "robot", "workstation", "server"});
  const std::string ks = path("keystore3");
  const CommandResult made = run_command({gpipm_exe(), "security", "create", ks, "launcher", "sim_container",
                                          "perception_container", "sorting_container", "recorder_container"},
                                         60s);
  ASSERT_EQ(made.exit_code, 0) << made.output;
  const auto capture = watch_robot_link(net);
  const CommandResult r = run_command(demo_launch(net, path("secure3.mcap"), {"keystore:=" + ks}), 300s);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "DDS Security on")) << r.output;
  EXPECT_TRUE(contains(r.output, "sorting finished: the table is empty")) << r.output;
  EXPECT_TRUE(contains(r.output, "all processes ended cleanly")) << r.output;
  expect_every_cycle_recorded(path("secure3.mcap"));
  // Encrypted: the same session's traffic, and not one frame with the world's text readable.
  const auto [frames, marked] = frames_and_marked(*capture);
  EXPECT_GT(frames, 1000) << capture->output();
  EXPECT_EQ(marked, 0) << frames << " frames, " << capture->output();
  std::printf("robot link, DDS Security: %ld frames, %ld with the world's text in clear\n", frames, marked);
}

TEST_F(MultiHostSystem, TheRobotsLinkCutForFiveSecondsPausesTheCycleAndTheSessionCompletes) {
  TestNetwork net({"control", "robot", "workstation", "server"});
  Background demo(demo_launch(net, path("cut.mcap")), "launch");
  // Mid-session: after the first action's result.
  ASSERT_TRUE(demo.wait_for_output([](const std::string& o) { return o.find("cycle 2: ") != std::string::npos; }, 120s))
      << demo.output();
  const auto cut = std::chrono::steady_clock::now();
  net.set_link("robot", false);
  const bool paused = demo.wait_for_text("paused in cycle", 10s);
  const double noticed = std::chrono::duration<double>(std::chrono::steady_clock::now() - cut).count();
  std::this_thread::sleep_for(std::chrono::duration<double>(std::max(0.0, 5.0 - noticed)));
  net.set_link("robot", true);
  // A latched topic of another host reaches the rejoined robot: a new reader there gets the coordinator's status.
  Background latched(net.on("robot", {"env", "GPIPM_DDS_PROFILE=network", gpipm_exe(), "topic", "echo",
                                      "/sorting/sorting_coordinator/status", "--count", "1", "--timeout", "20"}),
                     "echo");
  ASSERT_TRUE(paused) << demo.output();
  // The loss is declared when the robot's lease (3 s in the network profile) runs out, checked every 250 ms.
  EXPECT_LT(noticed, 3.0 + 1.5) << demo.output();
  std::printf("link cut: the coordinator paused %.2f s after the cut\n", noticed);
  EXPECT_TRUE(demo.wait_for_text("resumed in cycle", 30s)) << demo.output();
  EXPECT_EQ(latched.stop(0, 30s), 0) << latched.output();
  EXPECT_TRUE(contains(latched.output(), "paused in cycle") || contains(latched.output(), "resumed in cycle"))
      << latched.output();
  EXPECT_EQ(demo.stop(0, 240s), 0) << demo.output();
  const std::string out = demo.output();
  EXPECT_TRUE(contains(out, "sorting finished: the table is empty")) << out;
  EXPECT_TRUE(contains(out, "/perception/descriptors")) << out;  // named in the pause
  EXPECT_TRUE(contains(out, "(its process or host is gone)")) << out;
  // It waits a discovery period before anything new is published, so the server's recorder has the robot again.
  EXPECT_TRUE(contains(out, "every required publisher is back; resuming in 1.5 s")) << out;
  for (std::size_t at = 0, end; (end = out.find('\n', at)) != std::string::npos; at = end + 1) {
    const std::string line = out.substr(at, end - at);
    if (contains(line, "paused") || contains(line, "resum") || contains(line, " again")) std::printf("%s\n", line.c_str());
  }

  // Every reliable sample of the robot that the workstation acted on reached the server's recorder too, message by
  // message: the descriptors of each view the classifier answered (same stamp), the objects of that view, and the
  // result of each action the coordinator reported (same action id).
  const RecordedKeys keys = recorded_keys(path("cut.mcap"));
  EXPECT_FALSE(keys.hypotheses.empty());
  EXPECT_EQ(keys.descriptors, keys.hypotheses) << "views the classifier answered and the server has descriptors of";
  EXPECT_EQ(keys.objects, keys.descriptors);
  EXPECT_FALSE(keys.reports.empty());
  EXPECT_EQ(keys.results, keys.reports) << "actions reported and the server has results of";
  EXPECT_GE(keys.worlds, 5u);
}

TEST_F(MultiHostSystem, TheRobotsPerceptionContainerKilledIsRestartedThereAndTheSessionRecovers) {
  TestNetwork net({"control", "robot", "workstation", "server"});
  Background demo(demo_launch(net, path("respawn3.mcap"), {"respawn:=true"}), "launch");
  ASSERT_TRUE(demo.wait_for_text("cycle 1:", 120s)) << demo.output();
  const auto pids = started_processes(demo.output());
  ASSERT_EQ(pids.count("perception_container"), 1u) << demo.output();
  const auto killed = std::chrono::steady_clock::now();
  ASSERT_EQ(::kill(pids.at("perception_container"), SIGKILL), 0);
  ASSERT_TRUE(demo.wait_for_text("components of 'perception_container' loaded again (restart 1)", 60s))
      << demo.output();
  const double reloaded = std::chrono::duration<double>(std::chrono::steady_clock::now() - killed).count();
  EXPECT_EQ(demo.stop(0, 240s), 0) << demo.output();
  const std::string& out = demo.output();
  EXPECT_TRUE(contains(out, "restarted container 'perception_container' (pid ")) << out;
  EXPECT_TRUE(contains(out, "on host 'robot', restart 1")) << out;
  EXPECT_TRUE(contains(out, "sorting finished: the table is empty")) << out;
  EXPECT_TRUE(contains(out, "all processes ended cleanly")) << out;
  std::printf("perception container killed on the robot: running again with its components %.1f s later\n", reloaded);
}

TEST_F(MultiHostSystem, AHostThatIsNotThereIsNamedBeforeAnythingStarts) {
  const CommandResult r = run_command(
      launch_in_workspace({"bringup/sorting_sim.launch.yaml", "model:=m", "codebook:=c", "robot_host:=no-such-host-here"}),
      60s);
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "host 'no-such-host-here' is not this machine")) << r.output;
  EXPECT_TRUE(contains(r.output, "sorting_sim.launch.yaml:")) << r.output;
  EXPECT_FALSE(contains(r.output, "started container")) << r.output;
}

}  // namespace
