#pragma once
// For tests: wait for a condition, not for a fixed time. Polls `condition` every `poll` until it holds (true) or
// `timeout` passes (false), so a test is as fast as the system and fails only when the condition never comes.
// Header only.
#include <chrono>
#include <thread>

namespace gpipm::testing {

template <typename Condition>
bool wait_until(Condition condition, std::chrono::milliseconds timeout,
                std::chrono::milliseconds poll = std::chrono::milliseconds(1)) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (!condition()) {
    if (std::chrono::steady_clock::now() >= end) return condition();
    std::this_thread::sleep_for(poll);
  }
  return true;
}

}  // namespace gpipm::testing
