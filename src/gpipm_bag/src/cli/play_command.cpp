// gpipm bag play FILE [options]: see kPlayUsage.
#include <atomic>
#include <cstdio>
#include <iostream>

#include "bag_verbs.hpp"
#include "gpipm/command_options.hpp"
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

// What the command line asks for, read by CLI11.
struct PlayRequest {
  PlayerOptions options;
  std::vector<std::string> topics, files;
  std::string include, exclude;
  double wait_for_subscribers_s = -1;
  bool no_progress = false, help = false;
};

// Returns false when the person asked for --help (printed).
bool read_request(const std::vector<std::string>& argv, PlayRequest& r) {
  CLI::App app;
  app.set_help_flag();
  app.add_flag("-h,--help", r.help);
  app.add_option("FILE", r.files);
  app.add_option("-r,--rate", r.options.rate);
  app.add_option("--start", r.options.start_offset_s);
  app.add_option("-t,--topic", r.topics)->allow_extra_args(false);
  app.add_option("-e,--regex", r.include);
  app.add_option("-x,--exclude", r.exclude);
  app.add_flag("-l,--loop", r.options.loop);
  app.add_flag("--clock", r.options.publish_clock);
  app.add_option("--clock-rate", r.options.clock_hz)->each([&r](const std::string&) { r.options.publish_clock = true; });
  app.add_option("--wait-for-subscribers", r.wait_for_subscribers_s)->check(gpipm::command_line::number_at_least(0));
  app.add_flag("--no-progress", r.no_progress);
  gpipm::command_line::parse_options(app, argv);
  if (r.help) std::cout << kPlayUsage;
  return !r.help;
}

void apply_request(PlayRequest& r) {
  if (r.files.size() != 1) throw UsageError(std::string("play expects one FILE\n") + kPlayUsage);
  if (r.options.start_offset_s < 0) throw UsageError("--start must be >= 0");
  if (!(r.options.clock_hz > 0)) throw UsageError("--clock rate must be > 0");
  if (r.wait_for_subscribers_s >= 0)
    r.options.wait_for_subscribers = std::chrono::milliseconds(static_cast<long>(r.wait_for_subscribers_s * 1000));
  if (r.no_progress) r.options.progress_period = std::chrono::milliseconds(0);
  try {
    r.options.selection = TopicSelection(r.topics, r.include, r.exclude);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
}

}  // namespace

int run_play_command(const std::vector<std::string>& argv) {
  PlayRequest request;
  if (!read_request(argv, request)) return 0;
  apply_request(request);
  const PlayerOptions& options = request.options;
  const std::vector<std::string>& files = request.files;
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
