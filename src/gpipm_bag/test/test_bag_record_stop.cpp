// `gpipm bag record` stopped with SIGINT while a topic publishes at 20 Hz: it stops taking samples at
// once (none sent after the signal is recorded), drains, closes a valid file and exits 0 promptly.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "gpipm_bag/mcap_reader.hpp"

using namespace gpipm::bag;

namespace {

using SteadyClock = std::chrono::steady_clock;

std::uint64_t wall_ns() {
  return static_cast<std::uint64_t>(
      std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch()).count());
}

// Starts `argv` with stdout and stderr going to `log`.
pid_t spawn(const std::vector<std::string>& argv, const std::string& log) {
  const pid_t pid = ::fork();
  if (pid != 0) return pid;
  const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  ::dup2(fd, 1);
  ::dup2(fd, 2);
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  ::execv(args[0], args.data());
  ::_exit(127);
}

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The exit code, or -1 when the process did not end within `limit` (it is then killed).
int wait_for_exit(pid_t pid, std::chrono::seconds limit) {
  const auto deadline = SteadyClock::now() + limit;
  int status = 0;
  while (::waitpid(pid, &status, WNOHANG) == 0) {
    if (SteadyClock::now() > deadline) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &status, 0);
      return -1;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(BagRecordStop, SigintStopsTakingSamplesAtOnce) {
  const std::string tag = std::to_string(::getpid());
  const std::string topic = "/bag_record_stop_" + tag, bag = "/tmp/gpipm_bag_record_stop_" + tag + ".mcap";
  const std::string record_log = bag + ".record.log", publish_log = bag + ".publish.log";
  const pid_t recorder = spawn({GPIPM_BAG_COMMAND, "record", topic, "-o", bag, "--no-progress"}, record_log);
  const pid_t publisher = spawn({BAG_TEST_PUBLISHER, "--topic", topic, "--kind", "string", "--rate", "20", "--count",
                                 "2000", "--wait-subscribers", "1", "--linger", "0"},
                                publish_log);
  const auto deadline = SteadyClock::now() + std::chrono::seconds(30);
  while (slurp(publish_log).find("matched") == std::string::npos && SteadyClock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  ASSERT_NE(slurp(publish_log).find("matched"), std::string::npos) << slurp(publish_log) << slurp(record_log);
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));

  const std::uint64_t signalled = wall_ns();
  const auto signalled_steady = SteadyClock::now();
  ::kill(recorder, SIGINT);
  const int rc = wait_for_exit(recorder, std::chrono::seconds(20));
  const double stop_s = std::chrono::duration<double>(SteadyClock::now() - signalled_steady).count();
  ::kill(publisher, SIGTERM);
  wait_for_exit(publisher, std::chrono::seconds(10));
  ASSERT_EQ(rc, 0) << slurp(record_log);
  // The drain waits drain_quiet (0.5 s) for retransmissions; before the fix it ran to drain_limit (10 s).
  EXPECT_LT(stop_s, 3.0) << slurp(record_log);

  const McapReader reader(bag);  // closed properly: footer and summary
  EXPECT_TRUE(reader.has_summary());
  std::uint64_t before = 0, after = 0;
  reader.read_messages([&](const MessageView& m) {
    // Samples received in the instant between the signal and the stop are tolerated (0.1 s: 2 at 20 Hz).
    (m.log_time > signalled + 100'000'000 ? after : before) += 1;
    return true;
  });
  EXPECT_GE(before, 15u);  // 1.5 s at 20 Hz were recorded
  EXPECT_LE(after, 1u) << "messages logged more than 0.1 s after SIGINT";
  for (const std::string& f : {bag, record_log, publish_log}) std::remove(f.c_str());
}

}  // namespace
