// soak_run: the sorting demo for a long time, round after round on freshly generated tables, while every
// container's memory, threads and descriptors are sampled from /proc and every cycle's report is received over
// DDS; at the end the drift (bench/soak/soak_summary) against the targets, and CSV files and a PNG of the run.
//   soak_run --model M --codebook C [--minutes 30] [--objects 6] [--seed 3] [--sample-seconds 5]
//            [--warmup-minutes W] [--out DIR] [--max-memory-growth 5] [--launch FILE] [-- LAUNCH ARGS...]
// Run from the workspace root (the launch file's config/ paths). Exit 0 when the targets are met, 1 when not,
// 2 when the run itself failed.
#include <gpipm/executor.hpp>
#include <gpipm/node.hpp>
#include <gpipm_container/child_process.hpp>
#include <gpipm_interfaces/msg/cycle_report.hpp>
#include <poll.h>
#include <signal.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <mutex>
#include <sstream>
#include <thread>

#include "process_usage.hpp"
#include "soak_plot.hpp"
#include "soak_summary.hpp"

namespace msg = gpipm_interfaces::msg;
using namespace gpipm::soak;
using Clock = std::chrono::steady_clock;

namespace {

struct Options {
  std::string model, codebook, out = "soak_output", launch = "bringup/sorting_sim.launch.yaml";
  double minutes = 30, sample_seconds = 5, warmup_minutes = -1;
  int objects = 6, seed = 3;
  SoakTargets targets;
  std::vector<std::string> extra;
};

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--") {
      for (++i; i < argc; ++i) o.extra.push_back(argv[i]);
      break;
    }
    if (i + 1 >= argc) throw std::invalid_argument("option " + a + " needs a value");
    const std::string v = argv[++i];
    if (a == "--model") o.model = v;
    else if (a == "--codebook") o.codebook = v;
    else if (a == "--out") o.out = v;
    else if (a == "--launch") o.launch = v;
    else if (a == "--minutes") o.minutes = std::stod(v);
    else if (a == "--sample-seconds") o.sample_seconds = std::stod(v);
    else if (a == "--warmup-minutes") o.warmup_minutes = std::stod(v);
    else if (a == "--objects") o.objects = std::stoi(v);
    else if (a == "--seed") o.seed = std::stoi(v);
    else if (a == "--max-memory-growth") o.targets.max_memory_growth_percent = std::stod(v);
    else throw std::invalid_argument("unknown option " + a);
  }
  if (o.model.empty() || o.codebook.empty()) throw std::invalid_argument("--model and --codebook are required");
  if (o.minutes <= 0 || o.sample_seconds <= 0) throw std::invalid_argument("--minutes and --sample-seconds must be > 0");
  if (o.warmup_minutes < 0) o.warmup_minutes = 0.2 * o.minutes;
  if (o.warmup_minutes >= o.minutes) throw std::invalid_argument("--warmup-minutes must be below --minutes");
  return o;
}

// "[recorder_container]   /topic  type  reliable volatile  received dropped" from the recorder's closing table.
bool recorder_row(const std::string& line, bool* reliable, unsigned long long* dropped) {
  if (line.rfind("[recorder_container]", 0) != 0) return false;
  std::istringstream in(line.substr(20));
  std::string topic, type, reliability, durability;
  unsigned long long received = 0;
  if (!(in >> topic >> type >> reliability >> durability >> received >> *dropped) || topic.empty() || topic[0] != '/')
    return false;
  *reliable = reliability == "reliable";
  return true;
}

