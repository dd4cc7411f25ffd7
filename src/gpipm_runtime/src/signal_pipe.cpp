#include "gpipm/signal_pipe.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>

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
  pipe_ = make_pipe("SignalPipe", O_NONBLOCK);
  g_write_fd = pipe_.write.get();
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;
  ::sigaction(SIGINT, &sa, nullptr);
  ::sigaction(SIGTERM, &sa, nullptr);
}

SignalPipe& SignalPipe::instance() {
  // Never destroyed: a handler may still run while the process exits, and must find its fd open.
  static SignalPipe* pipe = new SignalPipe;
  return *pipe;
}

int SignalPipe::poll() {
  unsigned char s = 0;
  return ::read(pipe_.read.get(), &s, 1) == 1 ? s : 0;
}

int SignalPipe::wait() {
  for (;;) {
    pollfd p{pipe_.read.get(), POLLIN, 0};
    if (::poll(&p, 1, -1) < 0 && errno != EINTR) return 0;
    if (const int s = poll()) return s;
  }
}

}  // namespace gpipm
