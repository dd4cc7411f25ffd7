#pragma once
// Running real processes from system tests, with their output collected and a hard time limit.
#include <gpipm_container/child_process.hpp>
#include <gtest/gtest.h>

#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace gpipm::system_tests {

struct CommandResult {
  int exit_code = -1;         // -1: killed by a signal or timed out
  bool timed_out = false;
  std::string output;         // stdout and stderr, merged
  double seconds = 0;
};

// Runs to completion (killed after `timeout`).
CommandResult run_command(const std::vector<std::string>& argv, std::chrono::milliseconds timeout);

// Polls `predicate` every 20 ms until it holds; past `timeout` a failure naming `what` did not happen.
::testing::AssertionResult wait_until(const std::function<bool()>& predicate, std::chrono::milliseconds timeout,
                                      const std::string& what);

// The message count of the last progress line of `gpipm bag record` in `output` (0 before the first).
std::uint64_t recorded_messages(const std::string& output);

// A process running in the background while the test talks to it.
class Background {
 public:
  explicit Background(const std::vector<std::string>& argv, const std::string& name = "bg");
  // Reads output until `predicate(all_output)` holds or the timeout passes.
  bool wait_for_output(const std::function<bool(const std::string&)>& predicate, std::chrono::milliseconds timeout);
  bool wait_for_text(const std::string& text, std::chrono::milliseconds timeout) {
    return wait_for_output([&](const std::string& o) { return o.find(text) != std::string::npos; }, timeout);
  }
  // Sends `sig`, waits for exit; returns the exit code (-1 for a signal death or a timeout).
  int stop(int sig, std::chrono::milliseconds timeout, double* seconds = nullptr);
  bool running();
  const std::string& output();
  pid_t pid() const { return child_->pid(); }

 private:
  void pump();
  std::unique_ptr<launch::ChildProcess> child_;
  std::string output_;
};

// A component_container process whose node is `/<node_name>`, once it has said it is ready (empty if it did not
// within 20 s; the test then fails with its output).
std::unique_ptr<Background> start_container(const std::string& node_name);

// The installed `gpipm` command.
inline std::string gpipm_exe() { return launch::find_executable("gpipm_cli", "gpipm"); }
inline bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

// Each process the launcher reported starting ("started container 'NAME' (pid N)"), by name; the last start wins.
std::map<std::string, pid_t> started_processes(const std::string& launch_output);

std::string data_file(const std::string& name);  // test/data/<name>
// `gpipm launch ARGS...` run from the workspace root, where the launch files' config/ paths are (sh -c).
std::vector<std::string> launch_in_workspace(const std::vector<std::string>& args);
std::string workspace_file(const std::string& name);

}  // namespace gpipm::system_tests
