// `gpipm segment` as a user runs it, a real process on a synthetic tabletop saved as PCD: --json prints one JSON
// object per scene that a JSON parser reads back, whatever characters the scene's path holds.
#include <gpipm/testing/command_run.hpp>
#include <gtest/gtest.h>

#include <pcl/io/pcd_io.h>

#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "gpipm_perception/pcl_conversion.hpp"
#include "gpipm_perception/synthetic_tabletop.hpp"

using gpipm::testing::CommandRun;
using gpipm::testing::TempFolder;

namespace {

// `path` quoted for the shell (single quotes; a single quote in it is closed, escaped and reopened).
std::string shell_quoted(const std::string& path) {
  std::string out = "'";
  for (char c : path) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

void save_tabletop(const std::string& path) {
  gpipm::perception::SyntheticTabletopOptions options;
  options.width = 320;
  options.height = 240;
  options.fx = options.fy = 262.5;
  ASSERT_EQ(pcl::io::savePCDFileBinary(path, *gpipm::perception::to_pcl(gpipm::perception::make_synthetic_tabletop(options))), 0);
}

// Standard output only (standard error goes nowhere), so PCL's warnings cannot spoil the JSON.
CommandRun segment(const std::string& arguments) {
  return gpipm::testing::run_command_line(std::string("{ ") + GPIPM_SEGMENT_EXE + " " + arguments + " 2>/dev/null; }");
}

std::vector<nlohmann::json> json_lines(const std::string& output) {
  std::vector<nlohmann::json> out;
  std::istringstream in(output);
  for (std::string line; std::getline(in, line);) out.push_back(nlohmann::json::parse(line));
  return out;
}

}  // namespace

TEST(SegmentCommand, JsonNamesAScenePathWithQuotesTabsAndBackslashes) {
  TempFolder dir("test_segment_command");
  const std::string scene = dir.path("table \"a\"\tb\\c 'd'.pcd");
  save_tabletop(scene);
  const CommandRun r = segment(shell_quoted(scene) + " --json");
  ASSERT_EQ(r.code, 0) << r.output;
  std::vector<nlohmann::json> lines;
  ASSERT_NO_THROW(lines = json_lines(r.output)) << r.output;
  ASSERT_EQ(lines.size(), 1u) << r.output;
  EXPECT_EQ(lines[0].at("scene"), scene);
  EXPECT_EQ(lines[0].at("objects").get<std::size_t>(), lines[0].at("object_sizes").size());
  EXPECT_EQ(lines[0].at("object_points").size(), lines[0].at("object_sizes").size());
  EXPECT_GT(lines[0].at("input_points").get<std::size_t>(), 0u);
  EXPECT_TRUE(lines[0].at("stages_ms").is_object());
  EXPECT_EQ(lines[0].at("repeat"), 1);
}
