#include "export_command.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>
#include <stdexcept>
#include <system_error>

#include "gpipm_bag/message_export.hpp"

namespace {

using namespace gpipm::bag;

const char* const kUsage =
    "usage: gpipm bag export FILE --topic T --format csv|jsonl [-o OUT] [--pcd-dir DIR] [--png-dir DIR]\n"
    "                        [--no-media] [--full-bytes] [--bytes-limit N]\n"
    "       gpipm bag export FILE --all --format csv|jsonl -o DIR [...]\n"
    "  Decodes every message of topic T with the schema stored in FILE (ros2msg, as rosbag2 writes, or\n"
    "  omgidl) and writes one JSON object (jsonl) or one row (csv) per message to OUT (default: standard\n"
    "  output). With --all, every topic goes to DIR/<topic>.<format>; a topic that cannot be decoded is\n"
    "  reported with the reason and the others are still exported (exit status 1 then).\n"
    "  PointCloud2 messages are also written as DIR/<topic>_<index>.pcd and Image messages as\n"
    "  DIR/<topic>_<index>.png; DIR defaults to the directory of OUT (none when writing to stdout).\n"
    "  --no-media       write no PCD / PNG files\n"
    "  --full-bytes     write byte sequences in full (default: longer than N bytes as {bytes, fnv1a})\n"
    "  --bytes-limit N  the N above (default 64)\n";

class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

std::size_t parse_count(const std::string& option, const std::string& text) {
  std::size_t used = 0;
  unsigned long long v = 0;
  try {
    v = std::stoull(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || text.empty() || text[0] == '-')
    throw UsageError(option + " needs a non-negative integer, not '" + text + "'");
  return static_cast<std::size_t>(v);
}

}  // namespace

const char* export_command_usage() { return kUsage; }

int run_export_command(const std::vector<std::string>& args) {
  ExportOptions options;
  std::string file, output, pcd_dir, png_dir;
  bool no_media = false, have_format = false, all_topics = false;
  try {
    for (std::size_t i = 0; i < args.size(); ++i) {
      const std::string& a = args[i];
      const auto value = [&]() -> std::string {
        if (i + 1 >= args.size()) throw UsageError("option " + a + " needs a value");
        return args[++i];
      };
      if (a == "-h" || a == "--help") {
        std::cout << kUsage;
        return 0;
      } else if (a == "--topic" || a == "-t") {
        options.topic = value();
      } else if (a == "--all") {
        all_topics = true;
      } else if (a == "--format" || a == "-f") {
        const std::string name = value();
        try {
          options.format = export_format_from_name(name);
        } catch (const std::invalid_argument& e) {
          throw UsageError(e.what());
        }
        have_format = true;
      } else if (a == "-o" || a == "--output") {
        output = value();
      } else if (a == "--pcd-dir") {
        pcd_dir = value();
      } else if (a == "--png-dir") {
        png_dir = value();
      } else if (a == "--no-media") {
        no_media = true;
      } else if (a == "--full-bytes") {
        options.full_bytes = true;
      } else if (a == "--bytes-limit") {
        options.byte_summary_limit = parse_count(a, value());
      } else if (a.size() > 1 && a[0] == '-') {
        throw UsageError("unknown option " + a);
      } else if (file.empty()) {
        file = a;
      } else {
        throw UsageError("export expects one FILE (got '" + file + "' and '" + a + "')");
      }
    }
    if (file.empty()) throw UsageError("export needs a FILE");
    if (all_topics && !options.topic.empty()) throw UsageError("give --topic T or --all, not both");
    if (all_topics && output.empty()) throw UsageError("--all needs -o DIR, the directory for the topics' files");
    if (options.topic.empty() && !all_topics) throw UsageError("export needs --topic T (or --all)");
    if (!have_format) throw UsageError("export needs --format csv|jsonl");
  } catch (const UsageError& e) {
    std::cerr << "gpipm bag export: " << e.what() << "\n" << kUsage;
    return 2;
  }

  bool printed = false;  // a progress line is open on stderr
  try {
    const std::string next_to_output =
        output.empty() ? std::string() : std::filesystem::absolute(output).parent_path().string();
    if (!no_media) {
      options.pcd_dir = pcd_dir.empty() ? next_to_output : pcd_dir;
      options.png_dir = png_dir.empty() ? next_to_output : png_dir;
    }
    // Progress about once a second, only for exports that take that long.
    const auto start = std::chrono::steady_clock::now();
    auto last = start;
    options.progress = [&](std::uint64_t done, std::uint64_t total) {
      const auto now = std::chrono::steady_clock::now();
      if (now - last < std::chrono::seconds(1)) return;
      last = now;
      printed = true;
      if (total) std::fprintf(stderr, "\rexport %s: %llu / %llu messages", options.topic.c_str(),
                              static_cast<unsigned long long>(done), static_cast<unsigned long long>(total));
      else std::fprintf(stderr, "\rexport %s: %llu messages", options.topic.c_str(), static_cast<unsigned long long>(done));
    };

    const McapReader reader(file);
    // One topic to `path` (standard output when empty), and its summary line.
    const auto export_one = [&](const std::string& path) {
      ExportSummary summary;
      if (path.empty()) {
        summary = export_topic(reader, options, std::cout);
      } else {
        std::error_code ec;
        std::filesystem::create_directories(std::filesystem::absolute(path).parent_path(), ec);
        // Written under a temporary name and renamed once complete: a failed export leaves no file (an empty
        // or cut-off one would look like a result), and an earlier complete one stays as it was.
        const std::string partial = path + ".partial";
        try {
          std::ofstream out(partial, std::ios::binary | std::ios::trunc);
          if (!out) throw std::runtime_error("cannot create " + path);
          summary = export_topic(reader, options, out);
          out.close();
          if (!out) throw std::runtime_error("cannot write " + path);
          std::filesystem::rename(partial, path);
        } catch (...) {
          std::filesystem::remove(partial, ec);
          throw;
        }
      }
      if (printed) std::fprintf(stderr, "\n");
      printed = false;
      std::fprintf(stderr, "exported %llu %s messages of %s%s", static_cast<unsigned long long>(summary.messages),
                   summary.type_name.c_str(), options.topic.c_str(), path.empty() ? "" : (" to " + path).c_str());
      if (summary.pcd_files)
        std::fprintf(stderr, ", %llu PCD files in %s", static_cast<unsigned long long>(summary.pcd_files),
                     options.pcd_dir.c_str());
      if (summary.png_files)
        std::fprintf(stderr, ", %llu PNG files in %s", static_cast<unsigned long long>(summary.png_files),
                     options.png_dir.c_str());
      std::fprintf(stderr, "\n");
    };
    if (!all_topics) {
      export_one(output);
      return 0;
    }
    if (!no_media) {
      options.pcd_dir = pcd_dir.empty() ? output : pcd_dir;
      options.png_dir = png_dir.empty() ? output : png_dir;
    }
    std::set<std::string> topics;
    for (const auto& [id, channel] : reader.channels()) topics.insert(channel.topic);
    std::size_t failed = 0;
    const char* extension = options.format == ExportFormat::csv ? ".csv" : ".jsonl";
    for (const std::string& topic : topics) {
      options.topic = topic;
      try {
        export_one((std::filesystem::path(output) / (topic_slug(topic) + extension)).string());
      } catch (const std::exception& e) {
        if (printed) std::fprintf(stderr, "\n");
        printed = false;
        std::cerr << "gpipm bag export: not exported: " << e.what() << "\n";
        ++failed;
      }
    }
    std::fprintf(stderr, "exported %zu of %zu topics to %s\n", topics.size() - failed, topics.size(), output.c_str());
    return failed ? 1 : 0;
  } catch (const std::exception& e) {
    std::cerr << (printed ? "\n" : "") << "gpipm bag export: " << e.what() << "\n";
    return 1;
  }
}
