#pragma once
// What a running process holds, read from /proc: resident memory, threads and open file descriptors.
#include <sys/types.h>

#include <optional>

namespace gpipm::soak {

struct ProcessUsage {
  double rss_mb = 0;  // VmRSS
  int threads = 0;
  int fds = 0;
};

// Nothing when the process is gone (or /proc cannot be read for it).
std::optional<ProcessUsage> read_process_usage(pid_t pid);

}  // namespace gpipm::soak
