#pragma once
// For the packages' command-line tests: a `gpipm <verb>` executable run as a real process through the shell, its
// exit code and everything it printed; and a fresh temporary folder per test.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <string>

namespace gpipm::testing {

struct CommandRun {
  int code = -1;       // -1: it could not start or died of a signal
  std::string output;  // stdout and stderr
};

inline CommandRun run_command_line(const std::string& command) {
  CommandRun r;
  std::FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
  if (pipe == nullptr) return r;
  char buffer[4096];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;) r.output.append(buffer, n);
  const int status = ::pclose(pipe);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

inline bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// <tmp>/<name>_<pid>, made empty, with a regular file "a_file" in it (an output path below it cannot be made);
// removed at the end.
class TempFolder {
 public:
  explicit TempFolder(const std::string& name)
      : path_(std::filesystem::temp_directory_path() / (name + "_" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
    std::FILE* f = std::fopen((path_ / "a_file").c_str(), "w");
    if (f != nullptr) std::fclose(f);
  }
  ~TempFolder() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempFolder(const TempFolder&) = delete;
  TempFolder& operator=(const TempFolder&) = delete;
  std::string path(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

}  // namespace gpipm::testing
