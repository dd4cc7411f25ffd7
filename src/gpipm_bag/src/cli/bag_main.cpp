// gpipm-bag (run as `gpipm bag ...`): what is in an MCAP file, and repairing one a killed recorder left behind.
//   gpipm bag info FILE [--json]
//   gpipm bag recover FILE -o OUT [--compression zstd|lz4|none]
//   gpipm bag record [TOPIC...] [options]
//   gpipm bag play FILE [options]
//   gpipm bag export FILE --topic T --format csv|jsonl [options]
#include <cstdio>
#include <iostream>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "bag_verbs.hpp"
#include "export_command.hpp"
#include "info_json.hpp"
#include "gpipm_bag/compression.hpp"
#include "gpipm_bag/mcap_error.hpp"
#include "gpipm_bag/mcap_reader.hpp"
#include "gpipm_bag/mcap_recover.hpp"

namespace {

using namespace gpipm::bag;

const char* kUsage =
    "usage: gpipm bag record [TOPIC...] [-o FILE] [options]   (gpipm bag record --help)\n"
    "       gpipm bag play FILE [options]                      (gpipm bag play --help)\n"
    "       gpipm bag export FILE --topic T --format csv|jsonl (gpipm bag export --help)\n"
    "       gpipm bag info FILE [--json]\n"
    "       gpipm bag recover FILE -o OUT [--compression zstd|lz4|none]\n"
    "  info:    topics, types, message counts and rates, duration, size, compression, metadata, attachments.\n"
    "  recover: a damaged file or one without footer (a recorder killed with SIGKILL) rewritten as a valid file\n"
    "           holding every intact chunk and message; says what was lost, exits 1 when nothing could be kept.\n";

using gpipm::bag::cli::UsageError;

int info(const std::string& path, bool json) {
  const McapReader reader(path);
  if (json) {
    std::cout << gpipm::bag::cli::info_json(reader, path).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace)
              << "\n";
    return 0;
  }
  const Statistics& st = reader.statistics();
  const double duration = st.message_count ? (st.message_end_time - st.message_start_time) * 1e-9 : 0.0;
  const auto schema_name = [&](uint16_t id) {
    const auto it = reader.schemas().find(id);
    return it == reader.schemas().end() ? std::string("(no schema)") : it->second.name;
  };
  const auto count_of = [&](uint16_t id) {
    const auto it = st.channel_message_counts.find(id);
    return it == st.channel_message_counts.end() ? uint64_t{0} : it->second;
  };
  std::map<std::string, uint64_t> compressions;
  for (const ChunkIndex& c : reader.chunk_indexes()) compressions[c.compression.empty() ? "none" : c.compression]++;
  std::printf("file:        %s\nsize:        %.1f MB\nprofile:     %s (written by %s)\n", path.c_str(),
              static_cast<double>(reader.file_size()) / 1e6, reader.header().profile.c_str(),
              reader.header().library.c_str());
  std::printf("messages:    %llu in %.3f s\nchunks:      %u (", static_cast<unsigned long long>(st.message_count), duration,
              st.chunk_count);
  bool first = true;
  for (const auto& [name, n] : compressions) {
    std::printf("%s%llu %s", first ? "" : ", ", static_cast<unsigned long long>(n), name.c_str());
    first = false;
  }
  std::printf(")\n\n%-32s %-44s %10s %10s\n", "topic", "type", "messages", "rate Hz");
  for (const auto& [id, ch] : reader.channels()) {
    const uint64_t n = count_of(id);
    std::printf("%-32s %-44s %10llu %10.2f\n", ch.topic.c_str(), schema_name(ch.schema_id).c_str(),
                static_cast<unsigned long long>(n), duration > 0 ? static_cast<double>(n) / duration : 0.0);
  }
  for (const Metadata& m : reader.read_metadata()) {
    std::printf("\nmetadata %s:\n", m.name.c_str());
    for (const auto& [k, v] : m.metadata) std::printf("  %s: %s\n", k.c_str(), v.c_str());
  }
  if (!reader.attachment_indexes().empty()) std::printf("\nattachments:\n");
  for (const AttachmentIndex& a : reader.attachment_indexes())
    std::printf("  %s (%s, %llu bytes)\n", a.name.c_str(), a.media_type.c_str(),
                static_cast<unsigned long long>(a.data_size));
  return 0;
}

// "/a: 3, /b: 4" (log order of topics is lost; the map's order is alphabetical).
std::string topic_counts(const std::map<std::string, uint64_t>& counts) {
  std::string text;
  for (const auto& [topic, n] : counts) text += (text.empty() ? "" : ", ") + topic + ": " + std::to_string(n);
  return text;
}

