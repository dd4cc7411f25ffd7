// The launcher's supervision without processes: exits, respawns, the shutdown's escalation and the exit code, with
// the time given by the test.
#include <gtest/gtest.h>
#include <signal.h>

#include "gpipm_container/supervisor.hpp"

namespace gpipm::launch {
namespace {

using namespace std::chrono_literals;
using Kind = ExitVerdict::Kind;
using State = Supervisor::ProcessState;
const Supervisor::Clock::time_point t0{};

SupervisedProcess process(const std::string& name, bool required = false, int retries = 0, double delay_s = 0.5) {
  SupervisedProcess p;
  p.name = name;
  p.required = required;
  p.respawn.enabled = retries != 0;
  p.respawn.max_retries = retries;
  p.respawn.delay_s = delay_s;
  return p;
}

TEST(Supervisor, ShutdownSendsSigintThenSigtermThenSigkillAfterItsTimeouts) {
  Supervisor s({process("a"), process("b")}, 1000ms);
  EXPECT_FALSE(s.escalate(t0)) << "nothing is signalled while supervising";
  EXPECT_TRUE(s.request_shutdown(false));
  EXPECT_FALSE(s.request_shutdown(false)) << "a second request does not begin it again";
  EXPECT_EQ(s.escalate(t0), SIGINT);
  EXPECT_FALSE(s.escalate(t0 + 1000ms));
  EXPECT_EQ(s.escalate(t0 + 1001ms), SIGTERM);
  EXPECT_FALSE(s.escalate(t0 + 2000ms));
  EXPECT_EQ(s.escalate(t0 + 2001ms), SIGKILL);
  EXPECT_FALSE(s.escalate(t0 + 10s)) << "SIGKILL is the last";
  EXPECT_EQ(s.exit_code(), 1) << "a process that had to be killed is a failure";
}

TEST(Supervisor, ProcessesThatStopCleanlyOnSigintEndTheLaunchWithExitCodeZero) {
  Supervisor s({process("a", true), process("b")}, 1000ms);
  s.request_shutdown(false);
  ASSERT_EQ(s.escalate(t0), SIGINT);
  EXPECT_EQ(s.exited(0, true, t0 + 10ms).kind, Kind::Stopped);
  EXPECT_FALSE(s.all_ended());
  EXPECT_EQ(s.exited(1, true, t0 + 20ms).kind, Kind::Stopped);
  EXPECT_TRUE(s.all_ended());
  EXPECT_EQ(s.exit_code(), 0);
}

TEST(Supervisor, AFailingProcessIsRespawnedAfterItsDelayUpToItsLimitThenGivenUp) {
  Supervisor s({process("c", true, 2, 0.2)}, 1000ms);
  ExitVerdict v = s.exited(0, false, t0);
  EXPECT_EQ(v.kind, Kind::Respawning);
  EXPECT_EQ(v.delay, std::chrono::duration_cast<Supervisor::Clock::duration>(200ms));
  EXPECT_EQ(s.state(0), State::AwaitingRestart);
  EXPECT_FALSE(s.all_ended()) << "a process waiting for its restart is not over";
  EXPECT_TRUE(s.due_restarts(t0 + 199ms).empty());
  EXPECT_EQ(s.due_restarts(t0 + 200ms), std::vector<size_t>{0});
  EXPECT_EQ(s.restarts(0), 1);
  EXPECT_EQ(s.state(0), State::Running);
  EXPECT_EQ(s.exited(0, false, t0 + 1s).kind, Kind::Respawning);
  EXPECT_EQ(s.due_restarts(t0 + 2s), std::vector<size_t>{0});
  v = s.exited(0, false, t0 + 3s);
  EXPECT_EQ(v.kind, Kind::GaveUp);
  EXPECT_EQ(v.restarts, 2);
  EXPECT_EQ(v.shutdown_reason, "required process 'c' failed");
  EXPECT_TRUE(s.shutting_down());
  EXPECT_TRUE(s.all_ended());
  EXPECT_EQ(s.exit_code(), 1);
}

TEST(Supervisor, AProcessThatEndsWithStatusZeroIsNotRespawned) {
  Supervisor s({process("done", false, -1), process("other")}, 1000ms);
  const ExitVerdict v = s.exited(0, true, t0);
  EXPECT_EQ(v.kind, Kind::Ended);
  EXPECT_TRUE(v.shutdown_reason.empty()) << "it is not required";
  EXPECT_FALSE(s.shutting_down());
  EXPECT_TRUE(s.due_restarts(t0 + 1h).empty());
}

TEST(Supervisor, ARequiredProcessThatFinishesEndsTheLaunchCleanly) {
  Supervisor s({process("coordinator", true), process("sim")}, 1000ms);
  const ExitVerdict v = s.exited(0, true, t0);
  EXPECT_EQ(v.kind, Kind::Ended);
  EXPECT_EQ(v.shutdown_reason, "required process 'coordinator' finished");
  EXPECT_EQ(s.escalate(t0), SIGINT);
  EXPECT_EQ(s.exited(1, true, t0 + 5ms).kind, Kind::Stopped);
  EXPECT_TRUE(s.all_ended());
  EXPECT_EQ(s.exit_code(), 0);
}

TEST(Supervisor, NoRestartOnceShuttingDownAndTheWaitingProcessCountsAsEnded) {
  Supervisor s({process("c", false, -1), process("d")}, 1000ms);
  EXPECT_EQ(s.exited(0, false, t0).kind, Kind::Respawning);
  s.request_shutdown(false);
  EXPECT_TRUE(s.due_restarts(t0 + 1h).empty());
  EXPECT_EQ(s.exited(1, true, t0 + 1ms).kind, Kind::Stopped);
  EXPECT_TRUE(s.all_ended());
  EXPECT_EQ(s.exit_code(), 0) << "the failed process was not required";
}

TEST(Supervisor, AFailureDuringShutdownIsNotRespawnedAndARequiredOneFailsTheLaunch) {
  Supervisor s({process("c", true, -1)}, 1000ms);
  s.request_shutdown(false);
  const ExitVerdict v = s.exited(0, false, t0);
  EXPECT_EQ(v.kind, Kind::Ended);
  EXPECT_TRUE(v.shutdown_reason.empty()) << "the shutdown was under way";
  EXPECT_EQ(s.exit_code(), 1);
}

TEST(Supervisor, ARestartThatFailsEndsTheProcessAndARequestedFailureSetsTheExitCode) {
  Supervisor s({process("c", false, 3)}, 1000ms);
  s.exited(0, false, t0);
  ASSERT_EQ(s.due_restarts(t0 + 1s).size(), 1u);
  s.restart_failed(0);
  EXPECT_EQ(s.state(0), State::Ended);
  EXPECT_TRUE(s.request_shutdown(true));
  EXPECT_TRUE(s.all_ended());
  EXPECT_EQ(s.exit_code(), 1);
}

}  // namespace
}  // namespace gpipm::launch
