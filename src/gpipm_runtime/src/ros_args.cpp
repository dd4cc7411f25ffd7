#include "gpipm/ros_args.hpp"

#include <algorithm>
#include <cctype>
#include <stdexcept>

namespace gpipm {

namespace {

bool is_name_token(const std::string& token) {
  if (token.empty() || std::isdigit(static_cast<unsigned char>(token[0]))) return false;
  return std::all_of(token.begin(), token.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
  });
}

bool is_absolute_namespace(const std::string& ns) {
  if (ns.empty() || ns[0] != '/') return false;
  if (ns == "/") return true;
  if (ns.back() == '/') return false;
  std::size_t begin = 1;
  while (begin <= ns.size()) {
    const std::size_t end = std::min(ns.find('/', begin), ns.size());
    if (!is_name_token(ns.substr(begin, end - begin))) return false;
    begin = end + 1;
  }
  return true;
}

bool is_parameter_name(const std::string& name) {
  if (name.empty() || name.front() == '.' || name.back() == '.') return false;
  for (std::size_t i = 0; i < name.size(); ++i) {
    const char c = name[i];
    if (c == '.') {
      if (name[i + 1] == '.') return false;
    } else if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) {
      return false;
    }
  }
  return true;
}

std::string quoted(const std::string& s) { return "'" + s + "'"; }

// Splits "from:=to"; throws naming the flag and the argument.
std::pair<std::string, std::string> split_assignment(const std::string& flag,
                                                     const std::string& argument,
                                                     const char* expected) {
  const std::size_t pos = argument.find(":=");
  if (pos == std::string::npos || pos == 0) {
    throw std::invalid_argument("--ros-args: " + flag + " " + quoted(argument) + ": expected " +
                                expected);
  }
  return {argument.substr(0, pos), argument.substr(pos + 2)};
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

std::string checked_log_level(const std::string& argument) {
  const std::string level = lower(argument);
  static const char* const kLevels[] = {"debug", "info", "warn", "error", "fatal"};
  if (std::find(std::begin(kLevels), std::end(kLevels), level) == std::end(kLevels)) {
    throw std::invalid_argument("--ros-args: --log-level " + quoted(argument) +
                                ": unknown level (expected debug, info, warn, error or fatal)");
  }
  return level;
}

void apply_remap(const std::string& flag, const std::string& argument, NodeArguments& result) {
  auto [from, to] = split_assignment(flag, argument, "from:=to");
  if (to.empty()) {
    throw std::invalid_argument("--ros-args: " + flag + " " + quoted(argument) +
                                ": empty replacement after ':='");
  }
  if (from == "__node" || from == "__name") {
    if (!is_name_token(to)) {
      throw std::invalid_argument("--ros-args: " + flag + " " + quoted(argument) + ": " +
                                  quoted(to) +
                                  " is not a valid node name (letters, digits and '_', not "
                                  "starting with a digit)");
    }
    result.node_name = to;
  } else if (from == "__ns") {
    if (!is_absolute_namespace(to)) {
      throw std::invalid_argument("--ros-args: " + flag + " " + quoted(argument) + ": " +
                                  quoted(to) + " is not a valid absolute namespace (e.g. /robot)");
    }
    result.node_namespace = to;
  } else {
    result.remaps.push_back(argument);
  }
}

void apply_param(const std::string& flag, const std::string& argument, NodeArguments& result) {
  auto [name, text] = split_assignment(flag, argument, "name:=value");
  if (!is_parameter_name(name)) {
    throw std::invalid_argument("--ros-args: " + flag + " " + quoted(argument) + ": " +
                                quoted(name) + " is not a valid parameter name");
  }
  try {
    result.parameters.push_back({name, parse_parameter_value(text), "command line", false});
  } catch (const ParameterError& e) {
    throw std::invalid_argument("--ros-args: " + flag + " " + quoted(argument) + ": " + e.what());
  }
}

}  // namespace

NodeArguments parse_ros_args(const std::vector<std::string>& arguments) {
  NodeArguments result;
  bool in_ros_args = false;
  for (std::size_t i = 0; i < arguments.size(); ++i) {
    const std::string& arg = arguments[i];
    if (!in_ros_args) {
      if (arg == "--ros-args") {
        in_ros_args = true;
      } else {
        result.unparsed.push_back(arg);
      }
      continue;
    }
    if (arg == "--") {
      in_ros_args = false;
      continue;
    }
    if (arg == "--ros-args") continue;
    const bool takes_value = arg == "-r" || arg == "--remap" || arg == "-p" || arg == "--param" ||
                             arg == "--params-file" || arg == "--log-level";
    if (!takes_value) {
      throw std::invalid_argument(
          "--ros-args: unknown argument " + quoted(arg) +
          " (expected -r/--remap, -p/--param, --params-file, --log-level, or -- to end)");
    }
    if (i + 1 >= arguments.size()) {
      throw std::invalid_argument("--ros-args: " + arg + " needs a value after it");
    }
    const std::string& value = arguments[++i];
    if (arg == "-r" || arg == "--remap") {
      apply_remap(arg, value, result);
    } else if (arg == "-p" || arg == "--param") {
      apply_param(arg, value, result);
    } else if (arg == "--params-file") {
      if (value.empty())
        throw std::invalid_argument("--ros-args: --params-file with an empty path");
      result.parameter_files.push_back(value);
    } else {
      const std::size_t pos = value.find(":=");
      if (pos == std::string::npos) {
        result.log_level = checked_log_level(value);
      } else {
        if (pos == 0) {
          throw std::invalid_argument("--ros-args: --log-level " + quoted(value) +
                                      ": empty logger name before ':='");
        }
        result.log_level = value.substr(0, pos + 2) + checked_log_level(value.substr(pos + 2));
      }
    }
  }
  return result;
}

NodeArguments parse_ros_args(int argc, const char* const* argv) {
  if (argc < 0 || (argc > 0 && argv == nullptr)) {
    throw std::invalid_argument("parse_ros_args: invalid argc/argv");
  }
  std::vector<std::string> arguments;
  arguments.reserve(static_cast<std::size_t>(argc));
  for (int i = 0; i < argc; ++i) {
    if (argv[i] == nullptr) {
      throw std::invalid_argument("parse_ros_args: argv[" + std::to_string(i) + "] is null");
    }
    arguments.emplace_back(argv[i]);
  }
  return parse_ros_args(arguments);
}

}  // namespace gpipm
