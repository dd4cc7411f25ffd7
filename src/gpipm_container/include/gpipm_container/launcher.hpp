#pragma once
// Runs a LaunchPlan: starts each container and node as its own process, loads the composable nodes into their
// containers over request/reply (with a timeout), relays every process's output prefixed with its name,
// forwards SIGINT/SIGTERM and waits for a clean exit, and reports a process that dies (name, exit status, last
// lines). The exit code is 0 after a clean shutdown, non-zero when a required process failed or a load failed.
// The plan's set_env settings go into the launcher's own environment first; every process inherits them.
#include <chrono>
#include <map>
#include <ostream>
#include <string>

#include "gpipm_container/host_placement.hpp"
#include "gpipm_container/launch_description.hpp"

namespace gpipm::launch {

struct LauncherOptions {
  std::chrono::milliseconds container_timeout{15000};  // a container's services must appear within this
  std::chrono::milliseconds load_timeout{60000};       // one component's construction
  std::chrono::milliseconds shutdown_timeout{4000};    // after SIGINT, before SIGTERM, then SIGKILL
  std::chrono::milliseconds run_for{0};                // > 0: shut down cleanly after this long
  HostPlacement hosts;                                 // where entries with a `host:` run
  // NAME -> command a process runs under, in place of its launch-prefix (`gpipm launch --prefix NAME=COMMAND`).
  std::map<std::string, std::vector<std::string>> prefixes;
};

class Launcher {
 public:
  Launcher(LaunchPlan plan, LauncherOptions options = {});
  // Blocks until everything has exited; returns the process exit code.
  int run();

 private:
  LaunchPlan plan_;
  LauncherOptions options_;
};

}  // namespace gpipm::launch
