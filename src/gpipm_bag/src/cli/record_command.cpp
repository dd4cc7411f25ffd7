// gpipm bag record [TOPIC...] [options]: see kRecordUsage.
#include <chrono>
#include <cstdio>
#include <ctime>
#include <iostream>

#include "command_args.hpp"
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

}  // namespace

int run_record_command(const std::vector<std::string>& argv) {
  CommandArgs args(argv);
  RecorderOptions options;
  options.output = default_output();
  std::vector<std::string> topics;
  std::string include, exclude;
  double duration = 0;
  while (!args.done()) {
    const std::string a = args.next();
    if (a == "-o" || a == "--output") options.output = args.value(a);
    else if (a == "--regex" || a == "-e") include = args.value(a);
    else if (a == "--exclude" || a == "-x") exclude = args.value(a);
    else if (a == "--compression") options.writer.compression = parse_compression(args.value(a));
    else if (a == "--split-size") options.split.max_bytes = static_cast<std::uint64_t>(args.number(a) * 1e6);
    else if (a == "--split-duration") options.split.max_duration_ns = static_cast<std::uint64_t>(args.number(a) * 1e9);
    else if (a == "--duration") duration = args.number(a);
    else if (a == "--include-services") options.include_services = true;
    else if (a == "--drain-quiet") options.drain_quiet = std::chrono::milliseconds(static_cast<long>(args.number(a)));
    else if (a == "--no-progress") options.progress_period = std::chrono::milliseconds(0);
    else if (a == "--attach") options.attachments.push_back(args.value(a));
    else if (a == "--metadata") {
      const std::string kv = args.value(a);
      const auto eq = kv.find('=');
      if (eq == std::string::npos || eq == 0) throw UsageError("--metadata expects KEY=VALUE, got '" + kv + "'");
      options.session_metadata[kv.substr(0, eq)] = kv.substr(eq + 1);
    } else if (a == "-h" || a == "--help") {
      std::cout << kRecordUsage;
      return 0;
    } else if (a.size() > 1 && a[0] == '-') throw UsageError("unknown option " + a + "\n" + kRecordUsage);
    else topics.push_back(a);
  }
  try {
    options.selection = TopicSelection(topics, include, exclude);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }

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
