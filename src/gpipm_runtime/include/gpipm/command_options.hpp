#pragma once
// CLI11 reads the options of the `gpipm <verb>` tools into their variables. Each tool keeps its usage text as its
// --help (the tool's app drops CLI11's help flag, set_help_flag()); a missing or bad value, or an unknown option, becomes a UsageError
// naming the option. Header only: a tool that includes it links CLI11::CLI11 (find_package(CLI11 CONFIG)).
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <string>
#include <vector>

#include "gpipm/command_line.hpp"

namespace gpipm::command_line {

// A whole number of at least `least`: CLI11's own checks take "-1" for an unsigned and print a 300-digit range.
inline CLI::Validator whole_number(long long least) {
  return CLI::Validator(
      [least](std::string& v) -> std::string {
        char* end = nullptr;
        errno = 0;
        const long long n = std::strtoll(v.c_str(), &end, 10);
        if (v.empty() || *end != '\0' || errno == ERANGE || n < least)
          return "expects a whole number of at least " + std::to_string(least) + ", got '" + v + "'";
        return {};
      },
      "INT>=" + std::to_string(least));
}

// A number of at least `least` (CLI::NonNegativeNumber prints the range up to DBL_MAX in 300 digits).
inline CLI::Validator number_at_least(double least) {
  return CLI::Validator(
      [least](std::string& v) -> std::string {
        char* end = nullptr;
        const double x = std::strtod(v.c_str(), &end);
        if (v.empty() || *end != '\0' || !(x >= least))
          return "expects a number of at least " + std::to_string(static_cast<long long>(least)) + ", got '" + v + "'";
        return {};
      },
      "NUMBER>=" + std::to_string(static_cast<long long>(least)));
}

// Parses `args` (the tool's arguments without its name) into the app's variables.
inline void parse_options(CLI::App& app, std::vector<std::string> args) {
  std::reverse(args.begin(), args.end());  // CLI11 takes them last first
  try {
    app.parse(args);
  } catch (const CLI::ParseError& e) {
    throw UsageError(e.what());
  }
}

inline void parse_options(CLI::App& app, int argc, char** argv) {
  parse_options(app, std::vector<std::string>(argv + 1, argv + argc));
}

}  // namespace gpipm::command_line
