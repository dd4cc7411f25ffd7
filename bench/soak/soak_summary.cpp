#include "soak_summary.hpp"

#include <algorithm>
#include <cstdio>
#include <map>

namespace gpipm::soak {

namespace {

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// Least-squares slope of y over x (per unit of x); 0 with fewer than two distinct x.
double slope(const std::vector<double>& x, const std::vector<double>& y) {
  const size_t n = x.size();
  if (n < 2) return 0;
  double mx = 0, my = 0;
  for (size_t i = 0; i < n; ++i) mx += x[i], my += y[i];
  mx /= static_cast<double>(n);
  my /= static_cast<double>(n);
  double sxy = 0, sxx = 0;
  for (size_t i = 0; i < n; ++i) sxy += (x[i] - mx) * (y[i] - my), sxx += (x[i] - mx) * (x[i] - mx);
  return sxx > 0 ? sxy / sxx : 0;
}

// The first and last tenth (at least one value each) of what follows the warm-up.
template <class T, class Get>
std::pair<std::vector<double>, std::vector<double>> windows(const std::vector<const T*>& after, Get get) {
  std::vector<double> first, last;
  if (after.empty()) return {first, last};
  const size_t k = std::max<size_t>(1, after.size() / 10);
  for (size_t i = 0; i < k; ++i) first.push_back(get(*after[i]));
  for (size_t i = after.size() - k; i < after.size(); ++i) last.push_back(get(*after[i]));
  return {first, last};
}

}  // namespace

SoakSummary summarise(const std::vector<UsageSample>& usage, const std::vector<CycleSample>& cycles,
                      double warmup_minutes, double total_minutes) {
  SoakSummary s;
  s.minutes = total_minutes;
  s.warmup_minutes = warmup_minutes;
  std::map<std::string, std::vector<const UsageSample*>> by_process;
  for (const auto& u : usage)
    if (u.minutes >= warmup_minutes) by_process[u.process].push_back(&u);
  for (const auto& [name, samples] : by_process) {
    ProcessDrift d;
    d.process = name;
    const auto [r0, r1] = windows(samples, [](const UsageSample& u) { return u.rss_mb; });
    d.rss_start_mb = median(r0);
    d.rss_end_mb = median(r1);
    d.rss_growth_percent = d.rss_start_mb > 0 ? 100.0 * (d.rss_end_mb - d.rss_start_mb) / d.rss_start_mb : 0;
    std::vector<double> t, r;
    for (const auto* u : samples) t.push_back(u->minutes / 60.0), r.push_back(u->rss_mb);
    d.rss_slope_mb_per_hour = slope(t, r);
    const auto [t0, t1] = windows(samples, [](const UsageSample& u) { return static_cast<double>(u.threads); });
    const auto [f0, f1] = windows(samples, [](const UsageSample& u) { return static_cast<double>(u.fds); });
    d.threads_start = static_cast<int>(*std::max_element(t0.begin(), t0.end()));
    d.threads_end = static_cast<int>(*std::max_element(t1.begin(), t1.end()));
    d.fds_start = static_cast<int>(*std::max_element(f0.begin(), f0.end()));
    d.fds_end = static_cast<int>(*std::max_element(f1.begin(), f1.end()));
    s.processes.push_back(d);
  }
  std::vector<const CycleSample*> after;
  unsigned long long previous = 0;
  for (const auto& c : cycles) {
    if (previous != 0 && c.action_id > previous + 1) s.reports_missing += c.action_id - previous - 1;
    previous = std::max(previous, c.action_id);
    if (c.minutes >= warmup_minutes) after.push_back(&c);
  }
  s.cycles = cycles.size();
  const auto [c0, c1] = windows(after, [](const CycleSample& c) { return c.milliseconds; });
  s.cycle_ms_start = median(c0);
  s.cycle_ms_end = median(c1);
  std::vector<double> t, ms;
  for (const auto* c : after) t.push_back(c->minutes / 60.0), ms.push_back(c->milliseconds);
  s.cycle_slope_ms_per_hour = slope(t, ms);
  return s;
}

bool SoakSummary::passed(const SoakTargets& t) const {
  if (processes.empty() || cycles == 0) return false;
  for (const auto& p : processes)
    if (p.rss_growth_percent >= t.max_memory_growth_percent || p.threads_end > p.threads_start ||
        p.fds_end > p.fds_start)
      return false;
  return reports_missing == 0 && reliable_dropped == 0;
}

void SoakSummary::print(std::ostream& out, const SoakTargets& t) const {
  char line[256];
  std::snprintf(line, sizeof line, "soak: %.1f min (warm-up %.1f min), %zu actions in %zu rounds\n", minutes,
                warmup_minutes, cycles, rounds);
  out << line;
  std::snprintf(line, sizeof line, "%-22s %9s %9s %8s %10s %9s %9s\n", "process", "RSS start", "RSS end", "growth",
                "MB/hour", "threads", "fds");
  out << line;
  for (const auto& p : processes) {
    char threads[32], fds[32];
    std::snprintf(threads, sizeof threads, "%d->%d", p.threads_start, p.threads_end);
    std::snprintf(fds, sizeof fds, "%d->%d", p.fds_start, p.fds_end);
    std::snprintf(line, sizeof line, "%-22s %7.1f MB %6.1f MB %7.2f%% %10.2f %9s %9s\n", p.process.c_str(),
                  p.rss_start_mb, p.rss_end_mb, p.rss_growth_percent, p.rss_slope_mb_per_hour, threads, fds);
    out << line;
  }
  std::snprintf(line, sizeof line, "cycle time (median): %.1f ms after the warm-up, %.1f ms at the end (drift %+.1f ms/hour)\n",
                cycle_ms_start, cycle_ms_end, cycle_slope_ms_per_hour);
  out << line;
  std::snprintf(line, sizeof line,
                "reliable samples lost: %llu reports (action-id gaps), %llu dropped by the recorder; views asked "
                "again: %zu\n",
                reports_missing, reliable_dropped, lost_views);
  out << line;
  std::snprintf(line, sizeof line, "targets: memory growth < %.1f %%, no thread or descriptor growth, no reliable loss: %s\n",
                t.max_memory_growth_percent, passed(t) ? "met" : "NOT met");
  out << line;
}

}  // namespace gpipm::soak
