#pragma once
// The parameters the SortingCoordinator component declares, read once at its construction; a bad value throws
// std::invalid_argument naming the parameter.
#include <gpipm/node.hpp>

#include <chrono>
#include <string>
#include <vector>

#include "gpipm_sorting/policy.hpp"
#include "gpipm_sorting/sorting_loop.hpp"

namespace gpipm::sorting {

struct CoordinatorParameters {
  using Seconds = std::chrono::duration<double>;
  std::string policy;
  PolicyOptions policy_options;
  LoopOptions loop;
  Seconds round_delay{0.5}, observation_timeout{20}, action_timeout{20}, retrigger_after{4}, start_delay{2},
      max_pause{120}, resume_grace{1.5};
  int max_retries = 3;
  bool exit_when_done = false;
  bool follow = false;                   // mode: follow (decide on every scene state) instead of drive
  std::vector<std::string> required;     // required_publishers, as given (empty: the state and result topics)
};

CoordinatorParameters declare_coordinator_parameters(gpipm::Node& node);

}  // namespace gpipm::sorting
