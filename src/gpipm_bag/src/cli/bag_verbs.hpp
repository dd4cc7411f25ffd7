#pragma once
// The `gpipm bag` verbs that bag_main dispatches to (their options are read with CLI11, gpipm/command_options.hpp).
#include <string>
#include <vector>

#include <gpipm/command_line.hpp>

namespace gpipm::bag::cli {

using gpipm::command_line::UsageError;

int run_record_command(const std::vector<std::string>& args);
int run_play_command(const std::vector<std::string>& args);

}  // namespace gpipm::bag::cli
