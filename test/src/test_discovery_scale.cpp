// Twenty processes on one machine all discover each other (the loopback unicast setup of Cyclone stops at ten
// unless the participant index range is widened, as config/cyclonedds.xml does).
#include <gtest/gtest.h>
#include <signal.h>

#include "process_helpers.hpp"

using namespace gpipm::system_tests;
using namespace std::chrono_literals;

TEST(Discovery, TwentyProcessesDiscoverEachOther) {
  constexpr int kPeers = 20;
  const std::string exe = gpipm::launch::find_executable("gpipm_system_tests", "discovery_peer");
  std::vector<std::unique_ptr<Background>> peers;
  for (int i = 0; i < kPeers; ++i)
    peers.push_back(std::make_unique<Background>(
        std::vector<std::string>{exe, std::to_string(kPeers), "p" + std::to_string(i), "60"}, "peer"));
  int ok = 0;
  for (auto& p : peers) {
    p->wait_for_output([&](const std::string&) { return !p->running(); }, 90s);
    const int code = p->stop(SIGKILL, 5s);
    ok += code == 0;
    EXPECT_EQ(code, 0) << p->output();
  }
  EXPECT_EQ(ok, kPeers);
}
