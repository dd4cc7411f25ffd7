#include "gpipm_container/child_process.hpp"

#include <fcntl.h>
#include <sys/prctl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include <gpipm/component_loader.hpp>

namespace gpipm::launch {

namespace {
constexpr size_t kTailLines = 30;
}

ChildProcess::ChildProcess(std::string name, std::vector<std::string> argv, std::vector<std::string> extra_env)
    : name_(std::move(name)) {
  if (argv.empty()) throw std::runtime_error("process '" + name_ + "': empty command");
  int pipefd[2];
  if (::pipe2(pipefd, O_CLOEXEC) != 0) throw std::runtime_error("process '" + name_ + "': pipe failed");
  // An exec failure is reported through a close-on-exec pipe, so the caller gets a real error, not a dead child.
  int errpipe[2];
  if (::pipe2(errpipe, O_CLOEXEC) != 0) {
    ::close(pipefd[0]);
    ::close(pipefd[1]);
    throw std::runtime_error("process '" + name_ + "': pipe failed");
  }
  std::vector<char*> args;
  for (auto& a : argv) args.push_back(a.data());
  args.push_back(nullptr);
  const pid_t parent = ::getpid();
  pid_ = ::fork();
  if (pid_ < 0) {
    const int err = errno;
    for (int fd : {pipefd[0], pipefd[1], errpipe[0], errpipe[1]}) ::close(fd);
    throw std::runtime_error("process '" + name_ + "': fork failed: " + std::strerror(err));
  }
  if (pid_ == 0) {
    ::setpgid(0, 0);
    // In its own process group the child would outlive a launcher that is killed (SIGKILL, a crash): have the
    // kernel send it SIGTERM then, so that it shuts down cleanly instead of running on as an orphan.
    ::prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (::getppid() != parent) ::_exit(1);  // the parent died before prctl took effect
    ::dup2(pipefd[1], STDOUT_FILENO);
    ::dup2(pipefd[1], STDERR_FILENO);
    // stdin from /dev/null: a closed fd 0 would be handed to the child's first socket.
    const int devnull = ::open("/dev/null", O_RDONLY);
    if (devnull >= 0) ::dup2(devnull, STDIN_FILENO);
    for (auto& e : extra_env) ::putenv(e.data());
    ::execvp(args[0], args.data());
    const int err = errno;
    (void)!::write(errpipe[1], &err, sizeof err);
    ::_exit(127);
  }
  ::setpgid(pid_, pid_);  // also here: no race with an early signal
  ::close(pipefd[1]);
  ::close(errpipe[1]);
  int err = 0;
  const ssize_t n = ::read(errpipe[0], &err, sizeof err);
  ::close(errpipe[0]);
  if (n == sizeof err) {
    ::close(pipefd[0]);
    ::waitpid(pid_, nullptr, 0);
    exited_ = true;
    throw std::runtime_error("process '" + name_ + "': cannot execute '" + argv[0] + "': " + std::strerror(err));
  }
  out_fd_ = pipefd[0];
  ::fcntl(out_fd_, F_SETFL, ::fcntl(out_fd_, F_GETFL) | O_NONBLOCK);
}

ChildProcess::~ChildProcess() {
  if (!exited_ && pid_ > 0) {
    ::kill(-pid_, SIGKILL);
    ::waitpid(pid_, nullptr, 0);
  }
  if (out_fd_ >= 0) ::close(out_fd_);
}

void ChildProcess::read_output(std::vector<std::string>& lines) {
  if (out_fd_ < 0) return;
  char buf[8192];
  for (;;) {
    const ssize_t n = ::read(out_fd_, buf, sizeof buf);
    if (n <= 0) {
      if (n == 0) {  // EOF: flush an unterminated last line
        if (!partial_.empty()) {
          lines.push_back(partial_);
          tail_.push_back(std::move(partial_));
          partial_.clear();
        }
        ::close(out_fd_);
        out_fd_ = -1;
      }
      break;
    }
    partial_.append(buf, static_cast<size_t>(n));
    size_t pos;
    while ((pos = partial_.find('\n')) != std::string::npos) {
      std::string line = partial_.substr(0, pos);
      partial_.erase(0, pos + 1);
      lines.push_back(line);
      tail_.push_back(std::move(line));
      if (tail_.size() > kTailLines) tail_.pop_front();
    }
  }
}

bool ChildProcess::poll_exit() {
  if (exited_) return true;
  int status = 0;
  const pid_t r = ::waitpid(pid_, &status, WNOHANG);
  if (r == pid_) {
    exited_ = true;
    status_ = status;
  }
  return exited_;
}

void ChildProcess::signal(int sig) {
  if (exited_) return;
  we_signalled_ = true;
  ::kill(-pid_, sig);
}

std::string ChildProcess::describe_exit() const {
  if (!exited_) return "still running";
  if (WIFEXITED(status_)) return "exited with status " + std::to_string(WEXITSTATUS(status_));
  if (WIFSIGNALED(status_)) {
    const int sig = WTERMSIG(status_);
    return "killed by signal " + std::to_string(sig) + " (" + strsignal(sig) + ")";
  }
  return "ended with wait status " + std::to_string(status_);
}

bool ChildProcess::exited_cleanly() const {
  if (!exited_) return false;
  if (WIFEXITED(status_)) return WEXITSTATUS(status_) == 0;
  if (WIFSIGNALED(status_)) {
    const int sig = WTERMSIG(status_);
    return we_signalled_ && (sig == SIGINT || sig == SIGTERM);
  }
  return false;
}

std::string find_executable(const std::string& package, const std::string& exec) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const std::vector<std::string> prefixes = component_search_prefixes();
  std::vector<fs::path> package_dirs;  // the package's lib/<pkg> folders, where it is installed at all
  for (const auto& prefix : prefixes) {
    for (const fs::path& p : {fs::path(prefix) / "lib" / package / exec, fs::path(prefix) / "bin" / exec}) {
      if (fs::is_regular_file(p, ec) && ::access(p.c_str(), X_OK) == 0) return p.string();
    }
    if (fs::is_directory(fs::path(prefix) / "lib" / package, ec) ||
        fs::is_directory(fs::path(prefix) / "share" / package, ec))
      package_dirs.push_back(fs::path(prefix) / "lib" / package);
  }
  if (package_dirs.empty()) {
    throw std::runtime_error("package '" + package + "' is not installed in any of the " +
                             std::to_string(prefixes.size()) +
                             " install prefixes (GPIPM_PREFIX_PATH, CMAKE_PREFIX_PATH, COLCON_PREFIX_PATH); is its "
                             "workspace built and its install/setup.bash sourced?");
  }
  std::string offered;
  for (const fs::path& dir : package_dirs)
    for (const auto& entry : fs::directory_iterator(dir, ec))
      if (entry.is_regular_file(ec) && ::access(entry.path().c_str(), X_OK) == 0)
        offered += (offered.empty() ? "" : ", ") + entry.path().filename().string();
  throw std::runtime_error("package '" + package + "' has no executable '" + exec + "' in " + package_dirs[0].string() +
                           " (it has: " + (offered.empty() ? std::string("none") : offered) + ")");
}

}  // namespace gpipm::launch
