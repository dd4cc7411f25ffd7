#pragma once
// The small argument reader the `gpipm bag` verbs share.
#include <stdexcept>
#include <string>
#include <vector>

namespace gpipm::bag::cli {

class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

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
  double number(const std::string& option) {
    const std::string v = value(option);
    try {
      std::size_t used = 0;
      const double d = std::stod(v, &used);
      if (used == v.size()) return d;
    } catch (const std::exception&) {
    }
    throw UsageError("option " + option + " expects a number, got '" + v + "'");
  }

 private:
  std::vector<std::string> args_;
  std::size_t i_ = 0;
};

int run_record_command(const std::vector<std::string>& args);
int run_play_command(const std::vector<std::string>& args);

}  // namespace gpipm::bag::cli
