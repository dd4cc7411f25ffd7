// `gpipm security CMD --help` prints the usage and exits 0 for every command, and makes no keystore of "--help".
#include <gpipm/testing/command_run.hpp>
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <utility>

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

namespace {

bool has(const std::string& text, const std::string& part) { return gpipm::testing::contains(text, part); }

}  // namespace

// A bad or missing value is an error naming the option (exit 1, as every error of this tool) and makes no keystore.
TEST(SecurityCommand, ABadValueIsAnErrorNamingTheOptionAndMakesNothing) {
  gpipm::testing::TempFolder dir("gpipm_security_command");
  const std::string keys = dir.path("keys");
  const std::pair<std::string, std::string> cases[] = {
      {" --days 0", "--days"},           {" --days 5x", "--days"},         {" --days", "--days"},
      {" robot --subscribe", "--subscribe"}, {" --publish robot", "--publish"}, {" --publish=robot", "--publish"},
      {" robot --bogus", "--bogus"},
  };
  for (const auto& [args, option] : cases) {
    const gpipm::testing::CommandRun r = security("create " + keys + args);
    EXPECT_EQ(r.code, 1) << args << ": " << r.output;
    EXPECT_TRUE(has(r.output, option)) << args << ": " << r.output;
    EXPECT_FALSE(std::filesystem::exists(keys)) << args << ": a keystore was made";
  }
}

// --publish and --subscribe take the topics after them up to the next argument that is not a topic: an enclave.
TEST(SecurityCommand, TopicOptionsStopAtTheNextEnclave) {
  gpipm::testing::TempFolder dir("gpipm_security_command");
  const std::string keys = dir.path("keys");
  const gpipm::testing::CommandRun r =
      security("create " + keys + " --publish /a '/perception/*' robot --subscribe '*' viewer --days 30");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(has(r.output, "enclave robot")) << r.output;
  EXPECT_TRUE(has(r.output, "enclave viewer")) << r.output;
  EXPECT_TRUE(has(r.output, "(listed topics only)")) << r.output;
  const gpipm::testing::CommandRun l = security("list " + keys);
  EXPECT_EQ(l.code, 0) << l.output;
  EXPECT_EQ(l.output, "robot\nviewer\n");
}
