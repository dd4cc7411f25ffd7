#include "gpipm/signal_pipe.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <stdexcept>

namespace gpipm {

namespace {
int g_write_fd = -1;

void on_signal(int sig) {
  const unsigned char s = static_cast<unsigned char>(sig);
  const int saved = errno;
  (void)!::write(g_write_fd, &s, 1);
  errno = saved;
}
}  // namespace

SignalPipe::SignalPipe() {
  if (::pipe2(fds_, O_CLOEXEC | O_NONBLOCK) != 0) throw std::runtime_error("SignalPipe: pipe2 failed");
  g_write_fd = fds_[1];
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;
  ::sigaction(SIGINT, &sa, nullptr);
  ::sigaction(SIGTERM, &sa, nullptr);
}

SignalPipe& SignalPipe::instance() {
  static SignalPipe pipe;
  return pipe;
}

int SignalPipe::poll() {
  unsigned char s = 0;
  return ::read(fds_[0], &s, 1) == 1 ? s : 0;
}

int SignalPipe::wait() {
  for (;;) {
    pollfd p{fds_[0], POLLIN, 0};
    if (::poll(&p, 1, -1) < 0 && errno != EINTR) return 0;
    if (const int s = poll()) return s;
  }
}

}  // namespace gpipm
