#pragma once
// The time a node sees: the system clock, or simulated time that follows the /clock topic (replay at any
// speed). A node uses simulated time when its parameter use_sim_time is true.
#include <atomic>
#include <condition_variable>
#include <mutex>

#include "gpipm/time.hpp"

namespace gpipm {

class Clock {
 public:
  enum class Source { System, Simulated };
  explicit Clock(Source source = Source::System) : source_(source) {}

  Source source() const { return source_; }
  bool is_simulated() const { return source_ == Source::Simulated; }
  // System: now. Simulated: the last /clock value (zero until the first one arrives).
  Time now() const { return is_simulated() ? Time{sim_ns_.load()} : system_now(); }
  // Simulated time only moves forward through this (the /clock subscription).
  void set_simulated_time(Time t);
  // Blocks until now() >= t, or `timeout` of real time passes; false on timeout.
  bool sleep_until(Time t, std::chrono::nanoseconds timeout);

 private:
  Source source_;
  std::atomic<int64_t> sim_ns_{0};
  std::mutex mutex_;
  std::condition_variable advanced_;
};

}  // namespace gpipm
