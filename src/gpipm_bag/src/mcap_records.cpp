#include "gpipm_bag/mcap_records.hpp"

#include <cstring>

#include "gpipm_bag/crc32.hpp"
#include "gpipm_bag/mcap_error.hpp"

namespace gpipm::bag {
namespace {

// ---- little-endian field writers

void put_u8(ByteBuffer& out, std::uint8_t value) { out.push_back(value); }

template <typename Unsigned>
void put_le(ByteBuffer& out, Unsigned value) {
  for (std::size_t i = 0; i < sizeof(Unsigned); ++i) out.push_back(static_cast<std::uint8_t>(value >> (8 * i)));
}

template <typename Unsigned>
void patch_le(ByteBuffer& out, std::size_t position, Unsigned value) {
  for (std::size_t i = 0; i < sizeof(Unsigned); ++i) out[position + i] = static_cast<std::uint8_t>(value >> (8 * i));
}

void put_raw(ByteBuffer& out, const void* data, std::size_t size) {
  if (size == 0) return;
  const std::size_t at = out.size();
  out.resize(at + size);
  std::memcpy(out.data() + at, data, size);
}

void put_string(ByteBuffer& out, const std::string& text) {
  if (text.size() > 0xFFFFFFFFu) throw McapError("MCAP string longer than 4 GiB cannot be encoded");
  put_le<std::uint32_t>(out, static_cast<std::uint32_t>(text.size()));
  put_raw(out, text.data(), text.size());
}

// Writes a u32 byte-length placeholder; finish_u32_length fills it with the bytes written since.
std::size_t begin_u32_length(ByteBuffer& out) {
  const std::size_t at = out.size();
  put_le<std::uint32_t>(out, 0);
  return at;
}

void finish_u32_length(ByteBuffer& out, std::size_t at) {
  const std::size_t length = out.size() - at - 4;
  if (length > 0xFFFFFFFFu) throw McapError("MCAP array or map longer than 4 GiB cannot be encoded");
  patch_le<std::uint32_t>(out, at, static_cast<std::uint32_t>(length));
}

void put_string_map(ByteBuffer& out, const KeyValueMap& map) {
  const std::size_t at = begin_u32_length(out);
  for (const auto& [key, value] : map) {
    put_string(out, key);
    put_string(out, value);
  }
  finish_u32_length(out, at);
}

template <typename Value>
void put_u16_map(ByteBuffer& out, const std::map<std::uint16_t, Value>& map) {
  const std::size_t at = begin_u32_length(out);
  for (const auto& [key, value] : map) {
    put_le<std::uint16_t>(out, key);
    put_le<Value>(out, value);
  }
  finish_u32_length(out, at);
}

std::size_t begin_record(ByteBuffer& out, Opcode opcode) {
  put_u8(out, static_cast<std::uint8_t>(opcode));
  const std::size_t at = out.size();
  put_le<std::uint64_t>(out, 0);
  return at;
}

void finish_record(ByteBuffer& out, std::size_t length_at) {
  patch_le<std::uint64_t>(out, length_at, static_cast<std::uint64_t>(out.size() - length_at - 8));
}

// ---- bounds-checked field reader over one record's content

class FieldReader {
 public:
  FieldReader(const RecordView& record, const char* record_name)
      : record_(record), name_(record_name), data_(record.content), size_(record.length) {}

  std::uint8_t u8(const char* field) { return read_le<std::uint8_t>(field); }
  std::uint16_t u16(const char* field) { return read_le<std::uint16_t>(field); }
  std::uint32_t u32(const char* field) { return read_le<std::uint32_t>(field); }
  std::uint64_t u64(const char* field) { return read_le<std::uint64_t>(field); }

  std::string string(const char* field) {
    const std::uint32_t length = u32(field);
    need(length, field);
    std::string text(reinterpret_cast<const char*>(data_ + position_), length);
    position_ += length;
    return text;
  }

  std::vector<std::uint8_t> bytes(std::uint64_t length, const char* field) {
    need(length, field);
    std::vector<std::uint8_t> result(data_ + position_, data_ + position_ + length);
    position_ += length;
    return result;
  }

