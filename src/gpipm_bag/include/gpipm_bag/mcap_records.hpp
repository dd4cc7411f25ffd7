#pragma once

// MCAP records (https://mcap.dev/spec, major version 0): their fields, their little-endian encoding
// and bounds-checked decoding. Records are <opcode u8><content length u64><content>.

#include <array>
#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace gpipm::bag {

inline constexpr std::array<std::uint8_t, 8> kMcapMagic = {0x89, 'M', 'C', 'A', 'P', 0x30, '\r', '\n'};
// Opcode byte plus the u64 content length.
inline constexpr std::size_t kRecordPrefixSize = 9;
// Footer content: summary_start u64, summary_offset_start u64, summary_crc u32.
inline constexpr std::size_t kFooterContentSize = 20;
inline constexpr std::size_t kFooterRecordSize = kRecordPrefixSize + kFooterContentSize;
// Message content before the payload: channel_id u16, sequence u32, log_time u64, publish_time u64.
inline constexpr std::size_t kMessageFixedSize = 22;

enum class Opcode : std::uint8_t {
  header = 0x01,
  footer = 0x02,
  schema = 0x03,
  channel = 0x04,
  message = 0x05,
  chunk = 0x06,
  message_index = 0x07,
  chunk_index = 0x08,
  attachment = 0x09,
  attachment_index = 0x0A,
  statistics = 0x0B,
  metadata = 0x0C,
  metadata_index = 0x0D,
  summary_offset = 0x0E,
  data_end = 0x0F,
};

// "Schema", "Chunk Index", ... or "opcode 0x42" for opcodes the spec does not define.
std::string opcode_name(std::uint8_t opcode);

using KeyValueMap = std::map<std::string, std::string>;

struct Header {
  std::string profile;
  std::string library;
};

struct Footer {
  std::uint64_t summary_start = 0;
  std::uint64_t summary_offset_start = 0;
  std::uint32_t summary_crc = 0;
};

struct Schema {
  std::uint16_t id = 0;
  std::string name;
  std::string encoding;
  std::vector<std::uint8_t> data;
};

struct Channel {
  std::uint16_t id = 0;
  std::uint16_t schema_id = 0;
  std::string topic;
  std::string message_encoding;
  KeyValueMap metadata;
};

// A message's fixed fields; the payload travels separately so it is never copied for parsing.
struct MessageHeader {
  std::uint16_t channel_id = 0;
  std::uint32_t sequence = 0;
  std::uint64_t log_time = 0;
  std::uint64_t publish_time = 0;
};

// A chunk's fields before its records; records_size is the stored (possibly compressed) size.
struct ChunkHeader {
  std::uint64_t message_start_time = 0;
  std::uint64_t message_end_time = 0;
  std::uint64_t uncompressed_size = 0;
  std::uint32_t uncompressed_crc = 0;
  std::string compression;
  std::uint64_t records_size = 0;
  // Set by parse_chunk_header: where the records start within the chunk record's content.
  std::uint64_t records_content_offset = 0;
};

struct MessageIndex {
  std::uint16_t channel_id = 0;
  // (log_time, offset of the message record from the start of the uncompressed chunk records)
  std::vector<std::pair<std::uint64_t, std::uint64_t>> records;
};

struct ChunkIndex {
  std::uint64_t message_start_time = 0;
  std::uint64_t message_end_time = 0;
  std::uint64_t chunk_start_offset = 0;
  std::uint64_t chunk_length = 0;
  std::map<std::uint16_t, std::uint64_t> message_index_offsets;
  std::uint64_t message_index_length = 0;
  std::string compression;
  std::uint64_t compressed_size = 0;
  std::uint64_t uncompressed_size = 0;
};

struct Attachment {
  std::uint64_t log_time = 0;
  std::uint64_t create_time = 0;
  std::string name;
  std::string media_type;
  std::vector<std::uint8_t> data;
  std::uint32_t crc = 0;  // of all preceding fields; 0 means "not computed"
};

struct AttachmentIndex {
  std::uint64_t offset = 0;
  std::uint64_t length = 0;
  std::uint64_t log_time = 0;
  std::uint64_t create_time = 0;
  std::uint64_t data_size = 0;
  std::string name;
  std::string media_type;
};

