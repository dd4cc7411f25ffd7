#include "gpipm_bag/mcap_recover.hpp"

#include <algorithm>
#include <limits>
#include <memory>
#include <set>

#include "data_section_scanner.hpp"
#include "gpipm_bag/mcap_error.hpp"
#include "gpipm_bag/mcap_reader.hpp"
#include "gpipm_bag/mcap_writer.hpp"
#include "posix_file.hpp"
#include "recover_losses.hpp"

namespace gpipm::bag {
namespace {

// Writes what the walks of the input find. Definitions count once per id (the first one wins): the
// summary's come first when it is readable, so messages whose definitions the damage took stay
// readable, and a damaged duplicate cannot conflict with them.
class Rewriter : public detail::ScanVisitor {
 public:
  Rewriter(const std::string& out_path, const RecoverOptions& options, RecoverReport& report)
      : out_path_(out_path), options_(options), report_(report) {}

  void use_definitions(const std::map<std::uint16_t, Schema>& schemas, const std::map<std::uint16_t, Channel>& channels) {
    for (const auto& [id, schema] : schemas) known_schemas_.push_back(schema);
    for (const auto& [id, channel] : channels) known_channels_.push_back(channel);
  }

  void header(const Header& header) override {
    if (writer_) return;  // a Header past damage is not the file's
    McapWriterOptions writer_options;
    writer_options.compression = options_.compression;
    writer_options.chunk_size = options_.chunk_size;
    writer_options.profile = header.profile;
    writer_options.library = header.library;
    writer_ = std::make_unique<McapWriter>(out_path_, writer_options);
    for (const Schema& schema : known_schemas_) this->schema(schema);
    for (const Channel& channel : known_channels_) this->channel(channel);
  }
  void schema(const Schema& schema) override {
    if (schema.id == 0 || !schema_ids_.insert(schema.id).second) return;
    writer().add_schema(schema);
    ++report_.schemas;
  }
  void channel(const Channel& channel) override {
    // A channel whose schema was lost is left out; its messages are counted as orphans.
    if (channel.schema_id != 0 && schema_ids_.count(channel.schema_id) == 0) return;
    if (!channel_ids_.insert(channel.id).second) return;
    writer().add_channel(channel);
    ++report_.channels;
  }
  bool message(const MessageHeader& header, const std::uint8_t* data, std::size_t size, const RecordView&) override {
    if (channel_ids_.count(header.channel_id) == 0) {
      ++report_.orphan_messages;
      return true;
    }
    writer().write_message(header.channel_id, header.sequence, header.log_time, header.publish_time, data, size);
    ++report_.messages;
    ++kept_by_channel_[header.channel_id];
    return true;
  }
  void chunk(const ChunkHeader&, std::uint64_t offset, std::uint64_t) override {
    ++report_.chunks;
    kept_chunks_.insert(offset);
  }
  void metadata(const Metadata& metadata, std::uint64_t, std::uint64_t) override {
    writer().add_metadata(metadata.name, metadata.metadata);
    ++report_.metadata;
  }
  void attachment(const Attachment& attachment, std::uint64_t, std::uint64_t) override {
    writer().add_attachment(attachment.name, attachment.media_type, attachment.log_time, attachment.create_time,
                            attachment.data);
    ++report_.attachments;
  }

  // Writes the output even when the input stopped before its header.
  void finish() { writer().close(); }

  const std::set<std::uint64_t>& kept_chunks() const { return kept_chunks_; }
  const std::map<std::uint16_t, std::uint64_t>& kept_by_channel() const { return kept_by_channel_; }

 private:
  McapWriter& writer() {
    if (!writer_) header(Header{});
    return *writer_;
  }

