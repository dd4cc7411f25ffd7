// `gpipm sim` as a newcomer runs it, as a real process: every verb has --help with its defaults, output folders
// are made (or refused) before any rendering, and the progress counts the views there are.
#include <gpipm/testing/command_run.hpp>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

namespace fs = std::filesystem;

namespace {

using gpipm::testing::CommandRun;

CommandRun sim(const std::string& args) { return gpipm::testing::run_command_line(std::string(GPIPM_SIM_EXE) + " " + args); }

bool has(const std::string& text, const std::string& part) { return gpipm::testing::contains(text, part); }

class SimCommand : public ::testing::Test {
 protected:
  std::string path(const std::string& name) const { return dir_.path(name); }
  gpipm::testing::TempFolder dir_{"gpipm_sim_command"};
};

TEST_F(SimCommand, EveryVerbHasHelpWithItsDefaults) {
  for (const std::string verb : {"render", "dataset"})
    for (const std::string flag : {"--help", "-h"}) {
      const CommandRun r = sim(verb + " " + flag);
      EXPECT_EQ(r.code, 0) << verb << " " << flag << ": " << r.output;
      EXPECT_TRUE(has(r.output, "usage: gpipm sim " + verb)) << r.output;
      EXPECT_TRUE(has(r.output, "Defaults:")) << r.output;
    }
  EXPECT_TRUE(has(sim("dataset --help").output, "--instances 4")) << "the default instance count is not stated";
}

TEST_F(SimCommand, OutputFoldersAreMadeOrRefusedBeforeTheWork) {
  const CommandRun made = sim("render --objects 2 -o " + path("new/sub/world"));
  EXPECT_EQ(made.code, 0) << made.output;
  EXPECT_TRUE(fs::exists(path("new/sub/world.png")) && fs::exists(path("new/sub/world.yaml"))) << made.output;

  const CommandRun render = sim("render --objects 2 -o " + path("a_file/world"));
  EXPECT_EQ(render.code, 1) << render.output;
  EXPECT_TRUE(has(render.output, path("a_file/world"))) << render.output;
  for (const std::string option : {"-o", "--save-codebook", "--png-dir"}) {
    const std::string blocked = path("a_file/x");
    const CommandRun r = sim("dataset -o " + (option == "-o" ? blocked : path("d.csv")) + " " +
                      (option == "-o" ? "" : option + " " + blocked));
    EXPECT_EQ(r.code, 1) << option << ": " << r.output;
    EXPECT_TRUE(has(r.output, blocked)) << option << ": " << r.output;
    EXPECT_FALSE(has(r.output, "[dataset]")) << option << " refused only after rendering:\n" << r.output;
  }
}

// A preset renders its world and prints its options; an unknown one is a usage error naming the presets, and
// nothing is written.
TEST_F(SimCommand, RenderTakesAWorldPreset) {
  const CommandRun r = sim("render --preset cluttered --objects 5 --no-noise -o " + path("clutter"));
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(fs::exists(path("clutter.png")) && fs::exists(path("clutter.yaml"))) << r.output;
  EXPECT_TRUE(has(r.output, "behind")) << "the preset's options are not printed:\n" << r.output;
  const CommandRun bad = sim("render --preset messy -o " + path("messy"));
  EXPECT_EQ(bad.code, 2) << bad.output;
  EXPECT_TRUE(has(bad.output, "--preset") && has(bad.output, "cluttered_ycb")) << bad.output;
  EXPECT_FALSE(fs::exists(path("messy.png"))) << bad.output;
}

// Five stable poses asked of objects that have fewer: the count covers only the poses there are.
TEST_F(SimCommand, DatasetCountsTheViewsItRenders) {
  const CommandRun r = sim("dataset -o " + path("d/views.csv") + " --categories ball,bowl --instances 1 --poses 5 --azimuths 2 "
                    "--elevations 45 --words 4 --png-dir " + path("pngs/"));
  ASSERT_EQ(r.code, 0) << r.output;
  std::smatch progress, wrote;
  std::string last;
  const std::regex counts(R"((\d+) / (\d+) views)");
  for (std::sregex_iterator it(r.output.begin(), r.output.end(), counts), end; it != end; ++it)
    last = it->str();
  ASSERT_TRUE(std::regex_search(last, progress, std::regex(R"((\d+) / (\d+))"))) << r.output;
  EXPECT_EQ(progress[1], progress[2]) << "the last progress line does not reach its total:\n" << r.output;
  ASSERT_TRUE(std::regex_search(r.output, wrote, std::regex(R"(wrote (\d+) views.*\((\d+) views without)")))
      << r.output;
  EXPECT_EQ(std::stoi(wrote[1]) + std::stoi(wrote[2]), std::stoi(progress[2])) << r.output;
  EXPECT_LT(std::stoi(progress[2]), 2 * 5 * 2) << "a ball and a bowl have fewer than five stable poses:\n" << r.output;
  EXPECT_FALSE(has(r.output, "//")) << r.output;
}

}  // namespace
