#include "gpipm_bag/mcap_reader.hpp"

#include <algorithm>
#include <cstring>
#include <queue>
#include <tuple>

#include "data_section_scanner.hpp"
#include "gpipm_bag/crc32.hpp"
#include "gpipm_bag/mcap_error.hpp"
#include "little_endian.hpp"
#include "posix_file.hpp"

namespace gpipm::bag {
namespace {

using detail::load_u64;

std::string hex_bytes(const std::uint8_t* bytes, std::size_t size) {
  static const char* digits = "0123456789abcdef";
  std::string text;
  for (std::size_t i = 0; i < size; ++i) {
    if (i > 0) text += ' ';
    text += digits[bytes[i] >> 4];
    text += digits[bytes[i] & 0xF];
  }
  return text;
}

// Collects what a summary would hold from a full walk of the data section.
class SummaryBuilder : public detail::ScanVisitor {
 public:
  SummaryBuilder(std::map<std::uint16_t, Schema>& schemas, std::map<std::uint16_t, Channel>& channels,
                 Statistics& statistics, std::vector<ChunkIndex>& chunks, std::vector<MetadataIndex>& metadata,
                 std::vector<AttachmentIndex>& attachments, bool collect_definitions)
      : schemas_(schemas),
        channels_(channels),
        statistics_(statistics),
        chunks_(chunks),
        metadata_(metadata),
        attachments_(attachments),
        collect_definitions_(collect_definitions) {}

  void schema(const Schema& schema) override {
    if (collect_definitions_ && schema.id != 0) schemas_.emplace(schema.id, schema);
  }
  void channel(const Channel& channel) override {
    if (collect_definitions_) channels_.emplace(channel.id, channel);
  }
  bool message(const MessageHeader& header, const std::uint8_t*, std::size_t, const RecordView&) override {
    if (statistics_.message_count == 0) {
      statistics_.message_start_time = header.log_time;
      statistics_.message_end_time = header.log_time;
    }
    statistics_.message_start_time = std::min(statistics_.message_start_time, header.log_time);
    statistics_.message_end_time = std::max(statistics_.message_end_time, header.log_time);
    ++statistics_.message_count;
    ++statistics_.channel_message_counts[header.channel_id];
    return true;
  }
  void chunk(const ChunkHeader& header, std::uint64_t offset, std::uint64_t record_size) override {
    ChunkIndex index;
    index.message_start_time = header.message_start_time;
    index.message_end_time = header.message_end_time;
    index.chunk_start_offset = offset;
    index.chunk_length = record_size;
    index.compression = header.compression;
    index.compressed_size = header.records_size;
    index.uncompressed_size = header.uncompressed_size;
    chunks_.push_back(index);
    ++statistics_.chunk_count;
  }
  void metadata(const Metadata& metadata, std::uint64_t offset, std::uint64_t record_size) override {
    metadata_.push_back(MetadataIndex{offset, record_size, metadata.name});
    ++statistics_.metadata_count;
  }
  void attachment(const Attachment& attachment, std::uint64_t offset, std::uint64_t record_size) override {
    attachments_.push_back(AttachmentIndex{offset, record_size, attachment.log_time, attachment.create_time,
                                           attachment.data.size(), attachment.name, attachment.media_type});
    ++statistics_.attachment_count;
  }

