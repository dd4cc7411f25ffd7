// describe_component's command line: --help, and usage errors that exit 2 naming the argument, before any component
// is looked for.
#include <gtest/gtest.h>

#include <gpipm/testing/command_run.hpp>

namespace {

using gpipm::testing::contains;
using gpipm::testing::run_command_line;

const std::string kTool = GPIPM_DESCRIBE_COMPONENT;

TEST(DescribeComponent, HelpPrintsTheUsageAndExitsZero) {
  const auto r = run_command_line(kTool + " --help");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "PKG::CLASS")) << r.output;
}

TEST(DescribeComponent, AUsageErrorExitsTwoNamingTheArgument) {
  struct Case {
    const char* args;
    const char* named;
  };
  for (const Case& c : {Case{"pkg::Class --frobnicate", "--frobnicate"}, Case{"JustAClass", "JustAClass"},
                        Case{"pkg::Class rate:=3 stray", "stray"}, Case{"pkg::Class -o", "-o"}}) {
    const auto r = run_command_line(kTool + " " + c.args);
    EXPECT_EQ(r.code, 2) << c.args << ": " << r.output;
    EXPECT_TRUE(contains(r.output, c.named)) << c.args << ": " << r.output;
  }
}

}  // namespace
