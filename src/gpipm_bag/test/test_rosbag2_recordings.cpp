// Real rosbag2 recordings (../shared/data/ros2, README there) through `gpipm bag info` and `gpipm bag export`:
// rosbag2's own test file of the talker demo, and an RGB-D capture converted to rosbag2's MCAP layout. Their
// schemas are ros2msg; what is exported must be what was recorded.
#include <gtest/gtest.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "gpipm_bag/mcap_writer.hpp"
#include "shell_command.hpp"

namespace fs = std::filesystem;

namespace {

std::string data_file(const std::string& name) {
  const char* env = std::getenv("GPIPM_DATA");
  const fs::path p = fs::path(env && *env ? env : GPIPM_BAG_DEFAULT_DATA) / "ros2" / name;
  return fs::exists(p) ? p.string() : std::string();
}

gpipm::bag::test::ShellResult bag(const std::string& args) {
  return gpipm::bag::test::run_shell(std::string(GPIPM_BAG_COMMAND) + " " + args);
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A JSONL file, each line parsed (a line that is not JSON throws, failing the test).
std::vector<nlohmann::json> jsonl(const fs::path& p) {
  std::vector<nlohmann::json> rows;
  std::ifstream in(p);
  for (std::string line; std::getline(in, line);) rows.push_back(nlohmann::json::parse(line));
  return rows;
}

struct TempDir {
  fs::path path;
  TempDir() {
    std::string t = (fs::temp_directory_path() / "gpipm_rosbag2_XXXXXX").string();
    path = ::mkdtemp(t.data());
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

}  // namespace

TEST(Rosbag2Recordings, TalkerInfoListsItsTopicsAndTypes) {
  const std::string talker = data_file("talker.mcap");
  if (talker.empty()) GTEST_SKIP() << "talker.mcap not found (set GPIPM_DATA to the shared data folder)";
  const auto r = bag("info '" + talker + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("ros2"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("/topic"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("std_msgs/msg/String"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("rcl_interfaces/msg/Log"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("messages:    20"), std::string::npos) << r.output;
}

TEST(Rosbag2Recordings, TalkerExportIsWhatWasRecorded) {
  const std::string talker = data_file("talker.mcap");
  if (talker.empty()) GTEST_SKIP() << "talker.mcap not found (set GPIPM_DATA to the shared data folder)";
  TempDir dir;
  const fs::path out = dir.path / "topic.jsonl";
  auto r = bag("export '" + talker + "' --topic /topic --format jsonl -o '" + out.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::vector<nlohmann::json> rows = jsonl(out);
  ASSERT_GE(rows.size(), 10u) << slurp(out);
  for (std::size_t i = 0; i < 10; ++i) {
    EXPECT_EQ(rows[i].at("topic"), "/topic");
    EXPECT_EQ(rows[i].at("message").at("data"), "Hello, world! " + std::to_string(i));
  }
  // Every topic at once, the one without messages included; the log lines are minimal_publisher's.
  r = bag("export '" + talker + "' --all --format csv -o '" + dir.path.string() + "'");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("exported 3 of 3 topics"), std::string::npos) << r.output;
  const std::string log = slurp(dir.path / "rosout.csv");
  EXPECT_NE(log.find("minimal_publisher"), std::string::npos) << log;
  EXPECT_NE(log.find("Publishing: 'Hello, world! 9'"), std::string::npos) << log;
  EXPECT_TRUE(fs::exists(dir.path / "parameter_events.csv"));
}

TEST(Rosbag2Recordings, ACaptureOfARealCameraExportsItsCloud) {
  const std::string capture = data_file("perception_tutorial.mcap");
  if (capture.empty()) GTEST_SKIP() << "perception_tutorial.mcap not found (set GPIPM_DATA to the shared data folder)";
  TempDir dir;
  const fs::path out = dir.path / "points.jsonl";
  const auto r = bag("export '" + capture + "' --topic /camera/depth_registered/points --format jsonl -o '" +
                     out.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("1 PCD files"), std::string::npos) << r.output;
  const std::vector<nlohmann::json> rows = jsonl(out);
  ASSERT_FALSE(rows.empty());
  const nlohmann::json& cloud = rows[0].at("message");
  EXPECT_EQ(cloud.at("header").at("frame_id"), "camera_rgb_optical_frame");
  EXPECT_EQ(cloud.at("width"), 640);
  EXPECT_EQ(cloud.at("point_step"), 32);
}

// A schema that cannot be decoded is an error naming the channel; the other channels are still exported.
TEST(Rosbag2Recordings, AnUndecodableChannelIsNamedAndTheOthersStillExport) {
  TempDir dir;
  const std::string path = (dir.path / "mixed.mcap").string();
  {
    gpipm::bag::McapWriter writer(path);
    const uint16_t good = writer.add_schema("std_msgs/msg/String", "ros2msg", std::string("string data\n"));
    const uint16_t bad = writer.add_schema("pkg/msg/Broken", "ros2msg", std::string("int32 a\nNope b\n"));
    const uint16_t a = writer.add_channel(good, "/good", "cdr");
    const uint16_t b = writer.add_channel(bad, "/broken", "cdr");
    const std::vector<uint8_t> hello = {0, 1, 0, 0, 6, 0, 0, 0, 'h', 'e', 'l', 'l', 'o', 0};
    for (uint32_t i = 0; i < 3; ++i) {
      writer.write_message(a, i, 100 + i, 100 + i, hello);
      writer.write_message(b, i, 100 + i, 100 + i, hello);
    }
    writer.close();
  }
  const auto r = bag("export '" + path + "' --all --format jsonl -o '" + dir.path.string() + "'");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("not exported: /broken: schema 'pkg/msg/Broken'"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("uses type Nope"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("exported 1 of 2 topics"), std::string::npos) << r.output;
  const std::vector<nlohmann::json> good = jsonl(dir.path / "good.jsonl");
  ASSERT_EQ(good.size(), 3u);
  for (const nlohmann::json& row : good) EXPECT_EQ(row.at("message").at("data"), "hello");
}
