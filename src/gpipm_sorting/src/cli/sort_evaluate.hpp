#pragma once
// `gpipm sort evaluate`: generated worlds sorted by every policy, the classifiers trained on a descriptor CSV.
#include <string>
#include <vector>

namespace gpipm::sorting {

// The verb's usage, with the defaults taken from the options themselves so that the text cannot drift.
std::string evaluate_usage();

// Runs the evaluation (arguments after `evaluate`); prints the tables, returns the exit code. Throws
// gpipm::command_line::UsageError for bad options, std::runtime_error for bad files.
int evaluate_command(const std::vector<std::string>& args);

}  // namespace gpipm::sorting
