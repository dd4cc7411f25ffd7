#include "gpipm_bag/mcap_recover.hpp"

#include <limits>
#include <memory>

#include "data_section_scanner.hpp"
#include "gpipm_bag/mcap_error.hpp"
#include "gpipm_bag/mcap_writer.hpp"
#include "posix_file.hpp"

namespace gpipm::bag {
namespace {

class Rewriter : public detail::ScanVisitor {
 public:
  Rewriter(const std::string& out_path, const RecoverOptions& options, RecoverReport& report)
      : out_path_(out_path), options_(options), report_(report) {}

  void header(const Header& header) override {
    McapWriterOptions writer_options;
    writer_options.compression = options_.compression;
    writer_options.chunk_size = options_.chunk_size;
    writer_options.profile = header.profile;
    writer_options.library = header.library;
    writer_ = std::make_unique<McapWriter>(out_path_, writer_options);
  }
  void schema(const Schema& schema) override {
    if (schema.id == 0) return;
    writer().add_schema(schema);
    ++report_.schemas;
  }
  void channel(const Channel& channel) override {
    writer().add_channel(channel);
    ++report_.channels;
  }
  bool message(const MessageHeader& header, const std::uint8_t* data, std::size_t size, const RecordView&) override {
    writer().write_message(header.channel_id, header.sequence, header.log_time, header.publish_time, data, size);
    ++report_.messages;
    return true;
  }
  void chunk(const ChunkHeader&, std::uint64_t, std::uint64_t) override { ++report_.chunks; }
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
  void finish() {
    if (!writer_) header(Header{});
    writer_->close();
  }

 private:
  McapWriter& writer() {
    if (!writer_) header(Header{});
    return *writer_;
  }

  std::string out_path_;
  RecoverOptions options_;
  RecoverReport& report_;
  std::unique_ptr<McapWriter> writer_;
};

}  // namespace

RecoverReport recover(const std::string& in_path, const std::string& out_path, const RecoverOptions& options) {
  if (in_path == out_path) throw McapError(in_path + ": recover: the output must be a different file");
  detail::ReadOnlyFile input(in_path);
  RecoverReport report;
  report.input_size = input.size();
  // Channels repeated in the input (data section duplicates) are accepted by the writer as long as
  // they are identical; conflicting ones throw, naming the output file.
  Rewriter rewriter(out_path, options, report);
  detail::DataSectionScanner scanner(input, std::numeric_limits<std::uint32_t>::max(), true);
  const detail::ScanOutcome outcome =
      scanner.scan(input.size(), detail::ScanMode::full, /*tolerant=*/true, rewriter);
  if (outcome.end_offset < 8 && !outcome.failure.empty()) throw McapError(outcome.failure);
  report.valid_bytes = outcome.end_offset;
  report.input_complete = outcome.reached_data_end;
  report.stop_reason = outcome.failure;
  rewriter.finish();
  return report;
}

}  // namespace gpipm::bag
