#include "gpipm_container/launch_description.hpp"

#include <cctype>
#include <filesystem>
#include <stdexcept>

#include "launch_loader.hpp"

namespace gpipm::launch {

namespace fs = std::filesystem;
using parsing::GivenArg;
using parsing::is_name_token;
using parsing::Loader;
using parsing::Site;

LaunchError::LaunchError(const std::string& path, int line, int column, const std::string& message)
    : std::runtime_error(path + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " +
                         message),
      path_(path),
      line_(line),
      column_(column),
      message_(message) {}

std::string fully_qualified_name(const std::string& ns, const std::string& name) {
  if (ns.empty() || ns == "/") return "/" + name;
  return ns + "/" + name;
}

std::vector<std::string> split_words(const std::string& text) {
  std::vector<std::string> result;
  std::string current;
  bool in_word = false;
  char quote = 0;
  for (char c : text) {
    if (quote != 0) {
      if (c == quote) {
        quote = 0;
      } else {
        current += c;
      }
    } else if (c == '\'' || c == '"') {
      quote = c;
      in_word = true;
    } else if (std::isspace(static_cast<unsigned char>(c))) {
      if (in_word) result.push_back(current);
      current.clear();
      in_word = false;
    } else {
      current += c;
      in_word = true;
    }
  }
  if (quote != 0) throw std::invalid_argument("has an unterminated " + std::string(1, quote) + " quote: " + text);
  if (in_word) result.push_back(current);
  return result;
}

LaunchPlan load_launch_file(const std::string& path,
                            const std::map<std::string, std::string>& cli_args,
                            const PathResolver& resolver) {
  Loader loader(resolver);
  loader.plan.file = path;
  std::map<std::string, GivenArg> given;
  for (const auto& [name, value] : cli_args) {
    given.emplace(name, GivenArg{value, Site{path, 1, 1}, "on the command line"});
  }
  std::error_code error;
  const std::string absolute = fs::absolute(path, error).lexically_normal().string();
  loader.load(path, absolute, given, true);
  return std::move(loader.plan);
}

std::map<std::string, std::string> parse_launch_arguments(
    const std::vector<std::string>& arguments) {
  std::map<std::string, std::string> result;
  for (const std::string& argument : arguments) {
    const std::size_t pos = argument.find(":=");
    if (pos == std::string::npos) {
      throw std::invalid_argument("launch argument '" + argument + "': expected name:=value");
    }
    const std::string name = argument.substr(0, pos);
    if (!is_name_token(name)) {
      throw std::invalid_argument("launch argument '" + argument + "': '" + name +
                                  "' is not a valid arg name (letters, digits and '_')");
    }
    if (!result.emplace(name, argument.substr(pos + 2)).second) {
      throw std::invalid_argument("launch argument '" + name + "' is given twice");
    }
  }
  return result;
}

}  // namespace gpipm::launch
