#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "gpipm_bag/mcap_records.hpp"

namespace gpipm::bag {

namespace detail {
class ReadOnlyFile;
}

struct McapReaderOptions {
  // Check chunk, data section and summary CRCs (when the file stores them, i.e. nonzero).
  bool verify_crcs = true;
  // Chunks claiming more uncompressed bytes are rejected before anything is allocated.
  std::uint64_t max_chunk_size = std::uint64_t{1} << 30;
  // False: only the footer, the header and the summary section are read, never the data section
  // (recover uses the summary to find the chunks past damage). A file without a summary then throws,
  // and statistics() stays empty when the summary holds none (has_statistics()).
  bool scan_data_section = true;
};

// One message as the reader hands it out; `data` stays valid only during the callback.
struct MessageView {
  const Channel* channel = nullptr;  // never null
  const Schema* schema = nullptr;    // null when the channel has no schema (schema id 0)
  std::uint32_t sequence = 0;
  std::uint64_t log_time = 0;
  std::uint64_t publish_time = 0;
  const std::uint8_t* data = nullptr;
  std::size_t size = 0;
};

enum class ReadOrder {
  file,      // as stored; checks the data section CRC at the end
  log_time,  // ascending log time (ties in file order), merging chunks as needed
};

// Reads an MCAP file. The constructor validates both magics and the footer, reads the summary
// (checking its CRC) or, when the file has none, scans the data section to build the same
// information. Every malformed input throws McapError naming the file, the byte offset and what
// was expected there. The reader does not modify state while reading messages, so one reader can
// serve several sequential reads.
class McapReader {
 public:
  explicit McapReader(const std::string& path, McapReaderOptions options = {});
  ~McapReader();
  McapReader(const McapReader&) = delete;
  McapReader& operator=(const McapReader&) = delete;

  const std::string& path() const { return path_; }
  std::uint64_t file_size() const;
  const Header& header() const { return header_; }
  const Footer& footer() const { return footer_; }
  // True when schemas, channels, statistics and indexes came from the file's summary section.
  bool has_summary() const { return has_summary_; }
  // False only when the summary holds no Statistics record and scan_data_section was false.
  bool has_statistics() const { return has_statistics_; }

  const std::map<std::uint16_t, Schema>& schemas() const { return schemas_; }
  const std::map<std::uint16_t, Channel>& channels() const { return channels_; }
  const Statistics& statistics() const { return statistics_; }
  const std::vector<ChunkIndex>& chunk_indexes() const { return chunk_indexes_; }
  const std::vector<MetadataIndex>& metadata_indexes() const { return metadata_indexes_; }
  const std::vector<AttachmentIndex>& attachment_indexes() const { return attachment_indexes_; }
  // The compression of the first chunk ("" if uncompressed or no chunks).
  std::string first_chunk_compression() const;

  // Reads every Metadata / Attachment record (via their indexes).
  std::vector<Metadata> read_metadata() const;
  std::vector<Attachment> read_attachments() const;

  // Calls `visit` for each message until it returns false; returns the number of messages visited.
  std::uint64_t read_messages(const std::function<bool(const MessageView&)>& visit,
                              ReadOrder order = ReadOrder::file) const;

 private:
  void read_footer_and_summary();
  // The summary section, in stages: where it lies, its bytes (CRC checked), its records, their consistency.
  void read_summary(std::uint64_t footer_offset);
  void check_summary_bounds(std::uint64_t footer_offset) const;
  ByteBuffer read_summary_bytes(std::uint64_t footer_offset) const;
  // Returns whether a Statistics record was among them.
  bool read_summary_records(const ByteBuffer& summary, std::uint64_t summary_end);
  bool apply_summary_record(const RecordView& record);
  void check_channel_schemas() const;
  void count_statistics_from_data();
  void scan_data_section();
  MessageView view_of(const MessageHeader& header, const std::uint8_t* data, std::size_t size,
                      const RecordView& where) const;
  std::uint64_t read_in_log_time_order(const std::function<bool(const MessageView&)>& visit) const;
  [[noreturn]] void fail(std::uint64_t offset, const std::string& what) const;

  std::string path_;
  McapReaderOptions options_;
  std::unique_ptr<detail::ReadOnlyFile> file_;
  Header header_;
  Footer footer_;
  bool has_summary_ = false;
  bool has_statistics_ = true;
  // End of the data section: where the summary starts, or the footer when there is no summary.
  std::uint64_t data_end_limit_ = 0;
  std::map<std::uint16_t, Schema> schemas_;
  std::map<std::uint16_t, Channel> channels_;
  Statistics statistics_;
  std::vector<ChunkIndex> chunk_indexes_;
  std::vector<MetadataIndex> metadata_indexes_;
  std::vector<AttachmentIndex> attachment_indexes_;
};

}  // namespace gpipm::bag
