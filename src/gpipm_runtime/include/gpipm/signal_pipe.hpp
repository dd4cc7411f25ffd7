#pragma once
// SIGINT and SIGTERM turned into bytes on a pipe: the signal handler only writes one byte (async-signal-safe),
// and ordinary code reads them (poll the fd, or a thread blocking on it). One per process.
#include "gpipm/unique_fd.hpp"

namespace gpipm {

class SignalPipe {
 public:
  // Installs the handlers on first call; later calls return the same pipe.
  static SignalPipe& instance();
  int read_fd() const { return pipe_.read.get(); }
  // Blocks until a signal arrives; returns its number.
  int wait();
  // Returns a pending signal number, or 0 when none (never blocks).
  int poll();

 private:
  SignalPipe();
  Pipe pipe_;
};

}  // namespace gpipm
