#pragma once
// A file descriptor with one owner, closed when the owner goes (no close() on every error path), and a pipe made
// of two of them. Errors name the call that failed and what it was for.
#include <string>
#include <utility>

namespace gpipm {

class UniqueFd {
 public:
  UniqueFd() = default;
  explicit UniqueFd(int fd) noexcept : fd_(fd) {}
  ~UniqueFd() { reset(); }
  UniqueFd(UniqueFd&& other) noexcept : fd_(other.release()) {}
  UniqueFd& operator=(UniqueFd&& other) noexcept {
    if (this != &other) reset(other.release());
    return *this;
  }
  UniqueFd(const UniqueFd&) = delete;
  UniqueFd& operator=(const UniqueFd&) = delete;

  int get() const noexcept { return fd_; }
  explicit operator bool() const noexcept { return fd_ >= 0; }
  // Hands the descriptor over without closing it.
  int release() noexcept { return std::exchange(fd_, -1); }
  // Closes the one held (if any) and holds `fd`.
  void reset(int fd = -1) noexcept;

 private:
  int fd_ = -1;
};

struct Pipe {
  UniqueFd read, write;
};

// pipe2(flags) (O_CLOEXEC is always added: a descriptor must not leak into the processes we start). Throws
// std::system_error "<what>: pipe2 failed: <reason>".
Pipe make_pipe(const std::string& what, int flags = 0);

// Sets O_NONBLOCK on `fd`; throws std::system_error "<what>: fcntl failed: <reason>".
void set_nonblocking(int fd, const std::string& what);

}  // namespace gpipm
