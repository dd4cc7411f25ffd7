#pragma once
// What the `gpipm <verb>` tools share when reading their arguments: a usage error (exit code 2, with the usage
// text), comma-separated lists, and numbers that must be numbers ("--rate fast" is an error naming both).
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace gpipm::command_line {

class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

inline std::vector<std::string> split_list(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  for (std::string item; std::getline(in, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

// The whole of `value` as a number; UsageError naming `option` otherwise.
inline double number(const std::string& option, const std::string& value) {
  try {
    std::size_t used = 0;
    const double d = std::stod(value, &used);
    if (used == value.size()) return d;
  } catch (const std::exception&) {
  }
  throw UsageError(option + " expects a number, got '" + value + "'");
}

}  // namespace gpipm::command_line
