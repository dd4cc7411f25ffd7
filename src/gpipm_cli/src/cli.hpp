#pragma once
// Shared pieces of the `gpipm` command: argument scanning and the command table.
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace gpipm::cli {

// A usage error: printed with the command's help, exit code 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Arguments after the command words. Options are taken out by name; what is left are the positionals.
class Args {
 public:
  explicit Args(std::vector<std::string> words) : words_(std::move(words)) {}
  bool flag(const std::string& name);                      // --name (removed when present)
  std::optional<std::string> option(const std::string& name, const std::string& short_name = "");
  std::vector<std::string> options(const std::string& name, const std::string& short_name = "");
  double number(const std::string& name, double fallback);
  // Positionals in order; throws UsageError when an unknown --option is left.
  std::vector<std::string> positionals() const;

 private:
  std::vector<std::string> words_;
};

struct Command {
  std::string name;      // "topic echo"
  std::string summary;
  std::string usage;     // full help text
  std::function<int(Args&)> run;
};

const std::vector<Command>& commands();

int launch_command(Args& args);
int component_list(Args& args);
int component_load(Args& args);
int component_unload(Args& args);
int component_types(Args& args);
int topic_list(Args& args);
int topic_echo(Args& args);
int topic_hz(Args& args);
int param_list(Args& args);
int param_get(Args& args);

}  // namespace gpipm::cli
