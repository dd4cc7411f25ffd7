#pragma once
// A periodic callback on the steady clock, run by the executor of its node.
#include <chrono>
#include <functional>

#include "gpipm/waitable.hpp"

namespace gpipm {

class Timer : public Waitable {
 public:
  Timer(std::chrono::nanoseconds period, std::function<void()> callback);
  bool collect() override;
  void execute() override;
  int64_t next_deadline_ns() const override;
  void cancel() { cancelled_ = true; }
  bool is_cancelled() const { return cancelled_; }
  // Restarts the period from now.
  void reset();
  std::chrono::nanoseconds period() const { return period_; }

 private:
  std::chrono::nanoseconds period_;
  std::function<void()> callback_;
  std::atomic<int64_t> next_ns_;
  std::atomic<bool> cancelled_{false};
};

}  // namespace gpipm
