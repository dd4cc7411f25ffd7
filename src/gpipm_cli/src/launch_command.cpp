#include <cstdlib>
#include <iostream>
#include <stdexcept>

#include <gpipm_container/launch_description.hpp>
#include <gpipm_container/launch_plan_check.hpp>
#include <gpipm_container/launcher.hpp>

#include "cli.hpp"

namespace gpipm::cli {

int launch_command(Args& args) {
  const bool print_only = args.flag("--print");
  launch::LauncherOptions options;
  options.load_timeout = std::chrono::milliseconds(static_cast<int64_t>(args.number("--load-timeout", 60) * 1000));
  options.run_for = std::chrono::milliseconds(static_cast<int64_t>(args.number("--duration", 0) * 1000));
  try {
    if (const char* hosts = std::getenv("GPIPM_HOSTS"); hosts != nullptr) options.hosts.map_all(hosts);
    for (const std::string& h : args.options("--host")) options.hosts.map(h);
    for (const std::string& p : args.options("--prefix")) {
      const auto eq = p.find('=');
      if (eq == 0 || eq == std::string::npos)
        throw std::invalid_argument("--prefix takes NAME=COMMAND (a container or node of the launch file), not '" + p + "'");
      options.prefixes[p.substr(0, eq)] = launch::split_words(p.substr(eq + 1));
    }
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  auto words = args.positionals();
  if (words.empty()) throw UsageError("missing launch file");
  const std::string file = words.front();
  words.erase(words.begin());
  const auto plan = launch::load_launch_file(file, launch::parse_launch_arguments(words));
  // Everything that can be known without starting a process, for --print as for a real start.
  for (const std::string& warning : launch::require_valid_launch_plan(plan, options.prefixes))
    std::cerr << "gpipm launch: warning: " << warning << "\n";
  if (print_only) {
    std::cout << plan.to_string();
    return 0;
  }
  return launch::Launcher(plan, options).run();
}

}  // namespace gpipm::cli
