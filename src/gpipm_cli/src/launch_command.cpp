#include <iostream>

#include <gpipm_container/launch_description.hpp>
#include <gpipm_container/launcher.hpp>

#include "cli.hpp"

namespace gpipm::cli {

int launch_command(Args& args) {
  const bool print_only = args.flag("--print");
  launch::LauncherOptions options;
  options.load_timeout = std::chrono::milliseconds(static_cast<int64_t>(args.number("--load-timeout", 60) * 1000));
  options.run_for = std::chrono::milliseconds(static_cast<int64_t>(args.number("--duration", 0) * 1000));
  auto words = args.positionals();
  if (words.empty()) throw UsageError("missing launch file");
  const std::string file = words.front();
  words.erase(words.begin());
  const auto plan = launch::load_launch_file(file, launch::parse_launch_arguments(words));
  if (print_only) {
    std::cout << plan.to_string();
    return 0;
  }
  return launch::Launcher(plan, options).run();
}

}  // namespace gpipm::cli
