#include "process_usage.hpp"

#include <dirent.h>

#include <fstream>
#include <sstream>
#include <string>

namespace gpipm::soak {

std::optional<ProcessUsage> read_process_usage(pid_t pid) {
  const std::string dir = "/proc/" + std::to_string(pid);
  std::ifstream status(dir + "/status");
  if (!status) return std::nullopt;
  ProcessUsage u;
  bool have_rss = false, have_threads = false;
  for (std::string line; std::getline(status, line);) {
    std::istringstream in(line);
    std::string key;
    in >> key;
    if (key == "VmRSS:") {
      double kb = 0;
      in >> kb;
      u.rss_mb = kb / 1024.0;
      have_rss = true;
    } else if (key == "Threads:") {
      in >> u.threads;
      have_threads = true;
    }
  }
  if (!have_rss || !have_threads) return std::nullopt;  // a zombie has no VmRSS
  DIR* fds = ::opendir((dir + "/fd").c_str());
  if (fds == nullptr) return std::nullopt;
  while (const dirent* e = ::readdir(fds))
    if (e->d_name[0] != '.') ++u.fds;
  ::closedir(fds);
  return u;
}

}  // namespace gpipm::soak
