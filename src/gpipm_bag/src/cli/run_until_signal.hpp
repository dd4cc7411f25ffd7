#pragma once
// Runs a long job (recording, playing) that SIGINT, SIGTERM or a time limit ends early: a watcher thread
// calls `stop` on the first of them, and the job's own errors become exit code 1 with a message.
#include <poll.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <exception>
#include <functional>
#include <string>
#include <thread>

#include "gpipm/signal_pipe.hpp"

namespace gpipm::bag::cli {

// Returns 0 when `job` returns, 1 when it throws. `limit_s` <= 0: no time limit.
inline int run_until_signal(const std::string& what, const std::function<void()>& job, const std::function<void()>& stop,
                            double limit_s = 0) {
  SignalPipe& signals = SignalPipe::instance();
  std::atomic<bool> finished{false};
  std::thread watcher([&] {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(limit_s);
    while (!finished.load()) {
      pollfd p{signals.read_fd(), POLLIN, 0};
      const bool signalled = ::poll(&p, 1, 50) > 0 && signals.poll() != 0;
      if (signalled || (limit_s > 0 && std::chrono::steady_clock::now() >= deadline)) {
        stop();
        return;
      }
    }
  });
  int rc = 0;
  try {
    job();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", what.c_str(), e.what());
    rc = 1;
  }
  finished.store(true);
  watcher.join();
  return rc;
}

}  // namespace gpipm::bag::cli