  // Starts a u32-length-prefixed array or map and returns where its content ends.
  std::uint64_t begin_sized(const char* field) {
    const std::uint32_t length = u32(field);
    need(length, field);
    return position_ + length;
  }

  KeyValueMap string_map(const char* field) {
    const std::uint64_t end = begin_sized(field);
    KeyValueMap map;
    while (position_ < end) {
      std::string key = bounded_string(end, field);
      std::string value = bounded_string(end, field);
      map.insert_or_assign(std::move(key), std::move(value));
    }
    return map;
  }

  template <typename Value>
  std::map<std::uint16_t, Value> u16_map(const char* field) {
    const std::uint64_t end = begin_sized(field);
    std::map<std::uint16_t, Value> map;
    while (position_ < end) {
      if (end - position_ < 2 + sizeof(Value)) fail(field, 2 + sizeof(Value), end - position_);
      const std::uint16_t key = u16(field);
      map[key] = read_le<Value>(field);
    }
    return map;
  }

  std::uint64_t position() const { return position_; }
  std::uint64_t remaining() const { return size_ - position_; }

  [[noreturn]] void fail(const char* field, std::uint64_t needed, std::uint64_t available) const {
    throw McapError(record_.location() + ": " + name_ + " record (content length " + std::to_string(size_) +
                    "): field '" + field + "' at content byte " + std::to_string(position_) + " needs " +
                    std::to_string(needed) + " bytes, only " + std::to_string(available) + " remain");
  }

 private:
  void need(std::uint64_t count, const char* field) const {
    if (count > size_ - position_) fail(field, count, size_ - position_);
  }

  // A string inside an enclosing sized field must also stay inside that field.
  std::string bounded_string(std::uint64_t end, const char* field) {
    if (end - position_ < 4) fail(field, 4, end - position_);
    const std::uint32_t length = u32(field);
    if (length > end - position_) fail(field, length, end - position_);
    std::string text(reinterpret_cast<const char*>(data_ + position_), length);
    position_ += length;
    return text;
  }

  template <typename Unsigned>
  Unsigned read_le(const char* field) {
    need(sizeof(Unsigned), field);
    Unsigned value = 0;
    for (std::size_t i = 0; i < sizeof(Unsigned); ++i) {
      value = static_cast<Unsigned>(value | (static_cast<Unsigned>(data_[position_ + i]) << (8 * i)));
    }
    position_ += sizeof(Unsigned);
    return value;
  }

