// gpipm bag play FILE [options]: see kPlayUsage.
#include <atomic>
#include <cstdio>
#include <iostream>

#include "command_args.hpp"
#include "run_until_signal.hpp"
#include "gpipm/context.hpp"
#include "gpipm/signal_pipe.hpp"
#include "gpipm_bag/player.hpp"

namespace gpipm::bag::cli {
namespace {

const char* kPlayUsage =
    "usage: gpipm bag play FILE [--rate R] [--start S] [--topic T]... [--regex RE] [--exclude RE] [--loop]\n"
    "                      [--clock] [--clock-rate HZ] [--wait-for-subscribers S] [--no-progress]\n"
    "  Republishes the recorded CDR with the original timing divided by R, from S seconds into the recording,\n"
    "  with the recorded QoS; --clock publishes /clock in recording time (--clock-rate, default 100 Hz).\n";

}  // namespace

int run_play_command(const std::vector<std::string>& argv) {
  CommandArgs args(argv);
  PlayerOptions options;
  std::vector<std::string> topics, files;
  std::string include, exclude;
  while (!args.done()) {
    const std::string a = args.next();
    if (a == "--rate" || a == "-r") options.rate = args.number(a);
    else if (a == "--start") options.start_offset_s = args.number(a);
    else if (a == "--topic" || a == "-t") topics.push_back(args.value(a));
    else if (a == "--regex" || a == "-e") include = args.value(a);
    else if (a == "--exclude" || a == "-x") exclude = args.value(a);
    else if (a == "--loop" || a == "-l") options.loop = true;
    else if (a == "--clock") options.publish_clock = true;
    else if (a == "--clock-rate") {
      options.publish_clock = true;
      options.clock_hz = args.number(a);
    } else if (a == "--wait-for-subscribers")
      options.wait_for_subscribers = std::chrono::milliseconds(static_cast<long>(args.number(a) * 1000));
    else if (a == "--no-progress") options.progress_period = std::chrono::milliseconds(0);
    else if (a == "-h" || a == "--help") {
      std::cout << kPlayUsage;
      return 0;
    } else if (a.size() > 1 && a[0] == '-') throw UsageError("unknown option " + a + "\n" + kPlayUsage);
    else files.push_back(a);
  }
  if (files.size() != 1) throw UsageError(std::string("play expects one FILE\n") + kPlayUsage);
  if (options.start_offset_s < 0) throw UsageError("--start must be >= 0");
  if (!(options.clock_hz > 0)) throw UsageError("--clock rate must be > 0");
  try {
    options.selection = TopicSelection(topics, include, exclude);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  auto context = Context::default_context();
  SignalPipe::instance();
  Player player(context->participant(), files[0], options);
  std::uint64_t published = 0;
  std::atomic<bool> stopped{false};
  const int rc = run_until_signal(
      "gpipm bag play", [&] { published = player.run(); },
      [&] {
        stopped.store(true);
        player.request_stop();
      });
  if (rc == 0 && published == 0 && !stopped.load()) {
    std::fprintf(stderr, "gpipm bag play: %s: no message was published (the selected topics hold none from --start on)\n",
                 files[0].c_str());
    return 1;
  }
  return rc;
}

}  // namespace gpipm::bag::cli