// What recover could not keep: the damaged stretches, the chunks the chunk index lists that were lost
// (with their log time range and message counts) and the statistics' count of lost messages.
void print_losses(const RecoverReport& r) {
  std::printf("  first problem (reading stopped there): %s\n", r.stop_reason.c_str());
  for (const DamagedRange& d : r.damaged)
    std::printf("  skipped bytes %llu..%llu\n", static_cast<unsigned long long>(d.offset),
                static_cast<unsigned long long>(d.offset + d.length));
  if (!r.used_summary)
    std::printf("  no usable summary (%s): chunks past damage were found by scanning; what the skipped bytes held "
                "is unknown\n", r.summary_problem.c_str());
  for (const LostChunk& c : r.lost_chunks) {
    std::printf("  lost chunk at offset %llu, log time %.3f .. %.3f s: ", static_cast<unsigned long long>(c.offset),
                c.message_start_time * 1e-9, c.message_end_time * 1e-9);
    if (!c.messages_known) std::printf("message count unknown\n");
    else if (c.messages_by_topic.empty()) std::printf("%llu messages\n", static_cast<unsigned long long>(c.messages));
    else
      std::printf("%llu messages (%s)\n", static_cast<unsigned long long>(c.messages),
                  topic_counts(c.messages_by_topic).c_str());
  }
  if (r.lost_messages)
    std::printf("  lost %llu messages in all%s%s%s\n", static_cast<unsigned long long>(*r.lost_messages),
                r.lost_messages_by_topic.empty() ? "" : " (", topic_counts(r.lost_messages_by_topic).c_str(),
                r.lost_messages_by_topic.empty() ? "" : ")");
  if (r.orphan_messages)
    std::printf("  dropped %llu messages whose channel definition was lost\n",
                static_cast<unsigned long long>(r.orphan_messages));
}

int recover_file(const std::string& in, const std::string& out, const std::string& compression) {
  RecoverOptions options;
  options.compression = compression_from_option(compression);
  const RecoverReport r = recover(in, out, options);
  std::printf("%s: %llu of %llu bytes valid%s\n", in.c_str(), static_cast<unsigned long long>(r.valid_bytes),
              static_cast<unsigned long long>(r.input_size), r.input_complete ? " (the file was complete)" : "");
  if (!r.input_complete) print_losses(r);
  if (r.nothing_kept()) {
    std::remove(out.c_str());
    std::fprintf(stderr, "gpipm bag recover: %s: nothing could be recovered (no intact message, metadata or "
                 "attachment); %s not written\n", in.c_str(), out.c_str());
    return 1;
  }
  std::printf("wrote %s: %llu messages in %llu chunks, %llu channels, %llu schemas\n", out.c_str(),
              static_cast<unsigned long long>(r.messages), static_cast<unsigned long long>(r.chunks),
              static_cast<unsigned long long>(r.channels), static_cast<unsigned long long>(r.schemas));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "-h" || args[0] == "--help") {
    std::cout << kUsage;
    return args.empty() ? 2 : 0;
  }
  const std::string verb = args[0];
  try {
    const std::vector<std::string> rest(args.begin() + 1, args.end());
    if (verb == "record") return gpipm::bag::cli::run_record_command(rest);
    if (verb == "play") return gpipm::bag::cli::run_play_command(rest);
    if (verb == "export") return run_export_command(rest);
    std::vector<std::string> positional;
    std::string output, compression = "zstd";
    bool json = false;
    for (size_t i = 1; i < args.size(); ++i) {
      const std::string& a = args[i];
      auto value = [&]() -> std::string {
        if (i + 1 >= args.size()) throw UsageError("option " + a + " needs a value");
        return args[++i];
      };
      if (a == "--json") json = true;
      else if (a == "-o" || a == "--output") output = value();
      else if (a == "--compression") compression = value();
      else if (a == "-h" || a == "--help") {
        std::cout << kUsage;
        return 0;
      } else if (a.size() > 1 && a[0] == '-') throw UsageError("unknown option " + a);
      else positional.push_back(a);
    }
    if (positional.size() != 1) throw UsageError(verb + " expects one FILE");
    if (verb == "info") return info(positional[0], json);
    if (verb == "recover") {
      if (output.empty()) throw UsageError("recover needs -o OUT");
      return recover_file(positional[0], output, compression);
    }
    throw UsageError("unknown verb '" + verb + "'");
  } catch (const UsageError& e) {
    std::cerr << "gpipm bag: " << e.what() << "\n" << kUsage;
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "gpipm bag " << verb << ": " << e.what() << "\n";
    return 1;
  }
}
