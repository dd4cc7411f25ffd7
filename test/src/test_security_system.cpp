// The sorting demo with DDS Security, as a user runs it: `gpipm security create` makes the keystore, the launch
// gets keystore:=, and every process joins as its own enclave. The demo sorts as it does on plain DDS; a process of
// the same keystore can watch it; a process without credentials or with another CA's cannot even see its topics.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "process_helpers.hpp"
#include "sorting_test_data.hpp"

using namespace gpipm::system_tests;
using namespace std::chrono_literals;

namespace {

class SecureSorting : public SmallSortingSetupTest {
 protected:
  static CommandResult security(const std::vector<std::string>& args) {
    std::vector<std::string> argv{gpipm_exe(), "security"};
    argv.insert(argv.end(), args.begin(), args.end());
    return run_command(argv, 60s);
  }
  // `gpipm topic echo TOPIC` once, as the credentials given (none: plain DDS).
  static std::vector<std::string> echo(const std::string& keystore, const std::string& enclave,
                                       const std::string& topic, double timeout) {
    std::vector<std::string> argv{"env", "-u", "GPIPM_SECURITY_KEYSTORE", "-u", "GPIPM_SECURITY_ENCLAVE"};
    if (!keystore.empty()) {
      argv.push_back("GPIPM_SECURITY_KEYSTORE=" + keystore);
      argv.push_back("GPIPM_SECURITY_ENCLAVE=" + enclave);
    }
    for (const std::string& a : {gpipm_exe(), std::string("topic"), std::string("echo"), topic,
                                 std::string("--count"), std::string("1"), std::string("--timeout"),
                                 std::to_string(timeout)})
      argv.push_back(a);
    return argv;
  }
};

TEST_F(SecureSorting, EveryProcessAuthenticatesTheDemoSortsAndStrangersSeeNothing) {
  const std::string ks = path("keystore"), foreign = path("foreign");
  const CommandResult made = security({"create", ks, "launcher", "sim_container", "perception_container",
                                       "sorting_container", "recorder_container", "observer"});
  ASSERT_EQ(made.exit_code, 0) << made.output;
  ASSERT_EQ(security({"create", foreign, "observer"}).exit_code, 0);

  Background demo(launch_in_workspace({"bringup/sorting_sim.launch.yaml", "model:=" + path("m.gpm"),
                                       "codebook:=" + path("cb.txt"), "world:=" + path("world.yaml"),
                                       "record:=" + path("secure.mcap"), "keystore:=" + ks}),
                  "launch");
  ASSERT_TRUE(demo.wait_for_text("DDS Security on", 30s)) << demo.output();
  // While it runs: an observer of the same keystore, a process without credentials, one with another CA's.
  Background observer(echo(ks, "observer", "/tf_static", 20), "observer");
  Background plain(echo("", "", "/tf_static", 6), "plain");
  Background stranger(echo(foreign, "observer", "/tf_static", 6), "stranger");

  double seconds = 0;
  const int rc = demo.stop(0, 240s, &seconds);
  ASSERT_EQ(rc, 0) << demo.output();
  EXPECT_TRUE(contains(demo.output(), "sorting finished: the table is empty")) << demo.output();
  EXPECT_TRUE(contains(demo.output(), "all processes ended cleanly")) << demo.output();
  // Every topic of every cycle reached the recorder, as on plain DDS.
  expect_every_cycle_recorded(path("secure.mcap"));

  EXPECT_EQ(observer.stop(0, 30s), 0) << observer.output();
  EXPECT_TRUE(contains(observer.output(), "transforms:")) << observer.output();
  EXPECT_NE(plain.stop(0, 30s), 0) << plain.output();
  EXPECT_TRUE(contains(plain.output(), "no publisher on topic '/tf_static'")) << plain.output();
  EXPECT_NE(stranger.stop(0, 30s), 0) << stranger.output();
  EXPECT_TRUE(contains(stranger.output(), "no publisher on topic '/tf_static'")) << stranger.output();
}

TEST_F(SecureSorting, AKeystoreWithoutAProcesssEnclaveStopsTheLaunchBeforeAnythingStarts) {
  const std::string ks = path("partial");
  ASSERT_EQ(security({"create", ks, "launcher", "sim_container"}).exit_code, 0);
  const CommandResult r = run_command(
      launch_in_workspace({"bringup/sorting_sim.launch.yaml", "model:=" + path("m.gpm"), "codebook:=" + path("cb.txt"),
                           "world:=" + path("world.yaml"), "record:=" + path("none.mcap"), "keystore:=" + ks}),
      60s);
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "has no complete enclave for: perception_container sorting_container "
                                 "recorder_container"))
      << r.output;
  EXPECT_TRUE(contains(r.output, "gpipm security create " + ks + " perception_container")) << r.output;
  EXPECT_FALSE(contains(r.output, "started container")) << r.output;
}

TEST_F(SecureSorting, PlainDdsStaysTheDefault) {
  const CommandResult r = run_command(
      launch_in_workspace({"bringup/sorting_sim.launch.yaml", "model:=" + path("m.gpm"), "codebook:=" + path("cb.txt"),
                           "--print"}),
      30s);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "set_env GPIPM_SECURITY_KEYSTORE=''")) << r.output;
  EXPECT_TRUE(contains(r.output, "set_env GPIPM_DDS_PROFILE=loopback")) << r.output;
}

}  // namespace
