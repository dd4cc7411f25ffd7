// The recorder and player as a user runs them: `gpipm bag record` and `gpipm bag play` processes, real
// publishers and subscribers in other processes, DDS between them, files on disk.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include "gpipm_bag/mcap_error.hpp"
#include "gpipm_bag/mcap_reader.hpp"
#include "gpipm_bag/mcap_recover.hpp"
#include "process_helpers.hpp"

namespace gpipm::system_tests {
namespace {

using namespace std::chrono_literals;
using bag::McapReader;
using bag::MessageView;

std::string bag_tool(const std::string& name) { return launch::find_executable("gpipm_bag", name); }

std::string temp_path(const std::string& name) {
  return "/tmp/gpipm_bag_system_" + std::to_string(::getpid()) + "_" + name;
}

// Every message of a file, per topic, as payload bytes in log-time order.
std::map<std::string, std::vector<std::vector<uint8_t>>> payloads(const std::string& path) {
  std::map<std::string, std::vector<std::vector<uint8_t>>> out;
  McapReader reader(path);
  reader.read_messages(
      [&](const MessageView& m) {
        out[m.channel->topic].emplace_back(m.data, m.data + m.size);
        return true;
      },
      bag::ReadOrder::log_time);
  return out;
}

// The text of a std_msgs::msg::String sample in little-endian CDR.
std::string cdr_string(const std::vector<uint8_t>& b) {
  if (b.size() < 9) return "<short>";
  uint32_t n = 0;
  std::memcpy(&n, b.data() + 4, 4);
  if (n == 0 || 8 + n > b.size()) return "<bad length>";
  return std::string(reinterpret_cast<const char*>(b.data()) + 8, n - 1);
}

// The sequence number a test cloud carries in its first data bytes (after the fixed header fields).
bool strings_are_sequence(const std::vector<std::vector<uint8_t>>& messages, size_t expected) {
  if (messages.size() != expected) return false;
  for (size_t i = 0; i < messages.size(); ++i)
    if (cdr_string(messages[i]) != std::to_string(i)) return false;
  return true;
}

std::map<std::string, std::string> metadata(const std::string& path, const std::string& name) {
  McapReader reader(path);
  for (const auto& m : reader.read_metadata())
    if (m.name == name) return m.metadata;
  return {};
}

std::unique_ptr<Background> start_recorder(const std::vector<std::string>& extra, const std::string& name) {
  std::vector<std::string> argv = {gpipm_exe(), "bag", "record"};
  argv.insert(argv.end(), extra.begin(), extra.end());
  auto rec = std::make_unique<Background>(argv, name);
  EXPECT_TRUE(rec->wait_for_text("writing", 10s)) << rec->output();
  return rec;
}

std::unique_ptr<Background> start_publisher(const std::vector<std::string>& args, const std::string& name) {
  std::vector<std::string> argv = {bag_tool("bag_test_publisher")};
  argv.insert(argv.end(), args.begin(), args.end());
  return std::make_unique<Background>(argv, name);
}

TEST(BagSystem, SigintLosesNoReliableMessage) {
  // A publisher at 1 kHz of small messages and one at 30 Hz of 640x480 clouds; SIGINT the moment both
  // have written their last message: the drain must bring in everything still on its way.
  const std::string out = temp_path("sigint.mcap");
  auto rec = start_recorder({"-o", out, "/chatter", "/points"}, "recorder");
  auto small = start_publisher({"--topic", "/chatter", "--kind", "string", "--rate", "1000", "--count", "3000"}, "small");
  auto clouds = start_publisher({"--topic", "/points", "--kind", "cloud", "--rate", "30", "--count", "90"}, "clouds");
  ASSERT_TRUE(small->wait_for_text("published 3000", 30s)) << small->output() << rec->output();
  ASSERT_TRUE(clouds->wait_for_text("published 90", 30s)) << clouds->output() << rec->output();
  EXPECT_EQ(rec->stop(SIGINT, 30s), 0) << rec->output();
  const auto got = payloads(out);
  ASSERT_EQ(got.count("/chatter"), 1u) << rec->output();
  EXPECT_TRUE(strings_are_sequence(got.at("/chatter"), 3000)) << got.at("/chatter").size() << " of 3000\n" << rec->output();
  ASSERT_EQ(got.count("/points"), 1u);
  EXPECT_EQ(got.at("/points").size(), 90u);
  for (const auto& cloud : got.at("/points")) EXPECT_GT(cloud.size(), 640u * 480u * 16u);
  // The counts are reported on exit and stored in the file.
  EXPECT_TRUE(contains(rec->output(), "/chatter")) << rec->output();
  const auto counts = metadata(out, "gpipm.recording.counts");
  EXPECT_EQ(counts.at("/chatter.received"), "3000");
  EXPECT_EQ(counts.at("/chatter.dropped"), "0");
  EXPECT_EQ(counts.at("/points.received"), "90");
  const auto session = metadata(out, "gpipm.session");
  EXPECT_FALSE(session.at("start_time").empty());
  EXPECT_FALSE(session.at("host").empty());
  EXPECT_TRUE(session.count("git_revision"));
  McapReader reader(out);
  // As rosbag2 writes them: profile ros2, schemas named by the ROS 2 type, with the .msg definitions.
  EXPECT_EQ(reader.header().profile, "ros2");
  for (const auto& [id, schema] : reader.schemas()) {
    EXPECT_EQ(schema.encoding, "ros2msg") << schema.name;
    const std::string text(schema.data.begin(), schema.data.end());
    if (schema.name == "std_msgs/msg/String") {
      EXPECT_EQ(text, "string data\n");
    } else {
      EXPECT_EQ(schema.name, "sensor_msgs/msg/PointCloud2");
    }
    if (schema.name == "sensor_msgs/msg/PointCloud2") {
      EXPECT_TRUE(contains(text, "MSG: std_msgs/Header\n")) << text;
    }
  }
  for (const auto& [id, channel] : reader.channels()) {
    EXPECT_TRUE(contains(channel.metadata.at("offered_qos_profiles"), "reliability: 1")) << channel.topic;
  }
  std::remove(out.c_str());
}

TEST(BagSystem, SigkillLeavesARecoverableFile) {
  const std::string out = temp_path("killed.mcap"), fixed = temp_path("recovered.mcap");
  auto rec = start_recorder({"-o", out, "/points"}, "recorder");
  auto clouds = start_publisher({"--topic", "/points", "--kind", "cloud", "--rate", "30", "--count", "300"}, "clouds");
  ASSERT_TRUE(clouds->wait_for_text("matched", 20s)) << clouds->output();
  // Twice the clouds the check below needs, so that the complete chunks on disk are enough even if the writer lags.
  ASSERT_TRUE(wait_until([&] { return recorded_messages(rec->output()) >= 60; }, 30s, "the recorder to take 60 clouds"))
      << rec->output();
  ASSERT_TRUE(rec->running());
  rec->stop(SIGKILL, 10s);
  EXPECT_THROW(McapReader{out}, bag::McapError);  // no footer: not a valid file as it is
  const CommandResult r = run_command({gpipm_exe(), "bag", "recover", out, "-o", fixed}, 60s);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto got = payloads(fixed);
  ASSERT_EQ(got.count("/points"), 1u);
  const auto& recovered = got.at("/points");
  // Each cloud fills a chunk of its own, so most of the 60 taken are complete.
  EXPECT_GT(recovered.size(), 30u);
  // Every message up to the last complete chunk: the clouds' stamps are 0, 1, 2, ... without a gap.
  for (size_t i = 0; i < recovered.size(); ++i) {
    int32_t sec = -1;
    std::memcpy(&sec, recovered[i].data() + 4, 4);
    ASSERT_EQ(sec, static_cast<int32_t>(i)) << "message " << i << " of " << recovered.size();
  }
  std::remove(out.c_str());
  std::remove(fixed.c_str());
}

TEST(BagSystem, SplitFilesAreEachValid) {
  const std::string out = temp_path("split.mcap");
  auto rec = start_recorder({"-o", out, "--split-size", "20", "--compression", "none", "/points"}, "recorder");
  auto clouds = start_publisher({"--topic", "/points", "--kind", "cloud", "--rate", "30", "--count", "30"}, "clouds");
  ASSERT_TRUE(clouds->wait_for_text("published 30", 30s)) << clouds->output();
  EXPECT_EQ(rec->stop(SIGTERM, 30s), 0) << rec->output();
  size_t total = 0, files = 0;
  for (int i = 0;; ++i) {
    const std::string part = out.substr(0, out.size() - 5) + "_" + std::to_string(i) + ".mcap";
    if (::access(part.c_str(), F_OK) != 0) break;
    ++files;
    const auto got = payloads(part);  // throws if the part is not a valid file on its own
    if (got.count("/points")) total += got.at("/points").size();
    std::remove(part.c_str());
  }
  EXPECT_GE(files, 5u);  // 30 clouds of 4.9 MB in files of 20 MB
  EXPECT_EQ(total, 30u);
}

TEST(BagSystem, QosFollowsThePublishers) {
  // A latched publisher that finished before the recorder started: its history still arrives. A best-effort
  // publisher gets a best-effort reader.
  const std::string out = temp_path("qos.mcap");
  auto latched = start_publisher({"--topic", "/map", "--kind", "string", "--rate", "100", "--count", "5", "--latched",
                                  "--wait-subscribers", "0", "--linger", "30"},
                                 "latched");
  ASSERT_TRUE(latched->wait_for_text("published 5", 10s)) << latched->output();
  auto rec = start_recorder({"-o", out, "--regex", "^/(map|sensor)"}, "recorder");
  auto lossy = start_publisher({"--topic", "/sensor", "--kind", "string", "--rate", "200", "--count", "200",
                                "--best-effort"},
                               "lossy");
  ASSERT_TRUE(lossy->wait_for_text("published 200", 20s)) << lossy->output();
  EXPECT_EQ(rec->stop(SIGINT, 30s), 0) << rec->output();
  const auto got = payloads(out);
  ASSERT_EQ(got.count("/map"), 1u) << rec->output();
  EXPECT_TRUE(strings_are_sequence(got.at("/map"), 5));
  EXPECT_GT(got.count("/sensor"), 0u);
  const auto counts = metadata(out, "gpipm.recording.counts");
  EXPECT_EQ(counts.at("/map.qos"), "reliable transient_local");
  EXPECT_EQ(counts.at("/sensor.qos"), "best_effort volatile");
  EXPECT_EQ(got.count("/rosout"), 0u);  // not matched by --regex
  std::remove(out.c_str());
}

std::vector<std::vector<uint8_t>> read_received(const std::string& path) {
  std::vector<std::vector<uint8_t>> out;
  std::ifstream in(path, std::ios::binary);
  uint32_t n = 0;
  while (in.read(reinterpret_cast<char*>(&n), 4)) {
    std::vector<uint8_t> b(n);
    in.read(reinterpret_cast<char*>(b.data()), n);
    out.push_back(std::move(b));
  }
  return out;
}

TEST(BagSystem, PlayGivesTypedSubscribersTheRecordedBytes) {
  const std::string out = temp_path("play.mcap"), received = temp_path("received.bin"),
                    clock_received = temp_path("clock.bin");
  {
    auto rec = start_recorder({"-o", out, "/chatter", "/points"}, "recorder");
    auto small = start_publisher({"--topic", "/chatter", "--kind", "string", "--rate", "500", "--count", "500"}, "small");
    auto clouds = start_publisher({"--topic", "/points", "--kind", "cloud", "--rate", "30", "--count", "10"}, "clouds");
    ASSERT_TRUE(small->wait_for_text("published 500", 20s));
    ASSERT_TRUE(clouds->wait_for_text("published 10", 20s));
    ASSERT_EQ(rec->stop(SIGINT, 30s), 0) << rec->output();
  }
  const auto recorded = payloads(out);
  ASSERT_EQ(recorded.at("/chatter").size(), 500u);

  Background sub({bag_tool("bag_test_subscriber"), "--topic", "/chatter", "--type", "std_msgs/msg/String",
                  "--count", "500", "--out", received, "--timeout", "30"},
                 "subscriber");
  Background clock_sub({bag_tool("bag_test_subscriber"), "--topic", "/clock", "--type", "rosgraph_msgs/msg/Clock",
                        "--count", "5", "--out", clock_received, "--timeout", "30"},
                       "clock");
  ASSERT_TRUE(sub.wait_for_text("ready", 10s));
  ASSERT_TRUE(clock_sub.wait_for_text("ready", 10s));
  // Only /chatter (a subset), four times as fast, with /clock.
  const CommandResult play = run_command(
      {gpipm_exe(), "bag", "play", out, "--topic", "/chatter", "--rate", "4", "--clock", "--wait-for-subscribers", "10"},
      60s);
  ASSERT_EQ(play.exit_code, 0) << play.output;
  EXPECT_TRUE(contains(play.output, "500 messages published")) << play.output;
  EXPECT_EQ(sub.stop(0, 30s), 0) << sub.output();
  EXPECT_EQ(clock_sub.stop(0, 30s), 0) << clock_sub.output();
  const auto got = read_received(received);
  ASSERT_EQ(got.size(), 500u);
  for (size_t i = 0; i < got.size(); ++i) ASSERT_EQ(got[i], recorded.at("/chatter")[i]) << "message " << i;

  // Export decodes with the stored schema: one JSON row and one PCD file per recorded cloud.
  const std::string pcd_dir = temp_path("pcd");
  const std::string rows = temp_path("points.jsonl");
  ASSERT_EQ(::mkdir(pcd_dir.c_str(), 0755), 0);
  const CommandResult exported = run_command(
      {gpipm_exe(), "bag", "export", out, "--topic", "/points", "--format", "jsonl", "-o", rows, "--pcd-dir", pcd_dir}, 60s);
  ASSERT_EQ(exported.exit_code, 0) << exported.output;
  std::ifstream lines(rows);
  size_t n_rows = 0;
  for (std::string line; std::getline(lines, line);) {
    EXPECT_EQ(nlohmann::json::parse(line).at("message").value("width", 0), 640) << line.substr(0, 300);
    ++n_rows;
  }
  EXPECT_EQ(n_rows, 10u);
  for (int i = 0; i < 10; ++i) {
    char name[64];
    std::snprintf(name, sizeof name, "/points_%06d.pcd", i);
    std::ifstream pcd(pcd_dir + name);
    std::string header;
    std::getline(pcd, header);
    EXPECT_TRUE(contains(header, "PCD")) << pcd_dir + name << ": " << header;
    std::remove((pcd_dir + name).c_str());
  }
  ::rmdir(pcd_dir.c_str());
  std::remove(rows.c_str());

  // A start past the end of a ~1 s recording selects nothing: said, with the recording's time range, and an error.
  const CommandResult late = run_command({gpipm_exe(), "bag", "play", out, "--start", "100"}, 30s);
  EXPECT_NE(late.exit_code, 0) << late.output;
  EXPECT_TRUE(contains(late.output, "past the end of the recording")) << late.output;
  EXPECT_TRUE(contains(late.output, out)) << late.output;
  std::remove(out.c_str());
  std::remove(received.c_str());
  std::remove(clock_received.c_str());
}

TEST(BagSystem, BadArgumentsAndFilesAreNamed) {
  const CommandResult regex = run_command({gpipm_exe(), "bag", "record", "--regex", "(", "--duration", "1"}, 20s);
  EXPECT_EQ(regex.exit_code, 2) << regex.output;
  EXPECT_TRUE(contains(regex.output, "'('")) << regex.output;
  const CommandResult missing = run_command({gpipm_exe(), "bag", "play", "/nonexistent/x.mcap"}, 20s);
  EXPECT_EQ(missing.exit_code, 1) << missing.output;
  EXPECT_TRUE(contains(missing.output, "/nonexistent/x.mcap")) << missing.output;
  const CommandResult rate = run_command({gpipm_exe(), "bag", "play", "/nonexistent/x.mcap", "--rate", "fast"}, 20s);
  EXPECT_EQ(rate.exit_code, 2) << rate.output;
  // The message names the option and the value, in whatever words the parser uses.
  EXPECT_TRUE(contains(rate.output, "--rate") && contains(rate.output, "fast")) << rate.output;
  const CommandResult attach = run_command({gpipm_exe(), "bag", "record", "--attach", "/nonexistent/launch.yaml",
                                            "-o", temp_path("never.mcap"), "--duration", "1"},
                                           20s);
  EXPECT_EQ(attach.exit_code, 1) << attach.output;
  EXPECT_TRUE(contains(attach.output, "/nonexistent/launch.yaml")) << attach.output;
  EXPECT_NE(::access(temp_path("never.mcap").c_str(), F_OK), 0) << "a recording was started without its attachment";
}

}  // namespace
}  // namespace gpipm::system_tests

