#include "gpipm_container/child_process.hpp"

#include <fcntl.h>
#include <sys/prctl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <system_error>

#include <gpipm/component_loader.hpp>

namespace gpipm::launch {

namespace {
constexpr size_t kTailLines = 30;

// This process's environment with `extra` added, an entry of the same name replaced: made before fork(), since
// after it a threaded process may only make async-signal-safe calls (putenv may allocate, and deadlock).
std::vector<std::string> child_environment(const std::vector<std::string>& extra) {
  std::vector<std::string> env;
  for (char** e = environ; *e != nullptr; ++e) env.emplace_back(*e);
  for (const std::string& x : extra) {
    const std::string key = x.substr(0, x.find('=') + 1);
    const auto same = std::find_if(env.begin(), env.end(), [&](const std::string& e) { return e.rfind(key, 0) == 0; });
    if (same != env.end()) *same = x;
    else env.push_back(x);
  }
  return env;
}

std::vector<char*> pointers(std::vector<std::string>& strings) {
  std::vector<char*> out;
  for (auto& s : strings) out.push_back(s.data());
  out.push_back(nullptr);
  return out;
}

// In the forked child: async-signal-safe calls only. An exec failure goes back through `err_fd` (close-on-exec).
[[noreturn]] void exec_child(pid_t parent, int out_fd, int err_fd, char* const* argv, char* const* envp) {
  ::setpgid(0, 0);
  // In its own process group the child would outlive a launcher that is killed (SIGKILL, a crash): have the
  // kernel send it SIGTERM then, so that it shuts down cleanly instead of running on as an orphan.
  ::prctl(PR_SET_PDEATHSIG, SIGTERM);
  if (::getppid() != parent) ::_exit(1);  // the parent died before prctl took effect
  ::dup2(out_fd, STDOUT_FILENO);
  ::dup2(out_fd, STDERR_FILENO);
  // stdin from /dev/null: a closed fd 0 would be handed to the child's first socket.
  const int devnull = ::open("/dev/null", O_RDONLY);
  if (devnull > STDIN_FILENO) {
    ::dup2(devnull, STDIN_FILENO);
    ::close(devnull);  // else the program would inherit it
  }
  ::execvpe(argv[0], argv, envp);
  const int err = errno;
  (void)!::write(err_fd, &err, sizeof err);
  ::_exit(127);
}

}  // namespace

ChildProcess::ChildProcess(std::string name, std::vector<std::string> argv, std::vector<std::string> extra_env)
    : name_(std::move(name)) {
  if (argv.empty()) throw std::runtime_error("process '" + name_ + "': empty command");
  const std::string what = "process '" + name_ + "'";
  Pipe out = make_pipe(what);
  // An exec failure is reported through a close-on-exec pipe, so the caller gets a real error, not a dead child.
  Pipe exec_error = make_pipe(what);
  std::vector<std::string> env = child_environment(extra_env);
  const std::vector<char*> args = pointers(argv), envp = pointers(env);
  const pid_t parent = ::getpid();
  pid_ = ::fork();
  if (pid_ < 0) throw std::system_error(errno, std::generic_category(), what + ": fork failed");
  if (pid_ == 0) exec_child(parent, out.write.get(), exec_error.write.get(), args.data(), envp.data());
  ::setpgid(pid_, pid_);  // also here: no race with an early signal
  out.write.reset();
  exec_error.write.reset();
  int err = 0;
  const ssize_t n = ::read(exec_error.read.get(), &err, sizeof err);
  if (n == sizeof err) {
    ::waitpid(pid_, nullptr, 0);
    exited_ = true;
    throw std::runtime_error(what + ": cannot execute '" + argv[0] + "': " + std::strerror(err));
  }
  out_ = std::move(out.read);
  set_nonblocking(out_.get(), what);
}

ChildProcess::~ChildProcess() {
  if (!exited_ && pid_ > 0) {
    ::kill(-pid_, SIGKILL);
    ::waitpid(pid_, nullptr, 0);
  }
}

void ChildProcess::read_output(std::vector<std::string>& lines) {
  if (!out_) return;
  char buf[8192];
  for (;;) {
    const ssize_t n = ::read(out_.get(), buf, sizeof buf);
    if (n <= 0) {
      if (n == 0) {  // EOF: flush an unterminated last line
        if (!partial_.empty()) {
          lines.push_back(partial_);
          tail_.push_back(std::move(partial_));
          partial_.clear();
        }
        out_.reset();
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
