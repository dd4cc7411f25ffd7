#pragma once
// The small argument reader the `gpipm bag` verbs share.
#include <string>
#include <vector>

#include <gpipm/command_line.hpp>

namespace gpipm::bag::cli {

using gpipm::command_line::UsageError;

class CommandArgs {
 public:
  explicit CommandArgs(std::vector<std::string> args) : args_(std::move(args)) {}
  bool done() const { return i_ >= args_.size(); }
  const std::string& next() { return args_[i_++]; }
  // The value after option `option`.
  std::string value(const std::string& option) {
    if (done()) throw UsageError("option " + option + " needs a value");
    return next();
  }
  double number(const std::string& option) { return gpipm::command_line::number(option, value(option)); }

 private:
  std::vector<std::string> args_;
  std::size_t i_ = 0;
};

int run_record_command(const std::vector<std::string>& args);
int run_play_command(const std::vector<std::string>& args);

}  // namespace gpipm::bag::cli