namespace gpipm::system_tests {
namespace {

TEST(BagSystem, RecorderComponentRecordsUntilUnloaded) {
  const std::string out = temp_path("component.mcap");
  auto container = start_container("bag_container");
  ASSERT_TRUE(container);
  const CommandResult load = run_command({gpipm_exe(), "component", "load", "/bag_container", "gpipm_bag",
                                          "gpipm_bag::BagRecorder", "-p", "output:=" + out, "-p", "regex:=^/chatter$"},
                                         30s);
  ASSERT_EQ(load.exit_code, 0) << load.output;
  auto small = start_publisher({"--topic", "/chatter", "--kind", "string", "--rate", "1000", "--count", "1000"}, "small");
  ASSERT_TRUE(small->wait_for_text("published 1000", 30s)) << small->output() << container->output();
  const CommandResult unload = run_command({gpipm_exe(), "component", "unload", "/bag_container", "1"}, 30s);
  ASSERT_EQ(unload.exit_code, 0) << unload.output;
  const auto got = payloads(out);
  ASSERT_EQ(got.count("/chatter"), 1u) << container->output();
  EXPECT_TRUE(strings_are_sequence(got.at("/chatter"), 1000)) << got.at("/chatter").size();
  std::remove(out.c_str());
}

}  // namespace
}  // namespace gpipm::system_tests
