// component_container's command line: --help, ROS's --ros-args, and an argument that is neither refused (exit 2,
// naming it) before the container starts.
#include <gtest/gtest.h>

#include <gpipm/testing/command_run.hpp>

namespace {

using gpipm::testing::contains;
using gpipm::testing::run_command_line;

const std::string kContainer = GPIPM_COMPONENT_CONTAINER;

TEST(ContainerCommand, HelpPrintsTheUsageAndExitsZero) {
  const auto r = run_command_line(kContainer + " --help");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "--ros-args")) << r.output;
}

TEST(ContainerCommand, AStrayArgumentExitsTwoNamingIt) {
  for (const char* args : {"--frobnicate", "stray --ros-args -r __node:=c"}) {
    const auto r = run_command_line(kContainer + " " + args);
    EXPECT_EQ(r.code, 2) << args << ": " << r.output;
    EXPECT_TRUE(contains(r.output, std::string(args).substr(0, std::string(args).find(' ')))) << r.output;
  }
}

TEST(ContainerCommand, ABadRosArgumentIsAnErrorNamingIt) {
  const auto r = run_command_line(kContainer + " --ros-args --frob");
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_TRUE(contains(r.output, "--frob")) << r.output;
}

}  // namespace