 private:
  std::map<std::uint16_t, Schema>& schemas_;
  std::map<std::uint16_t, Channel>& channels_;
  Statistics& statistics_;
  std::vector<ChunkIndex>& chunks_;
  std::vector<MetadataIndex>& metadata_;
  std::vector<AttachmentIndex>& attachments_;
  bool collect_definitions_;
};

}  // namespace

McapReader::McapReader(const std::string& path, McapReaderOptions options) : path_(path), options_(options) {
  file_ = std::make_unique<detail::ReadOnlyFile>(path_);
  read_footer_and_summary();
}

McapReader::~McapReader() = default;

std::uint64_t McapReader::file_size() const { return file_->size(); }

void McapReader::fail(std::uint64_t offset, const std::string& what) const {
  throw McapError(path_ + ": offset " + std::to_string(offset) + ": " + what);
}

void McapReader::read_footer_and_summary() {
  const std::uint64_t size = file_->size();
  const std::string expected_magic = hex_bytes(kMcapMagic.data(), kMcapMagic.size());
  if (size < kMcapMagic.size()) {
    fail(0, "the file is " + std::to_string(size) + " bytes long, too short for the 8-byte MCAP magic");
  }
  std::uint8_t magic[8];
  file_->read_at(0, magic, sizeof magic, "leading magic");
  if (std::memcmp(magic, kMcapMagic.data(), sizeof magic) != 0) {
    fail(0, "wrong magic: expected " + expected_magic + ", found " + hex_bytes(magic, sizeof magic));
  }
  const std::uint64_t minimum = 2 * kMcapMagic.size() + kRecordPrefixSize + kFooterRecordSize;
  if (size < minimum) {
    fail(size, "the file ends after " + std::to_string(size) + " bytes; an MCAP file with a header and a footer needs " +
                   std::to_string(minimum) + " (truncated file? `gpipm bag recover` rebuilds it)");
  }
  file_->read_at(size - kMcapMagic.size(), magic, sizeof magic, "trailing magic");
  if (std::memcmp(magic, kMcapMagic.data(), sizeof magic) != 0) {
    fail(size - kMcapMagic.size(), "trailing magic missing: expected " + expected_magic + ", found " +
                                       hex_bytes(magic, sizeof magic) +
                                       " (the file is truncated or its writer did not close it; "
                                       "`gpipm bag recover` rebuilds it)");
  }
  const std::uint64_t footer_offset = size - kMcapMagic.size() - kFooterRecordSize;
  std::uint8_t footer_bytes[kFooterRecordSize];
  file_->read_at(footer_offset, footer_bytes, sizeof footer_bytes, "footer");
  const std::uint64_t footer_length = load_u64(footer_bytes + 1);
  if (footer_bytes[0] != static_cast<std::uint8_t>(Opcode::footer) || footer_length != kFooterContentSize) {
    fail(footer_offset, "expected a Footer record (opcode 0x02, content length 20), found " +
                            opcode_name(footer_bytes[0]) + " with content length " + std::to_string(footer_length));
  }
  footer_ = parse_footer(RecordView{footer_bytes[0], footer_bytes + kRecordPrefixSize, kFooterContentSize,
                                    footer_offset, false, 0});

  // Header: the first record.
  {
    std::uint8_t prefix[kRecordPrefixSize];
    file_->read_at(kMcapMagic.size(), prefix, sizeof prefix, "header");
    const std::uint64_t length = load_u64(prefix + 1);
    if (prefix[0] != static_cast<std::uint8_t>(Opcode::header)) {
      fail(kMcapMagic.size(), "expected a Header record (opcode 0x01), found " + opcode_name(prefix[0]));
    }
    if (length > footer_offset - kMcapMagic.size() - kRecordPrefixSize) {
      fail(kMcapMagic.size(), "Header record claims a content length of " + std::to_string(length) +
                                  " bytes, past the footer at offset " + std::to_string(footer_offset));
    }
    ByteBuffer content(length);
    file_->read_at(kMcapMagic.size() + kRecordPrefixSize, content.data(), content.size(), "header");
    try {
      header_ = parse_header(RecordView{prefix[0], content.data(), length, kMcapMagic.size(), false, 0});
    } catch (const McapError& error) {
      throw McapError(path_ + ": " + error.what());
    }
  }

  if (footer_.summary_start == 0) {
    if (!options_.scan_data_section) fail(footer_offset, "the file has no summary section (Footer summary_start 0)");
    data_end_limit_ = footer_offset;
    scan_data_section();
    return;
  }
  read_summary(footer_offset);
}

void McapReader::read_summary(std::uint64_t footer_offset) {
  check_summary_bounds(footer_offset);
  const ByteBuffer summary = read_summary_bytes(footer_offset);
  const std::uint64_t offsets_start = footer_.summary_offset_start;
  const bool has_statistics = read_summary_records(summary, offsets_start != 0 ? offsets_start : footer_offset);
  check_channel_schemas();
  has_summary_ = true;
  data_end_limit_ = footer_.summary_start;
  has_statistics_ = has_statistics || options_.scan_data_section;
  if (!has_statistics && options_.scan_data_section) count_statistics_from_data();
}

void McapReader::check_summary_bounds(std::uint64_t footer_offset) const {
  const std::uint64_t summary_start = footer_.summary_start;
  const std::uint64_t first_record_end = kMcapMagic.size() + kRecordPrefixSize;
  if (summary_start < first_record_end || summary_start > footer_offset) {
    fail(footer_offset, "Footer summary_start " + std::to_string(summary_start) + " is outside the file's records [" +
                            std::to_string(first_record_end) + ", " + std::to_string(footer_offset) + "]");
  }
  const std::uint64_t offsets_start = footer_.summary_offset_start;
  if (offsets_start != 0 && (offsets_start < summary_start || offsets_start > footer_offset)) {
    fail(footer_offset, "Footer summary_offset_start " + std::to_string(offsets_start) + " is outside [" +
                            std::to_string(summary_start) + ", " + std::to_string(footer_offset) + "]");
  }
}

// Summary, summary offsets and the footer up to its CRC field: what the summary CRC covers.
ByteBuffer McapReader::read_summary_bytes(std::uint64_t footer_offset) const {
  const std::uint64_t summary_start = footer_.summary_start;
  ByteBuffer summary(footer_offset - summary_start + kRecordPrefixSize + 16);
  file_->read_at(summary_start, summary.data(), summary.size(), "summary section");
  if (options_.verify_crcs && footer_.summary_crc != 0) {
    const std::uint32_t actual = crc32(summary.data(), summary.size());
    if (actual != footer_.summary_crc) {
      fail(footer_offset, "summary CRC mismatch: the footer stores " + std::to_string(footer_.summary_crc) +
                              ", bytes " + std::to_string(summary_start) + ".." +
                              std::to_string(footer_offset + kRecordPrefixSize + 16) + " have " +
                              std::to_string(actual));
    }
  }
  return summary;
}

bool McapReader::read_summary_records(const ByteBuffer& summary, std::uint64_t summary_end) {
  const std::uint64_t summary_start = footer_.summary_start;
  bool has_statistics = false;
  std::uint64_t position = 0;
  while (summary_start + position < summary_end) {
    const std::uint64_t offset = summary_start + position;
    const std::uint64_t available = summary_end - offset;
    if (available < kRecordPrefixSize) {
      fail(offset, "a summary record prefix needs 9 bytes, only " + std::to_string(available) +
                       " remain before offset " + std::to_string(summary_end));
    }
    RecordView record;
    record.opcode = summary[position];
    record.length = load_u64(summary.data() + position + 1);
    record.offset = offset;
    if (record.length > available - kRecordPrefixSize) {
      fail(offset, opcode_name(record.opcode) + " record claims a content length of " + std::to_string(record.length) +
                       " bytes, only " + std::to_string(available - kRecordPrefixSize) + " remain before offset " +
                       std::to_string(summary_end));
    }
    record.content = summary.data() + position + kRecordPrefixSize;
    try {
      has_statistics = apply_summary_record(record) || has_statistics;
    } catch (const McapError& error) {
      throw McapError(path_ + ": " + error.what());
    }
    position += kRecordPrefixSize + record.length;
  }
  return has_statistics;
}

// One summary record into the reader's definitions and indexes; true for a Statistics record.
bool McapReader::apply_summary_record(const RecordView& record) {
  switch (static_cast<Opcode>(record.opcode)) {
    case Opcode::schema: {
      Schema schema = parse_schema(record);
      if (schema.id != 0) schemas_.insert_or_assign(schema.id, std::move(schema));
      return false;
    }
    case Opcode::channel: {
      Channel channel = parse_channel(record);
      channels_.insert_or_assign(channel.id, std::move(channel));
      return false;
    }
    case Opcode::statistics: statistics_ = parse_statistics(record); return true;
    case Opcode::chunk_index: chunk_indexes_.push_back(parse_chunk_index(record)); return false;
    case Opcode::metadata_index: metadata_indexes_.push_back(parse_metadata_index(record)); return false;
    case Opcode::attachment_index: attachment_indexes_.push_back(parse_attachment_index(record)); return false;
    default: return false;
  }
}

void McapReader::check_channel_schemas() const {
  for (const auto& [id, channel] : channels_) {
    if (channel.schema_id != 0 && schemas_.count(channel.schema_id) == 0) {
      fail(footer_.summary_start, "channel " + std::to_string(id) + " ('" + channel.topic + "') refers to schema " +
                                      std::to_string(channel.schema_id) + ", which the summary does not hold");
    }
  }
}

// A summary without Statistics: count from the data itself; the summary's definitions and indexes stay as they are.
void McapReader::count_statistics_from_data() {
  std::vector<ChunkIndex> chunks;
  std::vector<MetadataIndex> metadata;
  std::vector<AttachmentIndex> attachments;
  SummaryBuilder builder(schemas_, channels_, statistics_, chunks, metadata, attachments, false);
  detail::DataSectionScanner scanner(*file_, options_.max_chunk_size, options_.verify_crcs);
  scanner.scan(data_end_limit_, detail::ScanMode::full, detail::OnDamage::raise, builder);
  statistics_.schema_count = static_cast<std::uint16_t>(schemas_.size());
  statistics_.channel_count = static_cast<std::uint32_t>(channels_.size());
}

void McapReader::scan_data_section() {
  SummaryBuilder builder(schemas_, channels_, statistics_, chunk_indexes_, metadata_indexes_, attachment_indexes_,
                         true);
  detail::DataSectionScanner scanner(*file_, options_.max_chunk_size, options_.verify_crcs);
  scanner.scan(data_end_limit_, detail::ScanMode::full, detail::OnDamage::raise, builder);
  statistics_.schema_count = static_cast<std::uint16_t>(schemas_.size());
  statistics_.channel_count = static_cast<std::uint32_t>(channels_.size());
}

std::string McapReader::first_chunk_compression() const {
  return chunk_indexes_.empty() ? std::string() : chunk_indexes_.front().compression;
}

MessageView McapReader::view_of(const MessageHeader& header, const std::uint8_t* data, std::size_t size,
                                const RecordView& where) const {
  const auto channel = channels_.find(header.channel_id);
  if (channel == channels_.end()) {
    throw McapError(path_ + ": " + where.location() + ": message on channel " + std::to_string(header.channel_id) +
                    ", which no Channel record defines");
  }
  MessageView view;
  view.channel = &channel->second;
  if (channel->second.schema_id != 0) {
    const auto schema = schemas_.find(channel->second.schema_id);
    if (schema != schemas_.end()) view.schema = &schema->second;
  }
  view.sequence = header.sequence;
  view.log_time = header.log_time;
  view.publish_time = header.publish_time;
  view.data = data;
  view.size = size;
  return view;
}

std::uint64_t McapReader::read_messages(const std::function<bool(const MessageView&)>& visit, ReadOrder order) const {
  if (order == ReadOrder::log_time) return read_in_log_time_order(visit);

  class Forwarder : public detail::ScanVisitor {
   public:
    Forwarder(const McapReader& reader, const std::function<bool(const MessageView&)>& visit)
        : reader_(reader), visit_(visit) {}
    bool message(const MessageHeader& header, const std::uint8_t* data, std::size_t size,
                 const RecordView& where) override {
      ++count;
      return visit_(reader_.view_of(header, data, size, where));
    }
    std::uint64_t count = 0;

   private:
    const McapReader& reader_;
    const std::function<bool(const MessageView&)>& visit_;
  };
  Forwarder forwarder(*this, visit);
  detail::DataSectionScanner scanner(*file_, options_.max_chunk_size, options_.verify_crcs);
  scanner.scan(data_end_limit_, detail::ScanMode::full, detail::OnDamage::raise, forwarder);
  return forwarder.count;
}

std::uint64_t McapReader::read_in_log_time_order(const std::function<bool(const MessageView&)>& visit) const {
  // Sources of messages in the data section: chunks and messages stored outside chunks.
  struct Source {
    std::uint64_t start_time;
    std::uint64_t offset;
    bool is_chunk;
  };
  class Locator : public detail::ScanVisitor {
   public:
    void chunk(const ChunkHeader& header, std::uint64_t offset, std::uint64_t) override {
      sources.push_back(Source{header.message_start_time, offset, true});
    }
    void unchunked_message(std::uint64_t offset, std::uint64_t log_time) override {
      sources.push_back(Source{log_time, offset, false});
    }
    std::vector<Source> sources;
  };
  detail::DataSectionScanner scanner(*file_, options_.max_chunk_size, options_.verify_crcs);
  Locator locator;
  scanner.scan(data_end_limit_, detail::ScanMode::locate, detail::OnDamage::raise, locator);
  std::vector<Source>& sources = locator.sources;
  std::stable_sort(sources.begin(), sources.end(),
                   [](const Source& a, const Source& b) { return a.start_time < b.start_time; });

  struct Pending {
    std::uint64_t log_time;
    std::uint64_t file_offset;   // of the chunk or message record: ties keep file order
    std::uint64_t inner_offset;  // within the chunk
    MessageHeader header;
    RecordView where;
    std::shared_ptr<const void> storage;  // keeps `where.content` alive
  };
  const auto later = [](const Pending& a, const Pending& b) {
    return std::tie(a.log_time, a.file_offset, a.inner_offset) > std::tie(b.log_time, b.file_offset, b.inner_offset);
  };
  std::priority_queue<Pending, std::vector<Pending>, decltype(later)> pending(later);

  const auto load = [&](const Source& source) {
    if (source.is_chunk) {
      auto chunk = std::make_shared<detail::DecodedChunk>();
      scanner.read_chunk(source.offset, data_end_limit_, *chunk);
      for (const RecordView& entry : chunk->entries) {
        if (entry.opcode != static_cast<std::uint8_t>(Opcode::message)) continue;
        const MessageHeader header = parse_message_header(entry);
        pending.push(Pending{header.log_time, source.offset, entry.offset, header, entry, chunk});
      }
      return;
    }
    std::uint8_t prefix[kRecordPrefixSize];
    file_->read_at(source.offset, prefix, sizeof prefix, "message");
    const std::uint64_t length = load_u64(prefix + 1);  // checked by the locating walk
    auto content = std::make_shared<ByteBuffer>(length);
    file_->read_at(source.offset + kRecordPrefixSize, content->data(), length, "message");
    const RecordView where{prefix[0], content->data(), length, source.offset, false, 0};
    const MessageHeader header = parse_message_header(where);
    pending.push(Pending{header.log_time, source.offset, 0, header, where, content});
  };

  std::uint64_t count = 0;
  std::size_t next = 0;
  while (true) {
    while (next < sources.size() && (pending.empty() || sources[next].start_time <= pending.top().log_time)) {
      load(sources[next++]);
    }
    if (pending.empty()) break;
    const Pending top = pending.top();
    pending.pop();
    ++count;
    const MessageView view = view_of(top.header, top.where.content + kMessageFixedSize,
                                     top.where.length - kMessageFixedSize, top.where);
    if (!visit(view)) break;
  }
  return count;
}

std::vector<Metadata> McapReader::read_metadata() const {
  std::vector<Metadata> result;
  for (const MetadataIndex& index : metadata_indexes_) {
    if (index.length < kRecordPrefixSize || index.offset > data_end_limit_ ||
        index.length > data_end_limit_ - index.offset) {
      fail(index.offset, "Metadata Index '" + index.name + "' points to " + std::to_string(index.length) +
                             " bytes, outside the data section ending at " + std::to_string(data_end_limit_));
    }
    ByteBuffer record(index.length);
    file_->read_at(index.offset, record.data(), record.size(), "metadata");
    if (record[0] != static_cast<std::uint8_t>(Opcode::metadata) ||
        load_u64(record.data() + 1) != index.length - kRecordPrefixSize) {
      fail(index.offset, "Metadata Index '" + index.name + "' does not point to a Metadata record of length " +
                             std::to_string(index.length) + " (found " + opcode_name(record[0]) + ")");
    }
    try {
      result.push_back(parse_metadata(RecordView{record[0], record.data() + kRecordPrefixSize,
                                                 index.length - kRecordPrefixSize, index.offset, false, 0}));
    } catch (const McapError& error) {
      throw McapError(path_ + ": " + error.what());
    }
  }
  return result;
}

std::vector<Attachment> McapReader::read_attachments() const {
  std::vector<Attachment> result;
  for (const AttachmentIndex& index : attachment_indexes_) {
    if (index.length < kRecordPrefixSize || index.offset > data_end_limit_ ||
        index.length > data_end_limit_ - index.offset) {
      fail(index.offset, "Attachment Index '" + index.name + "' points to " + std::to_string(index.length) +
                             " bytes, outside the data section ending at " + std::to_string(data_end_limit_));
    }
    ByteBuffer record(index.length);
    file_->read_at(index.offset, record.data(), record.size(), "attachment");
    if (record[0] != static_cast<std::uint8_t>(Opcode::attachment) ||
        load_u64(record.data() + 1) != index.length - kRecordPrefixSize) {
      fail(index.offset, "Attachment Index '" + index.name + "' does not point to an Attachment record of length " +
                             std::to_string(index.length) + " (found " + opcode_name(record[0]) + ")");
    }
    try {
      result.push_back(parse_attachment(RecordView{record[0], record.data() + kRecordPrefixSize,
                                                   index.length - kRecordPrefixSize, index.offset, false, 0}));
    } catch (const McapError& error) {
      throw McapError(path_ + ": " + error.what());
    }
  }
  return result;
}

}  // namespace gpipm::bag
