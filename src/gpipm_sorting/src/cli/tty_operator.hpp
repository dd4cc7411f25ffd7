#pragma once
// `gpipm sort --operator tty`: a person at the terminal is the sorting executor. See tty_operator_usage().
#include <string>
#include <vector>

namespace gpipm::sorting {

// The usage text of `gpipm sort --operator tty`.
const char* tty_operator_usage();

// `args` are the arguments after `--operator tty`. Returns the exit code: 0 after EOF on stdin, `q` or
// SIGINT/SIGTERM. Throws gpipm::command_line::UsageError for bad options, std::exception for DDS failures.
int run_tty_operator(const std::vector<std::string>& args);

}  // namespace gpipm::sorting
