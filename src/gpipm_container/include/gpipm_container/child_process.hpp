#pragma once
// A child process started by the launcher: its own process group (so signals reach it only through us), stdout
// and stderr merged into one pipe that we read line by line, and the last lines kept for the report if it dies.
// If the process that started it dies without ending it (SIGKILL, a crash), the kernel sends it SIGTERM.
#include <sys/types.h>

#include <deque>
#include <optional>
#include <string>
#include <vector>

#include <gpipm/unique_fd.hpp>

namespace gpipm::launch {

class ChildProcess {
 public:
  // `extra_env` ("NAME=value") is added to (or replaces in) this process's environment for the child. Throws
  // std::runtime_error naming the process, and the executable or the call that failed, when it cannot be started.
  ChildProcess(std::string name, std::vector<std::string> argv, std::vector<std::string> extra_env = {});
  ~ChildProcess();  // kills a still-running child (SIGKILL to its group) and reaps it
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  const std::string& name() const { return name_; }
  pid_t pid() const { return pid_; }
  int output_fd() const { return out_.get(); }
  // Reads what is available; complete lines are appended to `lines` (and kept in the tail).
  void read_output(std::vector<std::string>& lines);
  // Non-blocking; true once the child has exited (status available).
  bool poll_exit();
  bool running() const { return !exited_; }
  void signal(int sig);
  // "exited with status 3", "killed by signal 11 (Segmentation fault)"
  std::string describe_exit() const;
  bool exited_cleanly() const;  // status 0, or ended by the SIGINT/SIGTERM we sent it
  int exit_status() const { return status_; }
  const std::deque<std::string>& tail() const { return tail_; }

 private:
  std::string name_;
  pid_t pid_ = -1;
  UniqueFd out_;  // the read end of the child's stdout and stderr
  bool exited_ = false;
  int status_ = 0;
  std::string partial_;
  std::deque<std::string> tail_;
  bool we_signalled_ = false;
};

// Finds an executable of a package: <prefix>/lib/<pkg>/<exec>, then <prefix>/bin/<exec>, over the component
// search prefixes. Throws std::runtime_error listing where it looked.
std::string find_executable(const std::string& package, const std::string& exec);

}  // namespace gpipm::launch
