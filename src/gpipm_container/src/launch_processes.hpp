#pragma once
// The processes of a plan as the launcher starts them: each command line with its host's prefix and launch-prefix,
// and its environment; all made (every placement, prefix and enclave checked) before the first process starts.
#include <string>
#include <vector>

#include "gpipm_container/launcher.hpp"

namespace gpipm::launch {

struct PlannedProcess {
  std::string kind, name, host;
  std::vector<std::string> argv, env;
  bool required = false;
  RespawnPolicy respawn;
  const ContainerSpec* container = nullptr;  // its components are loaded again after a respawn
};

// The plan's set_env settings, into the launcher's own environment. Throws naming the setting's source.
void apply_environment(const LaunchPlan& plan);

// Containers first, then nodes. Throws std::runtime_error naming what cannot be started.
std::vector<PlannedProcess> plan_processes(const LaunchPlan& plan, const LauncherOptions& options);

// DDS Security: when a keystore is set, every process runs as the enclave of its name and the launcher (which loads
// the components) as 'launcher'; a missing enclave is reported for all at once. Returns a line for the user, or
// "" when security is off.
std::string prepare_security(std::vector<PlannedProcess>& processes);

}  // namespace gpipm::launch
