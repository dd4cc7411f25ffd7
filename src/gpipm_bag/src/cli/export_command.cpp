#include "export_command.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <set>
#include <stdexcept>
#include <system_error>

#include <CLI/CLI.hpp>

#include "gpipm_bag/message_export.hpp"

namespace {

using namespace gpipm::bag;

const char* const kDescription =
    "usage: gpipm bag export FILE --topic T --format csv|jsonl [-o OUT] [options]\n"
    "       gpipm bag export FILE --all --format csv|jsonl -o DIR [options]\n"
    "  Decodes every message of topic T with the schema stored in FILE (ros2msg, as rosbag2 writes, or\n"
    "  omgidl) and writes one JSON object (jsonl) or one row (csv) per message to OUT (default: standard\n"
    "  output). With --all, every topic goes to DIR/<topic>.<format>; a topic that cannot be decoded is\n"
    "  reported with the reason and the others are still exported (exit status 1 then).\n"
    "  PointCloud2 messages are also written as DIR/<topic>_<index>.pcd and Image messages as\n"
    "  DIR/<topic>_<index>.png; DIR defaults to the directory of OUT (none when writing to stdout).";

// What the command line asked for.
struct ExportRequest {
  ExportOptions options;
  std::string file, output, pcd_dir, png_dir;
  bool no_media = false, all_topics = false;
};

void define_options(CLI::App& app, ExportRequest& r) {
  app.add_option("FILE", r.file, "the MCAP file")->required();
  auto* topic = app.add_option("-t,--topic", r.options.topic, "the topic to export");
  auto* all = app.add_flag("--all", r.all_topics, "every topic, each to DIR/<topic>.<format> (needs -o DIR)");
  topic->excludes(all);
  app.add_option_function<std::string>(
         "-f,--format",
         [&r](const std::string& name) {
           try {
             r.options.format = export_format_from_name(name);
           } catch (const std::invalid_argument& e) {
             throw CLI::ValidationError("--format", e.what());
           }
         },
         "csv or jsonl")
      ->required()
      ->type_name("csv|jsonl");
  app.add_option("-o,--output", r.output, "the output file (--all: directory); default standard output");
  app.add_option("--pcd-dir", r.pcd_dir, "where PointCloud2 messages go as PCD files");
  app.add_option("--png-dir", r.png_dir, "where Image messages go as PNG files");
  app.add_flag("--no-media", r.no_media, "write no PCD / PNG files");
  app.add_flag("--full-bytes", r.options.full_bytes,
               "write byte sequences in full (default: longer than N bytes as {bytes, fnv1a})");
  // CLI11 would wrap "-1" into a size_t.
  const CLI::Validator non_negative(
      [](const std::string& v) { return v.rfind('-', 0) == 0 ? "needs a non-negative integer, not '" + v + "'" : ""; },
      "");
  app.add_option("--bytes-limit", r.options.byte_summary_limit, "the N above")
      ->check(non_negative)
      ->default_val(r.options.byte_summary_limit);
}

// The command line into `r`; an exit code when the command ends here (help: 0, usage error: 2).
std::optional<int> parse_request(const std::vector<std::string>& args, ExportRequest& r) {
  CLI::App app(kDescription, "gpipm bag export");
  define_options(app, r);
  try {
    std::vector<std::string> reversed(args.rbegin(), args.rend());  // CLI11 takes them last first
    app.parse(reversed);
    if (r.all_topics && r.output.empty())
      throw CLI::ValidationError("--all", "needs -o DIR, the directory for the topics' files");
    if (r.options.topic.empty() && !r.all_topics) throw CLI::RequiredError("--topic T (or --all)");
  } catch (const CLI::CallForHelp&) {
    std::cout << app.help();
    return 0;
  } catch (const CLI::ParseError& e) {
    std::cerr << "gpipm bag export: " << e.what() << "\n" << app.help();
    return 2;
  }
  return std::nullopt;
}

// Media files go to the directory given for them, else to `fallback`; none with --no-media.
void set_media_dirs(ExportRequest& r, const std::string& fallback) {
  if (r.no_media) return;
  r.options.pcd_dir = r.pcd_dir.empty() ? fallback : r.pcd_dir;
  r.options.png_dir = r.png_dir.empty() ? fallback : r.png_dir;
}

// A progress line on stderr about once a second, only for exports that take that long.
class Progress {
 public:
  explicit Progress(const ExportOptions& options) : options_(options) {}
  void operator()(std::uint64_t done, std::uint64_t total) {
    const auto now = std::chrono::steady_clock::now();
    if (now - last_ < std::chrono::seconds(1)) return;
    last_ = now;
    open_ = true;
    if (total) std::fprintf(stderr, "\rexport %s: %llu / %llu messages", options_.topic.c_str(),
                            static_cast<unsigned long long>(done), static_cast<unsigned long long>(total));
    else std::fprintf(stderr, "\rexport %s: %llu messages", options_.topic.c_str(), static_cast<unsigned long long>(done));
  }
  // Ends an open progress line, so that the next message starts on its own.
  void close() {
    if (open_) std::fprintf(stderr, "\n");
    open_ = false;
  }

