#pragma once
// What `gpipm launch` (and `--print`) checks in a plan before it starts anything: that every package, executable
// and component class is installed; that remaps and launch prefixes are well formed; and, from the components'
// declaration files (gpipm/component_parameters.hpp), that every parameter a node is given is declared with that
// type and range, and that every entry of a parameter file reaches a node of the launch that declares its keys.
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "gpipm_container/launch_description.hpp"

namespace gpipm::launch {

// what() lists every problem, one a line, each naming its file and line.
class LaunchPlanError : public std::runtime_error {
 public:
  explicit LaunchPlanError(const std::string& plan_file, std::vector<std::string> problems);
  const std::vector<std::string>& problems() const { return problems_; }

 private:
  std::vector<std::string> problems_;
};

// Launch prefixes from the command line (--prefix NAME=COMMAND), by container or node name.
using PrefixOverrides = std::map<std::string, std::vector<std::string>>;

struct PlanCheck {
  std::vector<std::string> problems;  // one line each; empty when the plan can be started
  std::vector<std::string> warnings;  // e.g. a shared parameter file's entry for a node this launch lacks
};

PlanCheck check_launch_plan(const LaunchPlan& plan, const PrefixOverrides& prefixes = {});

// Throws LaunchPlanError when check_launch_plan finds a problem; returns the warnings.
std::vector<std::string> require_valid_launch_plan(const LaunchPlan& plan, const PrefixOverrides& prefixes = {});

}  // namespace gpipm::launch
