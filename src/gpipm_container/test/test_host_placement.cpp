// Where a launch entry with `host:` runs: a mapped network namespace, a namespace of that name, or this machine.
#include <gtest/gtest.h>
#include <unistd.h>

#include <stdexcept>

#include "gpipm_container/host_placement.hpp"

namespace gpipm::launch {
namespace {

std::string error_of(const HostPlacement& p, const std::string& host) {
  try {
    p.command_prefix(host, "container 'c' (x.launch.yaml:3)");
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "<no exception>";
}

TEST(HostPlacement, AnEmptyHostOrThisMachineRunsHere) {
  HostPlacement p;
  EXPECT_TRUE(p.command_prefix("", "c").empty());
  EXPECT_TRUE(p.command_prefix("localhost", "c").empty());
  char name[256] = {0};
  ::gethostname(name, sizeof name - 1);
  EXPECT_TRUE(p.command_prefix(name, "c").empty());
}

TEST(HostPlacement, AnUnknownHostIsAnErrorThatSaysWhatToDo) {
  HostPlacement p;
  const std::string e = error_of(p, "no-such-host-xyz");
  EXPECT_NE(e.find("container 'c' (x.launch.yaml:3): host 'no-such-host-xyz' is not this machine"), std::string::npos) << e;
  EXPECT_NE(e.find("--host no-such-host-xyz=NETNS"), std::string::npos) << e;
}

TEST(HostPlacement, AMappingToAMissingNamespaceIsNamed) {
  HostPlacement p;
  p.map("robot=gpipm-missing-netns-xyz");
  const std::string e = error_of(p, "robot");
  EXPECT_NE(e.find("mapped to network namespace 'gpipm-missing-netns-xyz', which does not exist"), std::string::npos)
      << e;
}

TEST(HostPlacement, MappingsAreParsedAndCheckedForShape) {
  HostPlacement p;
  p.map_all("robot=ns1,server=ns-2,");
  EXPECT_EQ(p.mapped().at("robot"), "ns1");
  EXPECT_EQ(p.mapped().at("server"), "ns-2");
  EXPECT_THROW(p.map("robot"), std::invalid_argument);
  EXPECT_THROW(p.map("=ns"), std::invalid_argument);
  EXPECT_THROW(p.map("robot=../etc"), std::invalid_argument);
  EXPECT_THROW(p.map_all("a=b,c"), std::invalid_argument);
}

}  // namespace
}  // namespace gpipm::launch