 private:
  const ExportOptions& options_;
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
  bool open_ = false;
};

// One topic to `path`. Written under a temporary name and renamed once complete: a failed export leaves no file
// (an empty or cut-off one would look like a result), and an earlier complete one stays as it was.
ExportSummary export_to_file(const McapReader& reader, const ExportOptions& options, const std::string& path) {
  std::error_code ec;
  std::filesystem::create_directories(std::filesystem::absolute(path).parent_path(), ec);
  const std::string partial = path + ".partial";
  try {
    std::ofstream out(partial, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot create " + path);
    const ExportSummary summary = export_topic(reader, options, out);
    out.close();
    if (!out) throw std::runtime_error("cannot write " + path);
    std::filesystem::rename(partial, path);
    return summary;
  } catch (...) {
    std::filesystem::remove(partial, ec);
    throw;
  }
}

void print_summary(const ExportSummary& summary, const ExportOptions& options, const std::string& path) {
  std::fprintf(stderr, "exported %llu %s messages of %s%s", static_cast<unsigned long long>(summary.messages),
               summary.type_name.c_str(), options.topic.c_str(), path.empty() ? "" : (" to " + path).c_str());
  if (summary.pcd_files)
    std::fprintf(stderr, ", %llu PCD files in %s", static_cast<unsigned long long>(summary.pcd_files),
                 options.pcd_dir.c_str());
  if (summary.png_files)
    std::fprintf(stderr, ", %llu PNG files in %s", static_cast<unsigned long long>(summary.png_files),
                 options.png_dir.c_str());
  std::fprintf(stderr, "\n");
}

// One topic to `path` (standard output when empty), and its summary line.
void export_one(const McapReader& reader, const ExportOptions& options, const std::string& path, Progress& progress) {
  const ExportSummary summary =
      path.empty() ? export_topic(reader, options, std::cout) : export_to_file(reader, options, path);
  progress.close();
  print_summary(summary, options, path);
}

// --all: every topic to DIR/<topic>.<format>; one that fails is reported and the others still go. Exit code.
int export_all(const McapReader& reader, ExportRequest& r, Progress& progress) {
  set_media_dirs(r, r.output);
  std::set<std::string> topics;
  for (const auto& [id, channel] : reader.channels()) topics.insert(channel.topic);
  std::size_t failed = 0;
  const char* extension = r.options.format == ExportFormat::csv ? ".csv" : ".jsonl";
  for (const std::string& topic : topics) {
    r.options.topic = topic;
    try {
      export_one(reader, r.options, (std::filesystem::path(r.output) / (topic_slug(topic) + extension)).string(),
                 progress);
    } catch (const std::exception& e) {
      progress.close();
      std::cerr << "gpipm bag export: not exported: " << e.what() << "\n";
      ++failed;
    }
  }
  std::fprintf(stderr, "exported %zu of %zu topics to %s\n", topics.size() - failed, topics.size(), r.output.c_str());
  return failed ? 1 : 0;
}

}  // namespace

int run_export_command(const std::vector<std::string>& args) {
  ExportRequest request;
  if (const std::optional<int> code = parse_request(args, request)) return *code;
  Progress progress(request.options);
  request.options.progress = [&progress](std::uint64_t done, std::uint64_t total) { progress(done, total); };
  try {
    const McapReader reader(request.file);
    if (request.all_topics) return export_all(reader, request, progress);
    set_media_dirs(request, request.output.empty()
                                ? std::string()
                                : std::filesystem::absolute(request.output).parent_path().string());
    export_one(reader, request.options, request.output, progress);
    return 0;
  } catch (const std::exception& e) {
    progress.close();
    std::cerr << "gpipm bag export: " << e.what() << "\n";
    return 1;
  }
}
