// `gpipm security CMD --help` prints the usage and exits 0 for every command, and makes no keystore of "--help".
#include <gpipm/testing/command_run.hpp>
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace {

gpipm::testing::CommandRun security(const std::string& args) {
  return gpipm::testing::run_command_line(std::string(GPIPM_SECURITY_EXE) + " " + args);
}

}  // namespace

TEST(SecurityCommand, EveryCommandHasHelp) {
  for (const std::string command : {"create", "list"})
    for (const std::string flag : {"--help", "-h"}) {
      const gpipm::testing::CommandRun r = security(command + " " + flag);
      EXPECT_EQ(r.code, 0) << command << " " << flag << ": " << r.output;
      EXPECT_NE(r.output.find("usage: gpipm security create"), std::string::npos) << r.output;
      EXPECT_NE(r.output.find("--days 3650"), std::string::npos) << "the default is not stated:\n" << r.output;
    }
  EXPECT_FALSE(std::filesystem::exists("--help")) << "a keystore named --help was made";
}
