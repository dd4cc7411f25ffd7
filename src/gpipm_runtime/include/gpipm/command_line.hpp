#pragma once
// What the `gpipm <verb>` tools share when reading their arguments: a usage error (exit code 2, with the usage
// text), comma-separated lists, and numbers that must be numbers ("--rate fast" is an error naming both).
#include <unistd.h>

#include <filesystem>
#include <functional>
#include <iostream>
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

// -h or --help anywhere among a verb's arguments: the verb prints its usage and exits 0 instead of running.
inline bool wants_help(const std::vector<std::string>& args) {
  for (const auto& a : args)
    if (a == "-h" || a == "--help") return true;
  return false;
}

// One rule for every output option of every tool, applied before any work: a missing output folder (or the folder
// of an output file) is created, as mkdir -p would; one that cannot be created or written to is an error naming the
// option and the path, so that nobody waits through a computation whose result cannot be saved.
// Why `dir` cannot take output, after trying to create it; empty when it can.
inline std::string output_dir_problem(const std::filesystem::path& dir) {
  const std::filesystem::path checked = dir.empty() ? "." : dir;
  std::error_code ec;
  if (!std::filesystem::is_directory(checked, ec)) std::filesystem::create_directories(checked, ec);
  if (!std::filesystem::is_directory(checked, ec))
    return "cannot create the folder " + checked.string() + (ec ? " (" + ec.message() + ")" : std::string(" (a file is in the way)"));
  if (::access(checked.c_str(), W_OK) != 0) return "the folder " + checked.string() + " is not writable";
  return {};
}

inline void prepare_output_dir(const std::string& option, const std::filesystem::path& dir) {
  const std::string problem = output_dir_problem(dir);
  if (!problem.empty()) throw std::runtime_error(option + " " + dir.string() + ": " + problem);
}

inline void prepare_output_file(const std::string& option, const std::filesystem::path& file) {
  std::error_code ec;
  const std::string problem = std::filesystem::is_directory(file, ec) ? "is a folder, not a file name"
                                                                      : output_dir_problem(file.parent_path());
  if (!problem.empty()) throw std::runtime_error(option + " " + file.string() + ": " + problem);
}

// The main() of a `gpipm <tool> VERB ...` executable: no arguments or --help print `usage` (exit 2 / 0); `run`
// gets every argument (the verb first) and returns the exit code; a UsageError prints the message and the usage
// (exit 2), any other exception "gpipm <tool> <verb>: what" (exit 1).
inline int run_tool(int argc, char** argv, const std::string& tool, const char* usage,
                    const std::function<int(const std::vector<std::string>&)>& run) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "-h" || args[0] == "--help") {
    std::cout << usage;
    return args.empty() ? 2 : 0;
  }
  try {
    return run(args);
  } catch (const UsageError& e) {
    std::cerr << "gpipm " << tool << ": " << e.what() << "\n" << usage;
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "gpipm " << tool << " " << args[0] << ": " << e.what() << "\n";
    return 1;
  }
}

}  // namespace gpipm::command_line
