#include "gpipm/timer.hpp"

#include <stdexcept>

namespace gpipm {

Timer::Timer(std::chrono::nanoseconds period, std::function<void()> callback)
    : period_(period), callback_(std::move(callback)), next_ns_(steady_now_ns() + period.count()) {
  if (period.count() <= 0) throw std::invalid_argument("timer period must be positive");
}

bool Timer::collect() {
  if (cancelled_) return false;
  const int64_t now = steady_now_ns();
  int64_t next = next_ns_.load();
  if (now < next) return false;
  // Missed periods are skipped rather than replayed in a burst.
  next += period_.count();
  if (next <= now) next = now + period_.count();
  next_ns_ = next;
  return true;
}

void Timer::execute() { callback_(); }

int64_t Timer::next_deadline_ns() const { return cancelled_ ? INT64_MAX : next_ns_.load(); }

void Timer::reset() {
  cancelled_ = false;
  next_ns_ = steady_now_ns() + period_.count();
  request_wake();  // the executor may be sleeping on the old (or no) deadline
}

}  // namespace gpipm