struct Statistics {
  std::uint64_t message_count = 0;
  std::uint16_t schema_count = 0;
  std::uint32_t channel_count = 0;
  std::uint32_t attachment_count = 0;
  std::uint32_t metadata_count = 0;
  std::uint32_t chunk_count = 0;
  std::uint64_t message_start_time = 0;
  std::uint64_t message_end_time = 0;
  std::map<std::uint16_t, std::uint64_t> channel_message_counts;
};

struct Metadata {
  std::string name;
  KeyValueMap metadata;
};

struct MetadataIndex {
  std::uint64_t offset = 0;
  std::uint64_t length = 0;
  std::string name;
};

struct SummaryOffset {
  std::uint8_t group_opcode = 0;
  std::uint64_t group_start = 0;
  std::uint64_t group_length = 0;
};

struct DataEnd {
  std::uint32_t data_section_crc = 0;
};

// ---- Encoding: each function appends one complete record (prefix included) to `out`.
using ByteBuffer = std::vector<std::uint8_t>;
void append_magic(ByteBuffer& out);
void append_record(ByteBuffer& out, const Header& record);
void append_record(ByteBuffer& out, const Footer& record);
void append_record(ByteBuffer& out, const Schema& record);
void append_record(ByteBuffer& out, const Channel& record);
void append_message(ByteBuffer& out, const MessageHeader& header, const std::uint8_t* data, std::size_t size);
// The Message record without its payload: opcode, length (counting `size` payload bytes) and fixed fields.
void append_message_header(ByteBuffer& out, const MessageHeader& header, std::size_t size);
void append_record(ByteBuffer& out, const MessageIndex& record);
void append_record(ByteBuffer& out, const ChunkIndex& record);
// The attachment's crc field is computed here (the value in `record` is ignored).
void append_record(ByteBuffer& out, const Attachment& record);
void append_record(ByteBuffer& out, const AttachmentIndex& record);
void append_record(ByteBuffer& out, const Statistics& record);
void append_record(ByteBuffer& out, const Metadata& record);
void append_record(ByteBuffer& out, const MetadataIndex& record);
void append_record(ByteBuffer& out, const SummaryOffset& record);
void append_record(ByteBuffer& out, const DataEnd& record);
// Appends a chunk's prefix and fields up to and including the records length; the header's
// records_size (stored) bytes must follow.
void append_chunk_prefix(ByteBuffer& out, const ChunkHeader& header);

// ---- Decoding.
// One record as found in a file or in a chunk's records. `offset` is where the opcode is: in the
// file, or inside the uncompressed records of the chunk that starts at `chunk_offset`.
struct RecordView {
  std::uint8_t opcode = 0;
  const std::uint8_t* content = nullptr;
  std::uint64_t length = 0;
  std::uint64_t offset = 0;
  bool in_chunk = false;
  std::uint64_t chunk_offset = 0;

  // "offset 123" or "offset 45 in the records of the chunk at offset 678", for error messages.
  std::string location() const;
};

// Each parser checks every field against the record's length and throws McapError naming the
// record's location, the field and the sizes when the record is too short.
Header parse_header(const RecordView& record);
Footer parse_footer(const RecordView& record);
Schema parse_schema(const RecordView& record);
Channel parse_channel(const RecordView& record);
// The payload is [content + kMessageFixedSize, content + length).
MessageHeader parse_message_header(const RecordView& record);
// The records are [content + records_content_offset, + records_size).
ChunkHeader parse_chunk_header(const RecordView& record);
MessageIndex parse_message_index(const RecordView& record);
ChunkIndex parse_chunk_index(const RecordView& record);
Attachment parse_attachment(const RecordView& record);
AttachmentIndex parse_attachment_index(const RecordView& record);
Statistics parse_statistics(const RecordView& record);
Metadata parse_metadata(const RecordView& record);
MetadataIndex parse_metadata_index(const RecordView& record);
SummaryOffset parse_summary_offset(const RecordView& record);
DataEnd parse_data_end(const RecordView& record);

bool operator==(const Schema& a, const Schema& b);
bool operator==(const Channel& a, const Channel& b);

}  // namespace gpipm::bag
