#pragma once
// The drift of a soak run: how each process's memory, threads and descriptors and the cycle time moved between
// the end of the warm-up and the end of the run, and the verdict against the targets.
#include <ostream>
#include <string>
#include <vector>

namespace gpipm::soak {

struct UsageSample {
  double minutes = 0;
  std::string process;
  double rss_mb = 0;
  int threads = 0, fds = 0;
};

struct CycleSample {
  double minutes = 0;
  double milliseconds = 0;  // the cycle's observation + decision + action
  unsigned long long action_id = 0;
};

struct ProcessDrift {
  std::string process;
  double rss_start_mb = 0, rss_end_mb = 0, rss_growth_percent = 0, rss_slope_mb_per_hour = 0;
  int threads_start = 0, threads_end = 0, fds_start = 0, fds_end = 0;
};

struct SoakTargets {
  double max_memory_growth_percent = 5.0;
};

struct SoakSummary {
  double minutes = 0, warmup_minutes = 0;
  std::vector<ProcessDrift> processes;
  size_t cycles = 0, rounds = 0;
  double cycle_ms_start = 0, cycle_ms_end = 0, cycle_slope_ms_per_hour = 0;
  unsigned long long reports_missing = 0;  // gaps in the action ids of the reports received
  unsigned long long reliable_dropped = 0;  // the recorder's count over reliable topics
  size_t lost_views = 0;                    // views the coordinator had to ask for again
  bool passed(const SoakTargets& t) const;
  void print(std::ostream& out, const SoakTargets& t) const;
};

// Start = median over the first tenth after the warm-up, end = median over the last tenth; slopes by least
// squares over everything after the warm-up.
SoakSummary summarise(const std::vector<UsageSample>& usage, const std::vector<CycleSample>& cycles,
                      double warmup_minutes, double total_minutes);

}  // namespace gpipm::soak
