#include "process_helpers.hpp"

#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>

#include <regex>
#include <thread>

#include "gpipm/testing/wait_until.hpp"

namespace gpipm::system_tests {

Background::Background(const std::vector<std::string>& argv, const std::string& name)
    : child_(std::make_unique<launch::ChildProcess>(name, argv)) {}

void Background::pump() {
  std::vector<std::string> lines;
  child_->read_output(lines);
  for (auto& l : lines) output_ += l + "\n";
}

bool Background::wait_for_output(const std::function<bool(const std::string&)>& predicate,
                                 std::chrono::milliseconds timeout) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    pump();
    if (predicate(output_)) return true;
    if (child_->poll_exit()) {
      pump();
      return predicate(output_);
    }
    if (std::chrono::steady_clock::now() > end) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

int Background::stop(int sig, std::chrono::milliseconds timeout, double* seconds) {
  const auto start = std::chrono::steady_clock::now();
  if (!child_->poll_exit()) ::kill(child_->pid(), sig);  // the process itself, as a terminal's Ctrl-C would
  while (!child_->poll_exit()) {
    pump();
    if (std::chrono::steady_clock::now() - start > timeout) {
      child_->signal(SIGKILL);
      while (!child_->poll_exit()) std::this_thread::sleep_for(std::chrono::milliseconds(5));
      pump();
      if (seconds) *seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      return -1;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  pump();
  if (seconds) *seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const int st = child_->exit_status();
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

bool Background::running() { return !child_->poll_exit(); }

const std::string& Background::output() {
  pump();
  return output_;
}

// The runtime's polling wait (gpipm/testing/wait_until.hpp), with a failure message naming what did not happen.
::testing::AssertionResult wait_until(const std::function<bool()>& predicate, std::chrono::milliseconds timeout,
                                      const std::string& what) {
  if (gpipm::testing::wait_until(predicate, timeout, std::chrono::milliseconds(20)))
    return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "timed out after " << timeout.count() << " ms waiting for " << what;
}

std::uint64_t recorded_messages(const std::string& output) {
  static const std::regex progress(R"(\[record\] [0-9.]+ s +[0-9]+ topics +([0-9]+) messages)");
  std::uint64_t messages = 0;
  for (std::sregex_iterator it(output.begin(), output.end(), progress), end; it != end; ++it)
    messages = std::stoull((*it)[1]);
  return messages;
}

CommandResult run_command(const std::vector<std::string>& argv, std::chrono::milliseconds timeout) {
  CommandResult r;
  const auto start = std::chrono::steady_clock::now();
  Background b(argv, "cmd");
  const bool exited = b.wait_for_output([&](const std::string&) { return !b.running(); }, timeout);
  r.timed_out = !exited;
  r.exit_code = b.stop(SIGKILL, std::chrono::milliseconds(2000));
  r.output = b.output();
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

std::unique_ptr<Background> start_container(const std::string& node_name) {
  auto container = std::make_unique<Background>(
      std::vector<std::string>{launch::find_executable("gpipm_container", "component_container"), "--ros-args", "-r",
                               "__node:=" + node_name},
      node_name);
  if (!container->wait_for_text("ready", std::chrono::seconds(20))) {
    ADD_FAILURE() << node_name << " did not become ready:\n" << container->output();
    container->stop(SIGKILL, std::chrono::seconds(5));
    return nullptr;
  }
  return container;
}

std::map<std::string, pid_t> started_processes(const std::string& launch_output) {
  static const std::regex started(R"((re)?started (container|node) '([^']+)' \(pid ([0-9]+)\))");
  std::map<std::string, pid_t> pids;
  for (std::sregex_iterator it(launch_output.begin(), launch_output.end(), started), end; it != end; ++it)
    pids[(*it)[3]] = static_cast<pid_t>(std::stol((*it)[4]));
  return pids;
}

std::string data_file(const std::string& name) { return std::string(GPIPM_SYSTEM_TEST_DATA) + "/" + name; }
std::string workspace_file(const std::string& name) { return std::string(GPIPM_WORKSPACE) + "/" + name; }

std::vector<std::string> launch_in_workspace(const std::vector<std::string>& args) {
  std::string cmd = "cd '" + workspace_file("") + "' && exec '" + gpipm_exe() + "' launch";
  for (const auto& a : args) cmd += " '" + a + "'";
  return {"/bin/sh", "-c", cmd};
}

}  // namespace gpipm::system_tests