  std::string out_path_;
  RecoverOptions options_;
  RecoverReport& report_;
  std::unique_ptr<McapWriter> writer_;
  std::vector<Schema> known_schemas_;
  std::vector<Channel> known_channels_;
  std::set<std::uint16_t> schema_ids_, channel_ids_;
  std::set<std::uint64_t> kept_chunks_;
  std::map<std::uint16_t, std::uint64_t> kept_by_channel_;
};

// The input's summary (footer, header and summary section only), or null with the reason in the report.
std::unique_ptr<McapReader> read_summary(const std::string& path, RecoverReport& report) {
  McapReaderOptions options;
  options.scan_data_section = false;
  try {
    auto reader = std::make_unique<McapReader>(path, options);
    report.used_summary = true;
    return reader;
  } catch (const McapError& error) {
    report.summary_problem = error.what();
    return nullptr;
  }
}

// Where the summary says records start: chunks, metadata and attachments, in file order.
std::vector<std::uint64_t> indexed_offsets(const McapReader& summary) {
  std::vector<std::uint64_t> offsets;
  for (const ChunkIndex& index : summary.chunk_indexes()) offsets.push_back(index.chunk_start_offset);
  for (const MetadataIndex& index : summary.metadata_indexes()) offsets.push_back(index.offset);
  for (const AttachmentIndex& index : summary.attachment_indexes()) offsets.push_back(index.offset);
  std::sort(offsets.begin(), offsets.end());
  return offsets;
}

// Walks the input from its magic and, after each damaged stretch, from the next record past it.
class Recovery {
 public:
  Recovery(const detail::ReadOnlyFile& input, const McapReader* summary, Rewriter& rewriter, RecoverReport& report)
      : summary_(summary),
        rewriter_(rewriter),
        report_(report),
        scanner_(input, std::numeric_limits<std::uint32_t>::max(), true),
        end_(summary ? summary->footer().summary_start : input.size()) {
    if (summary) resume_points_ = indexed_offsets(*summary);
  }

  void run() {
    detail::ScanOutcome outcome = scanner_.scan(end_, detail::ScanMode::full, detail::OnDamage::stop, rewriter_);
    if (outcome.end_offset < kMcapMagic.size() && !outcome.failure.empty()) throw McapError(outcome.failure);
    report_.valid_bytes = outcome.end_offset;
    report_.stop_reason = outcome.failure;
    while (!outcome.reached_data_end && !outcome.failure.empty()) {
      const std::uint64_t damage = outcome.end_offset;
      const std::optional<std::uint64_t> next = next_record_after(damage);
      const std::uint64_t resume_at = next.value_or(end_);
      if (resume_at > damage) report_.damaged.push_back(DamagedRange{damage, resume_at - damage, outcome.failure});
      if (!next) break;
      outcome = scanner_.resume(*next, end_, rewriter_);
      report_.valid_bytes += outcome.end_offset - *next;
    }
    report_.input_complete = outcome.reached_data_end && report_.damaged.empty();
    if (report_.input_complete) report_.stop_reason.clear();
  }

 private:
  std::optional<std::uint64_t> next_record_after(std::uint64_t damage) {
    if (!summary_) return scanner_.find_chunk(damage + 1, end_);
    const auto next = std::upper_bound(resume_points_.begin(), resume_points_.end(), damage);
    if (next == resume_points_.end() || *next >= end_) return std::nullopt;
    return *next;
  }

  const McapReader* summary_;
  Rewriter& rewriter_;
  RecoverReport& report_;
  detail::DataSectionScanner scanner_;
  std::uint64_t end_;
  std::vector<std::uint64_t> resume_points_;
};

}  // namespace

RecoverReport recover(const std::string& in_path, const std::string& out_path, const RecoverOptions& options) {
  if (in_path == out_path) throw McapError(in_path + ": recover: the output must be a different file");
  const detail::ReadOnlyFile input(in_path);
  RecoverReport report;
  report.input_size = input.size();
  const std::unique_ptr<McapReader> summary = read_summary(in_path, report);
  Rewriter rewriter(out_path, options, report);
  if (summary) rewriter.use_definitions(summary->schemas(), summary->channels());
  Recovery(input, summary.get(), rewriter, report).run();
  if (summary) detail::account_losses(*summary, input, rewriter.kept_chunks(), rewriter.kept_by_channel(), report);
  rewriter.finish();
  return report;
}

}  // namespace gpipm::bag
