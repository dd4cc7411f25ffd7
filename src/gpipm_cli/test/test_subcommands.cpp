// The dispatcher's rule for other packages' verbs, run as a real process against a fake install prefix:
// `gpipm V S ...` runs gpipm-V-S when it is installed, else gpipm-V with S as its first argument.
#include <gpipm/testing/command_run.hpp>
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace {

using gpipm::testing::CommandRun;
using gpipm::testing::contains;

class Subcommands : public ::testing::Test {
 protected:
  void SetUp() override {
    std::filesystem::create_directories(dir_.path("prefix/lib/fakepkg"));
    script("gpipm-zzverb", "verb");
    script("gpipm-zzverb-sub", "sub");
  }
  // An executable that prints its role and its arguments.
  void script(const std::string& name, const std::string& role) {
    const std::string file = dir_.path("prefix/lib/fakepkg/" + name);
    std::ofstream(file) << "#!/bin/sh\necho \"" << role << ": $*\"\n";
    ::chmod(file.c_str(), 0755);
  }
  CommandRun gpipm(const std::string& args) {
    return gpipm::testing::run_command_line("GPIPM_PREFIX_PATH=" + dir_.path("prefix") + " " + GPIPM_EXE + " " + args);
  }
  gpipm::testing::TempFolder dir_{"gpipm_cli_subcommands"};
};

TEST_F(Subcommands, InstalledSubcommandRunsWithTheRestOfTheArguments) {
  const CommandRun r = gpipm("zzverb sub a --b");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "sub: a --b")) << r.output;
}

TEST_F(Subcommands, OtherWordsGoToTheVerb) {
  const CommandRun r = gpipm("zzverb other x");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "verb: other x")) << r.output;
  EXPECT_TRUE(contains(gpipm("zzverb").output, "verb: ")) << "the verb alone still runs";
}

TEST_F(Subcommands, OverviewListsTheVerbNotItsSubcommand) {
  const CommandRun r = gpipm("--help");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "zzverb")) << r.output;
  EXPECT_FALSE(contains(r.output, "zzverb-sub")) << r.output;
}

}  // namespace
