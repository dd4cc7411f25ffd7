// gpipm bag record [TOPIC...] [options]: see kRecordUsage.
#include <chrono>
#include <cstdio>
#include <ctime>
#include <iostream>

#include "bag_verbs.hpp"
#include "gpipm/command_options.hpp"
#include "run_until_signal.hpp"
#include "gpipm/context.hpp"
#include "gpipm/signal_pipe.hpp"
#include "gpipm_bag/compression.hpp"
#include "gpipm_bag/recorder.hpp"

namespace gpipm::bag::cli {
namespace {

const char* kRecordUsage =
    "usage: gpipm bag record [TOPIC...] [-o FILE] [--regex RE] [--exclude RE] [--compression zstd|lz4|none]\n"
    "                        [--split-size MB] [--split-duration S] [--duration S] [--include-services]\n"
    "                        [--metadata KEY=VALUE]... [--attach FILE]... [--drain-quiet MS] [--no-progress]\n"
    "  Records every topic it discovers (or the TOPICs, or those matching --regex, minus --exclude) until\n"
    "  SIGINT/SIGTERM or --duration, then drains what DDS still holds and closes the file. Default FILE:\n"
    "  session_<UTC time>.mcap. With --split-*, files are FILE_0.mcap, FILE_1.mcap, ... each valid alone.\n"
    "  --attach stores a file (launch file, parameters) in the recording.\n";

std::string default_output() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char name[64];
  std::strftime(name, sizeof name, "session_%Y%m%d_%H%M%S.mcap", &utc);
  return name;
}

Compression parse_compression(const std::string& s) {
  if (s == "zstd") return Compression::zstd;
  if (s == "lz4") return Compression::lz4;
  if (s == "none") return Compression::none;
  throw UsageError("--compression must be zstd, lz4 or none, got '" + s + "'");
}

// What the command line asks for, read by CLI11.
struct RecordRequest {
  RecorderOptions options;
  std::vector<std::string> topics, metadata;
  std::string include, exclude, compression = "zstd";
  double split_size_mb = 0, split_duration_s = 0, duration_s = 0, drain_quiet_ms = -1;
  bool no_progress = false, help = false;
};

// Returns false when the person asked for --help (printed).
bool read_request(const std::vector<std::string>& argv, RecordRequest& r) {
  CLI::App app;
  app.set_help_flag();
  app.add_flag("-h,--help", r.help);
  app.add_option("TOPIC", r.topics);
  app.add_option("-o,--output", r.options.output);
  app.add_option("-e,--regex", r.include);
  app.add_option("-x,--exclude", r.exclude);
  app.add_option("--compression", r.compression);
  app.add_option("--split-size", r.split_size_mb)->check(gpipm::command_line::number_at_least(0));
  app.add_option("--split-duration", r.split_duration_s)->check(gpipm::command_line::number_at_least(0));
  app.add_option("--duration", r.duration_s)->check(gpipm::command_line::number_at_least(0));
  app.add_flag("--include-services", r.options.include_services);
  app.add_option("--drain-quiet", r.drain_quiet_ms)->check(gpipm::command_line::number_at_least(0));
  app.add_flag("--no-progress", r.no_progress);
  app.add_option("--attach", r.options.attachments)->allow_extra_args(false);
  app.add_option("--metadata", r.metadata)->allow_extra_args(false);
  gpipm::command_line::parse_options(app, argv);
  if (r.help) std::cout << kRecordUsage;
  return !r.help;
}

void apply_request(RecordRequest& r) {
  RecorderOptions& o = r.options;
  o.writer.compression = parse_compression(r.compression);
  o.split.max_bytes = static_cast<std::uint64_t>(r.split_size_mb * 1e6);
  o.split.max_duration_ns = static_cast<std::uint64_t>(r.split_duration_s * 1e9);
  if (r.drain_quiet_ms >= 0) o.drain_quiet = std::chrono::milliseconds(static_cast<long>(r.drain_quiet_ms));
  if (r.no_progress) o.progress_period = std::chrono::milliseconds(0);
  for (const std::string& kv : r.metadata) {
    const auto eq = kv.find('=');
    if (eq == std::string::npos || eq == 0) throw UsageError("--metadata expects KEY=VALUE, got '" + kv + "'");
    o.session_metadata[kv.substr(0, eq)] = kv.substr(eq + 1);
  }
  try {
    o.selection = TopicSelection(r.topics, r.include, r.exclude);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
}

}  // namespace

int run_record_command(const std::vector<std::string>& argv) {
  RecordRequest request;
  request.options.output = default_output();
  if (!read_request(argv, request)) return 0;
  apply_request(request);
  RecorderOptions& options = request.options;
  const double duration = request.duration_s;

  auto context = Context::default_context();
  SignalPipe::instance();  // handlers in place before the first sample
  Recorder recorder(context->participant(), options);
  std::fprintf(stderr, "[record] writing %s (Ctrl-C stops)\n", options.output.c_str());
  const int rc = run_until_signal(
      "gpipm bag record", [&] { recorder.run(); }, [&] { recorder.request_stop(); }, duration);
  std::printf("%s", format_counts(recorder.counts()).c_str());
  for (const std::string& f : recorder.files()) std::printf("wrote %s\n", f.c_str());
  return rc;
}

}  // namespace gpipm::bag::cli
