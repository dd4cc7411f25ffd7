#include "gpipm/clock.hpp"

#include <thread>

namespace gpipm {

void Clock::set_simulated_time(Time t) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    sim_ns_ = t.nanoseconds;
  }
  advanced_.notify_all();
}

bool Clock::sleep_until(Time t, std::chrono::nanoseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  if (!is_simulated()) {
    const auto wait = std::chrono::nanoseconds((t - now()).nanoseconds);
    if (wait > timeout) {
      std::this_thread::sleep_for(timeout);
      return false;
    }
    if (wait.count() > 0) std::this_thread::sleep_for(wait);
    return true;
  }
  std::unique_lock<std::mutex> lock(mutex_);
  return advanced_.wait_until(lock, deadline, [&] { return sim_ns_.load() >= t.nanoseconds; });
}

}  // namespace gpipm
