#include "data_section_scanner.hpp"

#include <algorithm>
#include <cstring>
#include <exception>

#include "gpipm_bag/mcap_error.hpp"
#include "little_endian.hpp"

namespace gpipm::bag::detail {
namespace {

// The record parsers name the offset, not the file: errors get the path in front.
template <typename Parse>
auto with_path(const std::string& path, Parse&& parse) {
  try {
    return parse();
  } catch (const McapError& error) {
    throw McapError(path + ": " + error.what());
  }
}

bool is(std::uint8_t opcode, Opcode expected) { return opcode == static_cast<std::uint8_t>(expected); }

// A Chunk's fields besides the compression name and the records: three u64 times and sizes, the u32
// CRC, the name's u32 length and the u64 records length; the name starts after the first five.
constexpr std::uint64_t kChunkFixedSize = 8 + 8 + 8 + 4 + 4 + 8;
constexpr std::uint64_t kChunkNameOffset = 8 + 8 + 8 + 4 + 4;

}  // namespace

struct DataSectionScanner::Walk {
  std::uint64_t offset = 0;
  std::uint64_t end = 0;
  ScanMode mode = ScanMode::full;
  OnDamage on_damage = OnDamage::raise;
  bool expect_header = true;   // the first record must be the Header
  bool check_data_crc = true;  // only a walk from the magic has seen every byte the CRC covers
  Crc32 data_crc;
  ScanOutcome outcome;
};

// One record read and checked, ready for the visitor. Which fields are set depends on the opcode.
struct DataSectionScanner::Parsed {
  std::uint8_t opcode = 0;
  std::uint64_t offset = 0;
  std::uint64_t size = 0;  // prefix included
  bool full = true;
  RecordView view;  // full walks: the content (in content_)
  Header header;
  Schema schema;
  Channel channel;
  Metadata metadata;
  Attachment attachment;
  MessageHeader message;     // full walks
  ChunkHeader chunk_header;  // locating walks (full walks decode into chunk_)
  std::uint64_t log_time = 0;  // locating walks: an unchunked message's
};

DataSectionScanner::DataSectionScanner(const ReadOnlyFile& file, std::uint64_t max_chunk_size, bool verify_crcs)
    : file_(file), max_chunk_size_(max_chunk_size), verify_crcs_(verify_crcs) {}

DataSectionScanner::~DataSectionScanner() = default;

void DataSectionScanner::fail_at(std::uint64_t offset, const std::string& what) const {
  throw McapError(file_.path() + ": offset " + std::to_string(offset) + ": " + what);
}

void DataSectionScanner::read_prefix(std::uint64_t offset, std::uint64_t end, std::uint8_t& opcode,
                                     std::uint64_t& length) {
  if (offset > end || end - offset < kRecordPrefixSize) {
    fail_at(offset, "a record prefix needs " + std::to_string(kRecordPrefixSize) + " bytes but the data section ends at " +
                        std::to_string(end) + " (truncated file?)");
  }
  std::uint8_t prefix[kRecordPrefixSize];
  file_.read_at(offset, prefix, sizeof prefix, "record prefix");
  opcode = prefix[0];
  length = load_u64(prefix + 1);
  const std::uint64_t available = end - offset - kRecordPrefixSize;
  if (length > available) {
    fail_at(offset, opcode_name(opcode) + " record claims a content length of " + std::to_string(length) +
                        " bytes but only " + std::to_string(available) + " remain before offset " +
                        std::to_string(end) + " (truncated or corrupt file)");
  }
}

void DataSectionScanner::read_content(std::uint64_t offset, std::uint64_t length, ByteBuffer& out, const char* what) {
  out.resize(length);
  if (length > 0) file_.read_at(offset, out.data(), length, what);
}

void DataSectionScanner::decode_chunk_content(const RecordView& record, DecodedChunk& out) {
  const std::string where = file_.path() + ": " + record.location() + ": Chunk";
  out.header = with_path(file_.path(), [&] { return parse_chunk_header(record); });
  const ChunkHeader& header = out.header;
  const Compression compression = compression_from_name(header.compression, where);
  if (header.uncompressed_size > max_chunk_size_) {
    throw McapError(where + " claims an uncompressed size of " + std::to_string(header.uncompressed_size) +
                    " bytes, more than the reader's limit of " + std::to_string(max_chunk_size_));
  }
  const std::uint8_t* stored = record.content + header.records_content_offset;
  // The claimed size is checked against what the stored bytes can hold before it is allocated.
  check_claimed_size(compression, stored, header.records_size, header.uncompressed_size, where);
  out.records.resize(header.uncompressed_size);
  decompressor_.decompress(compression, stored, header.records_size, out.records.data(), out.records.size(), where);
  if (verify_crcs_ && header.uncompressed_crc != 0) {
    const std::uint32_t actual = crc32(out.records.data(), out.records.size());
    if (actual != header.uncompressed_crc) {
      throw McapError(where + " CRC mismatch: the chunk stores " + std::to_string(header.uncompressed_crc) +
                      ", its uncompressed records have " + std::to_string(actual));
    }
  }
  frame_chunk_records(record, out);
}

// Frames every inner record (and parses the definitions and message headers) now, so that visiting
// cannot fail.
void DataSectionScanner::frame_chunk_records(const RecordView& record, DecodedChunk& out) {
  out.entries.clear();
  std::uint64_t position = 0;
  const std::uint64_t size = out.records.size();
  while (position < size) {
    RecordView inner;
    inner.in_chunk = true;
    inner.chunk_offset = record.offset;
    inner.offset = position;
    if (size - position < kRecordPrefixSize) {
      throw McapError(file_.path() + ": " + inner.location() + ": a record prefix needs 9 bytes, only " +
                      std::to_string(size - position) + " remain in the chunk");
    }
    inner.opcode = out.records[position];
    inner.length = load_u64(out.records.data() + position + 1);
    const std::uint64_t available = size - position - kRecordPrefixSize;
    if (inner.length > available) {
      throw McapError(file_.path() + ": " + inner.location() + ": " + opcode_name(inner.opcode) +
                      " record claims a content length of " + std::to_string(inner.length) + " bytes, only " +
                      std::to_string(available) + " remain in the chunk");
    }
    inner.content = out.records.data() + position + kRecordPrefixSize;
    with_path(file_.path(), [&] {
      if (is(inner.opcode, Opcode::schema)) parse_schema(inner);
      if (is(inner.opcode, Opcode::channel)) parse_channel(inner);
      if (is(inner.opcode, Opcode::message)) parse_message_header(inner);
      return 0;
    });
    out.entries.push_back(inner);
    position += kRecordPrefixSize + inner.length;
  }
}

void DataSectionScanner::check_claimed_size(Compression compression, const std::uint8_t* stored, std::uint64_t size,
                                            std::uint64_t claimed, const std::string& where) {
  if (compression == Compression::none) {
    if (claimed != size) {
      throw McapError(where + " is uncompressed but claims " + std::to_string(claimed) + " uncompressed bytes for " +
                      std::to_string(size) + " stored bytes");
    }
    return;
  }
  // Upper bounds of the formats' compression ratios: lz4 cannot beat ~255:1; zstd's densest block
  // (RLE) stores 128 KiB in 4 bytes.
  const std::uint64_t ratio = compression == Compression::lz4 ? 256 : 32768;
  if (claimed > size * ratio + 4096) {
    throw McapError(where + " claims " + std::to_string(claimed) + " uncompressed bytes from " + std::to_string(size) +
                    " " + std::string(compression_name(compression)) + " bytes, more than the format can encode");
  }
  const std::uint64_t framed = frame_content_size(compression, stored, size);
  if (framed != kUnknownContentSize && framed != claimed) {
    throw McapError(where + " claims " + std::to_string(claimed) + " uncompressed bytes but its " +
                    std::string(compression_name(compression)) + " frame holds " + std::to_string(framed));
  }
}

void DataSectionScanner::read_chunk(std::uint64_t offset, std::uint64_t end, DecodedChunk& out) {
  std::uint8_t opcode = 0;
  std::uint64_t length = 0;
  read_prefix(offset, end, opcode, length);
  if (!is(opcode, Opcode::chunk)) fail_at(offset, "expected a Chunk record, found " + opcode_name(opcode));
  read_content(offset + kRecordPrefixSize, length, content_, "chunk");
  RecordView record{opcode, content_.data(), length, offset, false, 0};
  decode_chunk_content(record, out);
}

std::optional<std::uint64_t> DataSectionScanner::find_chunk(std::uint64_t from, std::uint64_t end) {
  // Cheap tests first (opcode, a length that fits, a known compression whose records fill the
  // record), then the full decode and CRC check for the few candidates left.
  const auto plausible = [&](std::uint64_t at) {
    std::uint8_t fixed[kRecordPrefixSize + kChunkFixedSize + 4];
    if (at > end || end - at < kRecordPrefixSize + kChunkFixedSize) return false;
    file_.read_at(at, fixed, kRecordPrefixSize + kChunkNameOffset, "chunk candidate");
    const std::uint64_t length = load_u64(fixed + 1);
    const std::uint32_t name_length = load_u32(fixed + kRecordPrefixSize + kChunkNameOffset - 4);
    if (length > end - at - kRecordPrefixSize || length < kChunkFixedSize + name_length || name_length > 4) {
      return false;
    }
    std::uint8_t* rest = fixed + kRecordPrefixSize + kChunkNameOffset;
    file_.read_at(at + kRecordPrefixSize + kChunkNameOffset, rest, name_length + 8, "chunk candidate");
    const std::string name(reinterpret_cast<const char*>(rest), name_length);
    const bool known = name.empty() || name == "zstd" || name == "lz4";
    return known && load_u64(rest + name_length) == length - kChunkFixedSize - name_length;
  };
  constexpr std::uint64_t kWindow = 1 << 16;
  ByteBuffer window;
  DecodedChunk candidate;
  for (std::uint64_t base = from; base < end; base += kWindow) {
    window.resize(static_cast<std::size_t>(std::min(kWindow, end - base)));
    file_.read_at(base, window.data(), window.size(), "data section");
    for (std::size_t i = 0; i < window.size(); ++i) {
      if (!is(window[i], Opcode::chunk) || !plausible(base + i)) continue;
      try {
        read_chunk(base + i, end, candidate);
        return base + i;
      } catch (const std::exception&) {
        // not a chunk after all
      }
    }
  }
  return std::nullopt;
}

void DataSectionScanner::read_whole(Walk& walk, RecordView& view, const char* what) {
  read_content(view.offset + kRecordPrefixSize, view.length, content_, what);
  view.content = content_.data();
  if (walk.mode != ScanMode::full) return;
  std::uint8_t prefix[kRecordPrefixSize];
  prefix[0] = view.opcode;
  for (int i = 0; i < 8; ++i) prefix[1 + i] = static_cast<std::uint8_t>(view.length >> (8 * i));
  walk.data_crc.update(prefix, sizeof prefix);
  walk.data_crc.update(content_.data(), content_.size());
}

void DataSectionScanner::check_magic(Walk& walk) {
  std::uint8_t magic[8];
  file_.read_at(0, magic, sizeof magic, "leading magic");
  if (std::memcmp(magic, kMcapMagic.data(), sizeof magic) != 0) fail_at(0, "not an MCAP file (wrong magic)");
  walk.data_crc.update(magic, sizeof magic);
}

void DataSectionScanner::check_data_end(const Walk& walk, const RecordView& view, std::uint32_t computed) {
  const DataEnd data_end = with_path(file_.path(), [&] { return parse_data_end(view); });
  if (walk.mode == ScanMode::full && walk.check_data_crc && verify_crcs_ && data_end.data_section_crc != 0 &&
      data_end.data_section_crc != computed) {
    fail_at(view.offset, "data section CRC mismatch: Data End stores " + std::to_string(data_end.data_section_crc) +
                             ", the data section has " + std::to_string(computed));
  }
}

DataSectionScanner::Parsed DataSectionScanner::parse_record(Walk& walk, std::uint8_t opcode, std::uint64_t length) {
  Parsed p;
  p.opcode = opcode;
  p.offset = walk.offset;
  p.size = kRecordPrefixSize + length;
  p.full = walk.mode == ScanMode::full;
  p.view = RecordView{opcode, nullptr, length, walk.offset, false, 0};
  RecordView& view = p.view;
  const std::string& path = file_.path();
  if (walk.expect_header) {
    walk.expect_header = false;
    if (!is(opcode, Opcode::header)) fail_at(p.offset, "expected a Header record (opcode 0x01), found " + opcode_name(opcode));
  }
  switch (static_cast<Opcode>(opcode)) {
    case Opcode::header:
      read_whole(walk, view, "header");
      p.header = with_path(path, [&] { return parse_header(view); });
      break;
    case Opcode::schema:
      read_whole(walk, view, "schema");
      p.schema = with_path(path, [&] { return parse_schema(view); });
      break;
    case Opcode::channel:
      read_whole(walk, view, "channel");
      p.channel = with_path(path, [&] { return parse_channel(view); });
      break;
    case Opcode::metadata:
      read_whole(walk, view, "metadata");
      p.metadata = with_path(path, [&] { return parse_metadata(view); });
      break;
    case Opcode::attachment:
      read_whole(walk, view, "attachment");
      p.attachment = with_path(path, [&] { return parse_attachment(view); });
      break;
    case Opcode::message:
      if (p.full) {
        read_whole(walk, view, "message");
        p.message = with_path(path, [&] { return parse_message_header(view); });
      } else {
        if (length < kMessageFixedSize) fail_at(p.offset, "Message record shorter than its 22 fixed bytes");
        std::uint8_t fixed[kMessageFixedSize];
        file_.read_at(p.offset + kRecordPrefixSize, fixed, sizeof fixed, "message");
        p.log_time = load_u64(fixed + 6);
      }
      break;
    case Opcode::chunk:
      if (p.full) {
        read_whole(walk, view, "chunk");
        decode_chunk_content(view, chunk_);
      } else {
        if (length < 16) fail_at(p.offset, "Chunk record too short for its message times");
        std::uint8_t times[16];
        file_.read_at(p.offset + kRecordPrefixSize, times, sizeof times, "chunk");
        p.chunk_header.message_start_time = load_u64(times);
        p.chunk_header.message_end_time = load_u64(times + 8);
      }
      break;
    case Opcode::data_end: {
      const std::uint32_t computed = walk.data_crc.value();
      read_whole(walk, view, "data end");
      check_data_end(walk, view, computed);
      break;
    }
    case Opcode::footer: fail_at(p.offset, "Footer record inside the data section (no Data End record before it)");
    default:
      // Message indexes, summary records out of place and extension records: skipped, but still
      // part of the data section CRC.
      if (p.full) read_whole(walk, view, "record");
      break;
  }
  return p;
}

DataSectionScanner::Step DataSectionScanner::deliver(const Parsed& p, ScanVisitor& visitor) {
  switch (static_cast<Opcode>(p.opcode)) {
    case Opcode::header: visitor.header(p.header); break;
    case Opcode::schema: visitor.schema(p.schema); break;
    case Opcode::channel: visitor.channel(p.channel); break;
    case Opcode::metadata: visitor.metadata(p.metadata, p.offset, p.size); break;
    case Opcode::attachment: visitor.attachment(p.attachment, p.offset, p.size); break;
    case Opcode::message:
      if (!p.full) {
        visitor.unchunked_message(p.offset, p.log_time);
      } else if (!visitor.message(p.message, p.view.content + kMessageFixedSize, p.view.length - kMessageFixedSize,
                                  p.view)) {
        return Step::stop_by_visitor;
      }
      break;
    case Opcode::chunk:
      if (!p.full) {
        visitor.chunk(p.chunk_header, p.offset, p.size);
        break;
      }
      for (const RecordView& inner : chunk_.entries) {
        switch (static_cast<Opcode>(inner.opcode)) {
          case Opcode::schema: visitor.schema(parse_schema(inner)); break;
          case Opcode::channel: visitor.channel(parse_channel(inner)); break;
          case Opcode::message:
            if (!visitor.message(parse_message_header(inner), inner.content + kMessageFixedSize,
                                 inner.length - kMessageFixedSize, inner)) {
              return Step::stop_by_visitor;
            }
            break;
          default: break;  // other records have no meaning inside a chunk
        }
      }
      visitor.chunk(chunk_.header, p.offset, p.size);
      break;
    case Opcode::data_end: return Step::data_end;
    default: break;
  }
  return Step::next;
}

ScanOutcome DataSectionScanner::walk(Walk& walk, ScanVisitor& visitor) {
  while (true) {
    Parsed parsed;
    try {
      if (walk.offset >= walk.end) {
        fail_at(walk.offset, "the data section ends without a Data End record (truncated file?)");
      }
      std::uint8_t opcode = 0;
      std::uint64_t length = 0;
      read_prefix(walk.offset, walk.end, opcode, length);
      parsed = parse_record(walk, opcode, length);
    } catch (const std::exception& error) {
      if (walk.on_damage == OnDamage::raise) throw;
      walk.outcome.failure = error.what();
      return walk.outcome;
    }
    const Step step = deliver(parsed, visitor);
    walk.offset += parsed.size;
    walk.outcome.end_offset = walk.offset;
    walk.outcome.stopped_by_visitor = step == Step::stop_by_visitor;
    walk.outcome.reached_data_end = step == Step::data_end;
    if (step != Step::next) return walk.outcome;
  }
}

ScanOutcome DataSectionScanner::scan(std::uint64_t end, ScanMode mode, OnDamage on_damage, ScanVisitor& visitor) {
  Walk walk;
  walk.offset = kMcapMagic.size();
  walk.end = end;
  walk.mode = mode;
  walk.on_damage = on_damage;
  try {
    check_magic(walk);
  } catch (const std::exception& error) {
    if (on_damage == OnDamage::raise) throw;
    walk.outcome.failure = error.what();
    return walk.outcome;
  }
  walk.outcome.end_offset = walk.offset;
  return this->walk(walk, visitor);
}

ScanOutcome DataSectionScanner::resume(std::uint64_t offset, std::uint64_t end, ScanVisitor& visitor) {
  Walk walk;
  walk.offset = offset;
  walk.end = end;
  walk.on_damage = OnDamage::stop;
  walk.expect_header = false;
  walk.check_data_crc = false;
  walk.outcome.end_offset = offset;
  return this->walk(walk, visitor);
}

}  // namespace gpipm::bag::detail