  const RecordView& record_;
  std::string name_;
  const std::uint8_t* data_;
  std::uint64_t size_;
  std::uint64_t position_ = 0;
};

}  // namespace

std::string opcode_name(std::uint8_t opcode) {
  switch (static_cast<Opcode>(opcode)) {
    case Opcode::header: return "Header";
    case Opcode::footer: return "Footer";
    case Opcode::schema: return "Schema";
    case Opcode::channel: return "Channel";
    case Opcode::message: return "Message";
    case Opcode::chunk: return "Chunk";
    case Opcode::message_index: return "Message Index";
    case Opcode::chunk_index: return "Chunk Index";
    case Opcode::attachment: return "Attachment";
    case Opcode::attachment_index: return "Attachment Index";
    case Opcode::statistics: return "Statistics";
    case Opcode::metadata: return "Metadata";
    case Opcode::metadata_index: return "Metadata Index";
    case Opcode::summary_offset: return "Summary Offset";
    case Opcode::data_end: return "Data End";
  }
  static const char* digits = "0123456789abcdef";
  return std::string("opcode 0x") + digits[opcode >> 4] + digits[opcode & 0xF];
}

std::string RecordView::location() const {
  if (!in_chunk) return "offset " + std::to_string(offset);
  return "offset " + std::to_string(offset) + " in the records of the chunk at offset " + std::to_string(chunk_offset);
}

// ---- encoding

void append_magic(ByteBuffer& out) { put_raw(out, kMcapMagic.data(), kMcapMagic.size()); }

void append_record(ByteBuffer& out, const Header& record) {
  const std::size_t at = begin_record(out, Opcode::header);
  put_string(out, record.profile);
  put_string(out, record.library);
  finish_record(out, at);
}

void append_record(ByteBuffer& out, const Footer& record) {
  const std::size_t at = begin_record(out, Opcode::footer);
  put_le(out, record.summary_start);
  put_le(out, record.summary_offset_start);
  put_le(out, record.summary_crc);
  finish_record(out, at);
}

void append_record(ByteBuffer& out, const Schema& record) {
  const std::size_t at = begin_record(out, Opcode::schema);
  put_le(out, record.id);
  put_string(out, record.name);
  put_string(out, record.encoding);
  if (record.data.size() > 0xFFFFFFFFu) throw McapError("schema '" + record.name + "' data longer than 4 GiB");
  put_le<std::uint32_t>(out, static_cast<std::uint32_t>(record.data.size()));
  put_raw(out, record.data.data(), record.data.size());
  finish_record(out, at);
}

void append_record(ByteBuffer& out, const Channel& record) {
  const std::size_t at = begin_record(out, Opcode::channel);
  put_le(out, record.id);
  put_le(out, record.schema_id);
  put_string(out, record.topic);
  put_string(out, record.message_encoding);
  put_string_map(out, record.metadata);
  finish_record(out, at);
}

void append_message_header(ByteBuffer& out, const MessageHeader& header, std::size_t size) {
  const std::size_t at = out.size();
  out.resize(at + kRecordPrefixSize + kMessageFixedSize);
  std::size_t p = at;
  out[p++] = static_cast<std::uint8_t>(Opcode::message);
  patch_le<std::uint64_t>(out, p, kMessageFixedSize + size);
  p += 8;
  patch_le(out, p, header.channel_id);
  p += 2;
  patch_le(out, p, header.sequence);
  p += 4;
  patch_le(out, p, header.log_time);
  p += 8;
  patch_le(out, p, header.publish_time);
}

void append_message(ByteBuffer& out, const MessageHeader& header, const std::uint8_t* data, std::size_t size) {
  append_message_header(out, header, size);
  // insert, not resize + memcpy: the payload is written once, not zeroed first.
  if (size > 0) out.insert(out.end(), data, data + size);
}

void append_record(ByteBuffer& out, const MessageIndex& record) {
  const std::size_t at = begin_record(out, Opcode::message_index);
  put_le(out, record.channel_id);
  const std::size_t array_at = begin_u32_length(out);
  for (const auto& [log_time, offset] : record.records) {
    put_le(out, log_time);
    put_le(out, offset);
  }
  finish_u32_length(out, array_at);
  finish_record(out, at);
}

void append_record(ByteBuffer& out, const ChunkIndex& record) {
  const std::size_t at = begin_record(out, Opcode::chunk_index);
  put_le(out, record.message_start_time);
  put_le(out, record.message_end_time);
  put_le(out, record.chunk_start_offset);
  put_le(out, record.chunk_length);
  put_u16_map(out, record.message_index_offsets);
  put_le(out, record.message_index_length);
  put_string(out, record.compression);
  put_le(out, record.compressed_size);
  put_le(out, record.uncompressed_size);
  finish_record(out, at);
}

void append_record(ByteBuffer& out, const Attachment& record) {
  const std::size_t at = begin_record(out, Opcode::attachment);
  const std::size_t fields_start = out.size();
  put_le(out, record.log_time);
  put_le(out, record.create_time);
  put_string(out, record.name);
  put_string(out, record.media_type);
  put_le<std::uint64_t>(out, record.data.size());
  put_raw(out, record.data.data(), record.data.size());
  put_le(out, crc32(out.data() + fields_start, out.size() - fields_start));
  finish_record(out, at);
}

void append_record(ByteBuffer& out, const AttachmentIndex& record) {
  const std::size_t at = begin_record(out, Opcode::attachment_index);
  put_le(out, record.offset);
  put_le(out, record.length);
  put_le(out, record.log_time);
  put_le(out, record.create_time);
  put_le(out, record.data_size);
  put_string(out, record.name);
  put_string(out, record.media_type);
  finish_record(out, at);
}

void append_record(ByteBuffer& out, const Statistics& record) {
  const std::size_t at = begin_record(out, Opcode::statistics);
  put_le(out, record.message_count);
  put_le(out, record.schema_count);
  put_le(out, record.channel_count);
  put_le(out, record.attachment_count);
  put_le(out, record.metadata_count);
  put_le(out, record.chunk_count);
  put_le(out, record.message_start_time);
  put_le(out, record.message_end_time);
  put_u16_map(out, record.channel_message_counts);
  finish_record(out, at);
}

void append_record(ByteBuffer& out, const Metadata& record) {
  const std::size_t at = begin_record(out, Opcode::metadata);
  put_string(out, record.name);
  put_string_map(out, record.metadata);
  finish_record(out, at);
}

void append_record(ByteBuffer& out, const MetadataIndex& record) {
  const std::size_t at = begin_record(out, Opcode::metadata_index);
  put_le(out, record.offset);
  put_le(out, record.length);
  put_string(out, record.name);
  finish_record(out, at);
}

void append_record(ByteBuffer& out, const SummaryOffset& record) {
  const std::size_t at = begin_record(out, Opcode::summary_offset);
  put_u8(out, record.group_opcode);
  put_le(out, record.group_start);
  put_le(out, record.group_length);
  finish_record(out, at);
}

void append_record(ByteBuffer& out, const DataEnd& record) {
  const std::size_t at = begin_record(out, Opcode::data_end);
  put_le(out, record.data_section_crc);
  finish_record(out, at);
}

void append_chunk_prefix(ByteBuffer& out, const ChunkHeader& header) {
  put_u8(out, static_cast<std::uint8_t>(Opcode::chunk));
  const std::uint64_t content_length = 8 + 8 + 8 + 4 + 4 + header.compression.size() + 8 + header.records_size;
  put_le(out, content_length);
  put_le(out, header.message_start_time);
  put_le(out, header.message_end_time);
  put_le(out, header.uncompressed_size);
  put_le(out, header.uncompressed_crc);
  put_string(out, header.compression);
  put_le(out, header.records_size);
}

// ---- decoding

Header parse_header(const RecordView& record) {
  FieldReader in(record, "Header");
  Header header;
  header.profile = in.string("profile");
  header.library = in.string("library");
  return header;
}

Footer parse_footer(const RecordView& record) {
  FieldReader in(record, "Footer");
  Footer footer;
  footer.summary_start = in.u64("summary_start");
  footer.summary_offset_start = in.u64("summary_offset_start");
  footer.summary_crc = in.u32("summary_crc");
  return footer;
}

Schema parse_schema(const RecordView& record) {
  FieldReader in(record, "Schema");
  Schema schema;
  schema.id = in.u16("id");
  schema.name = in.string("name");
  schema.encoding = in.string("encoding");
  const std::uint32_t size = in.u32("data");
  schema.data = in.bytes(size, "data");
  return schema;
}

Channel parse_channel(const RecordView& record) {
  FieldReader in(record, "Channel");
  Channel channel;
  channel.id = in.u16("id");
  channel.schema_id = in.u16("schema_id");
  channel.topic = in.string("topic");
  channel.message_encoding = in.string("message_encoding");
  channel.metadata = in.string_map("metadata");
  return channel;
}

MessageHeader parse_message_header(const RecordView& record) {
  FieldReader in(record, "Message");
  MessageHeader header;
  header.channel_id = in.u16("channel_id");
  header.sequence = in.u32("sequence");
  header.log_time = in.u64("log_time");
  header.publish_time = in.u64("publish_time");
  return header;
}

ChunkHeader parse_chunk_header(const RecordView& record) {
  FieldReader in(record, "Chunk");
  ChunkHeader header;
  header.message_start_time = in.u64("message_start_time");
  header.message_end_time = in.u64("message_end_time");
  header.uncompressed_size = in.u64("uncompressed_size");
  header.uncompressed_crc = in.u32("uncompressed_crc");
  header.compression = in.string("compression");
  header.records_size = in.u64("records");
  if (header.records_size > in.remaining()) in.fail("records", header.records_size, in.remaining());
  header.records_content_offset = in.position();
  return header;
}

MessageIndex parse_message_index(const RecordView& record) {
  FieldReader in(record, "Message Index");
  MessageIndex index;
  index.channel_id = in.u16("channel_id");
  const std::uint64_t end = in.begin_sized("records");
  if ((end - in.position()) % 16 != 0) in.fail("records", (end - in.position() + 15) / 16 * 16, end - in.position());
  index.records.reserve((end - in.position()) / 16);
  while (in.position() < end) {
    const std::uint64_t log_time = in.u64("records");
    const std::uint64_t offset = in.u64("records");
    index.records.emplace_back(log_time, offset);
  }
  return index;
}

ChunkIndex parse_chunk_index(const RecordView& record) {
  FieldReader in(record, "Chunk Index");
  ChunkIndex index;
  index.message_start_time = in.u64("message_start_time");
  index.message_end_time = in.u64("message_end_time");
  index.chunk_start_offset = in.u64("chunk_start_offset");
  index.chunk_length = in.u64("chunk_length");
  index.message_index_offsets = in.u16_map<std::uint64_t>("message_index_offsets");
  index.message_index_length = in.u64("message_index_length");
  index.compression = in.string("compression");
  index.compressed_size = in.u64("compressed_size");
  index.uncompressed_size = in.u64("uncompressed_size");
  return index;
}

Attachment parse_attachment(const RecordView& record) {
  FieldReader in(record, "Attachment");
  Attachment attachment;
  attachment.log_time = in.u64("log_time");
  attachment.create_time = in.u64("create_time");
  attachment.name = in.string("name");
  attachment.media_type = in.string("media_type");
  const std::uint64_t size = in.u64("data");
  attachment.data = in.bytes(size, "data");
  const std::uint64_t crc_covered = in.position();
  attachment.crc = in.u32("crc");
  if (attachment.crc != 0) {
    const std::uint32_t actual = crc32(record.content, crc_covered);
    if (actual != attachment.crc) {
      throw McapError(record.location() + ": Attachment '" + attachment.name + "' CRC mismatch: stored " +
                      std::to_string(attachment.crc) + ", computed " + std::to_string(actual));
    }
  }
  return attachment;
}

AttachmentIndex parse_attachment_index(const RecordView& record) {
  FieldReader in(record, "Attachment Index");
  AttachmentIndex index;
  index.offset = in.u64("offset");
  index.length = in.u64("length");
  index.log_time = in.u64("log_time");
  index.create_time = in.u64("create_time");
  index.data_size = in.u64("data_size");
  index.name = in.string("name");
  index.media_type = in.string("media_type");
  return index;
}

Statistics parse_statistics(const RecordView& record) {
  FieldReader in(record, "Statistics");
  Statistics statistics;
  statistics.message_count = in.u64("message_count");
  statistics.schema_count = in.u16("schema_count");
  statistics.channel_count = in.u32("channel_count");
  statistics.attachment_count = in.u32("attachment_count");
  statistics.metadata_count = in.u32("metadata_count");
  statistics.chunk_count = in.u32("chunk_count");
  statistics.message_start_time = in.u64("message_start_time");
  statistics.message_end_time = in.u64("message_end_time");
  statistics.channel_message_counts = in.u16_map<std::uint64_t>("channel_message_counts");
  return statistics;
}

Metadata parse_metadata(const RecordView& record) {
  FieldReader in(record, "Metadata");
  Metadata metadata;
  metadata.name = in.string("name");
  metadata.metadata = in.string_map("metadata");
  return metadata;
}

MetadataIndex parse_metadata_index(const RecordView& record) {
  FieldReader in(record, "Metadata Index");
  MetadataIndex index;
  index.offset = in.u64("offset");
  index.length = in.u64("length");
  index.name = in.string("name");
  return index;
}

SummaryOffset parse_summary_offset(const RecordView& record) {
  FieldReader in(record, "Summary Offset");
  SummaryOffset offset;
  offset.group_opcode = in.u8("group_opcode");
  offset.group_start = in.u64("group_start");
  offset.group_length = in.u64("group_length");
  return offset;
}

DataEnd parse_data_end(const RecordView& record) {
  FieldReader in(record, "Data End");
  DataEnd end;
  end.data_section_crc = in.u32("data_section_crc");
  return end;
}

bool operator==(const Schema& a, const Schema& b) {
  return a.id == b.id && a.name == b.name && a.encoding == b.encoding && a.data == b.data;
}

bool operator==(const Channel& a, const Channel& b) {
  return a.id == b.id && a.schema_id == b.schema_id && a.topic == b.topic &&
         a.message_encoding == b.message_encoding && a.metadata == b.metadata;
}

}  // namespace gpipm::bag
