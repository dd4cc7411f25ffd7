#pragma once
// Shared pieces of the `gpipm` command: argument scanning and the command table.
#include <gpipm/service.hpp>

#include <chrono>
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

// "/name" for "name".
inline std::string absolute_name(const std::string& name) { return name.front() == '/' ? name : "/" + name; }

// --timeout SECONDS (or the fallback) as milliseconds.
inline std::chrono::milliseconds timeout_option(Args& args, double fallback_seconds) {
  return std::chrono::milliseconds(static_cast<int64_t>(args.number("--timeout", fallback_seconds) * 1000));
}

// One request/reply call; `who` names the answering side in the error when nobody answers.
template <class Req, class Rep>
Rep call_service(const std::string& service, Req request, std::chrono::milliseconds timeout, const std::string& who) {
  Client<Req, Rep> client(Context::default_context(), service);
  if (!client.wait_for_service(timeout))
    throw std::runtime_error(who + " does not answer (waited " + std::to_string(timeout.count()) + " ms)");
  return client.call(std::move(request), timeout);
}

int launch_command(Args& args);
int component_list(Args& args);
int component_load(Args& args);
int component_unload(Args& args);
int component_types(Args& args);
int topic_list(Args& args);
int topic_echo(Args& args);
int topic_hz(Args& args);
int node_list(Args& args);
int param_list(Args& args);
int param_get(Args& args);
int param_set(Args& args);

}  // namespace gpipm::cli