double minutes_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count() / 60.0;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  try {
    o = parse(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "soak_run: " << e.what() << "\n";
    return 2;
  }
  std::filesystem::create_directories(o.out);
  const auto start = Clock::now();

  // The cycle reports, received as any user of the demo would.
  std::mutex m;
  std::vector<CycleSample> cycles;
  auto node = std::make_shared<gpipm::Node>("soak_monitor");
  auto reports = node->create_subscription<msg::CycleReport>(
      "/sorting/report", gpipm::QoS::reliable(100), [&](const msg::CycleReport& r) {
        double ms = 0;
        for (const auto& t : r.timings) ms += t.milliseconds;
        std::lock_guard<std::mutex> lock(m);
        cycles.push_back({minutes_since(start), ms, static_cast<unsigned long long>(r.action.action_id)});
      });
  gpipm::Executor executor;
  executor.add_node(*node);
  std::thread spinner([&] { executor.spin(); });

  std::vector<std::string> argv_launch{gpipm::launch::find_executable("gpipm_cli", "gpipm"), "launch", o.launch,
                                       "model:=" + o.model, "codebook:=" + o.codebook,
                                       "objects:=" + std::to_string(o.objects), "seed:=" + std::to_string(o.seed),
                                       "world:=", "rounds:=1000000", "record:=" + o.out + "/soak.mcap",
                                       // The camera's frames (14 MB a view) would fill the disk in a long run.
                                       "record_exclude:=^/rosout$|^/sensor/(points|image|depth|ground_truth)$"};
  argv_launch.insert(argv_launch.end(), o.extra.begin(), o.extra.end());
  gpipm::launch::ChildProcess launch("launch", argv_launch);
  std::ofstream log(o.out + "/launch.log");

  std::map<std::string, pid_t> containers;
  std::vector<UsageSample> usage;
  size_t rounds = 1, lost_views = 0;
  unsigned long long reliable_dropped = 0;
  bool stopping = false, failed = false;
  auto last_sample = Clock::now() - std::chrono::hours(1), last_progress = Clock::now();
  std::vector<std::string> lines;
  std::printf("soak: %.1f min of the sorting demo (%d objects a table), sampling every %.0f s; log in %s/launch.log\n",
              o.minutes, o.objects, o.sample_seconds, o.out.c_str());
  std::fflush(stdout);
  Clock::time_point stop_sent;
  // Every line of the launch goes to the log; the ones that say something about the run are counted.
  const auto take_lines = [&] {
    lines.clear();
    launch.read_output(lines);
    for (const auto& line : lines) {
      log << line << "\n";
      const std::string marker = "started container '";
      if (const auto at = line.find(marker); at != std::string::npos) {
        const auto name_end = line.find('\'', at + marker.size());
        const auto pid_at = line.find("(pid ", name_end);
        if (name_end != std::string::npos && pid_at != std::string::npos)
          containers[line.substr(at + marker.size(), name_end - at - marker.size())] =
              static_cast<pid_t>(std::stol(line.substr(pid_at + 5)));
      }
      if (line.find("sorting_coordinator]: round ") != std::string::npos) ++rounds;
      if (line.find("triggering again") != std::string::npos) ++lost_views;
      bool reliable = false;
      unsigned long long dropped = 0;
      if (recorder_row(line, &reliable, &dropped) && reliable) reliable_dropped += dropped;
    }
  };
  while (true) {
    pollfd p{launch.output_fd(), POLLIN, 0};
    ::poll(&p, 1, 200);
    take_lines();
    if (launch.poll_exit()) {
      take_lines();  // what it wrote just before it ended: the recorder's closing table
      if (!stopping) {
        std::fprintf(stderr, "soak_run: the demo ended by itself after %.1f min (%s); last lines:\n",
                     minutes_since(start), launch.describe_exit().c_str());
        for (const auto& l : launch.tail()) std::fprintf(stderr, "    %s\n", l.c_str());
        failed = true;
      }
      break;
    }
    const double now_min = minutes_since(start);
    if (!stopping && Clock::now() - last_sample >= std::chrono::duration<double>(o.sample_seconds)) {
      last_sample = Clock::now();
      for (const auto& [name, pid] : containers)
        if (const auto u = read_process_usage(pid)) usage.push_back({now_min, name, u->rss_mb, u->threads, u->fds});
    }
    if (!stopping && Clock::now() - last_progress >= std::chrono::seconds(30)) {
      last_progress = Clock::now();
      size_t n = 0;
      {
        std::lock_guard<std::mutex> lock(m);
        n = cycles.size();
      }
      std::printf("soak: %.1f / %.1f min, %zu actions, %zu rounds", now_min, o.minutes, n, rounds);
      for (auto it = usage.rbegin(); it != usage.rend() && it->minutes == usage.back().minutes; ++it)
        std::printf(", %s %.0f MB", it->process.c_str(), it->rss_mb);
      std::printf("\n");
      std::fflush(stdout);
    }
    if (!stopping && now_min >= o.minutes) {
      stopping = true;
      stop_sent = Clock::now();
      launch.signal(SIGINT);
    }
    if (stopping && Clock::now() - stop_sent > std::chrono::seconds(60)) {
      std::fprintf(stderr, "soak_run: the demo did not end 60 s after SIGINT; killing it\n");
      launch.signal(SIGKILL);
      failed = true;
    }
  }
  executor.cancel();
  spinner.join();
  if (failed) return 2;

  std::vector<CycleSample> received;
  {
    std::lock_guard<std::mutex> lock(m);
    received = cycles;
  }
  SoakSummary s = summarise(usage, received, o.warmup_minutes, o.minutes);
  s.rounds = rounds;
  s.lost_views = lost_views;
  s.reliable_dropped = reliable_dropped;
  s.print(std::cout, o.targets);
  std::ofstream u(o.out + "/usage.csv");
  u << "minutes,process,rss_mb,threads,fds\n";
  for (const auto& x : usage) u << x.minutes << "," << x.process << "," << x.rss_mb << "," << x.threads << "," << x.fds << "\n";
  std::ofstream c(o.out + "/cycles.csv");
  c << "minutes,milliseconds,action_id\n";
  for (const auto& x : received) c << x.minutes << "," << x.milliseconds << "," << x.action_id << "\n";
  try {
    write_soak_png(usage, received, o.warmup_minutes, o.minutes, o.out + "/soak.png");
    std::printf("wrote %s/usage.csv, %s/cycles.csv and %s/soak.png\n", o.out.c_str(), o.out.c_str(), o.out.c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "soak_run: %s\n", e.what());
  }
  return s.passed(o.targets) ? 0 : 1;
}
