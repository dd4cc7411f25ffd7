#include "data_section_scanner.hpp"

#include <cstring>
#include <exception>

#include "gpipm_bag/crc32.hpp"
#include "gpipm_bag/mcap_error.hpp"

namespace gpipm::bag::detail {
namespace {

std::uint64_t load_u64(const std::uint8_t* p) {
  std::uint64_t value = 0;
  for (int i = 7; i >= 0; --i) value = (value << 8) | p[i];
  return value;
}

}  // namespace

DataSectionScanner::DataSectionScanner(const ReadOnlyFile& file, std::uint64_t max_chunk_size, bool verify_crcs)
    : file_(file), max_chunk_size_(max_chunk_size), verify_crcs_(verify_crcs) {}

void DataSectionScanner::read_prefix(std::uint64_t offset, std::uint64_t end, std::uint8_t& opcode,
                                     std::uint64_t& length) {
  if (offset > end || end - offset < kRecordPrefixSize) {
    throw McapError(file_.path() + ": offset " + std::to_string(offset) + ": a record prefix needs " +
                    std::to_string(kRecordPrefixSize) + " bytes but the data section ends at " + std::to_string(end) +
                    " (truncated file?)");
  }
  std::uint8_t prefix[kRecordPrefixSize];
  file_.read_at(offset, prefix, sizeof prefix, "record prefix");
  opcode = prefix[0];
  length = load_u64(prefix + 1);
  const std::uint64_t available = end - offset - kRecordPrefixSize;
  if (length > available) {
    throw McapError(file_.path() + ": offset " + std::to_string(offset) + ": " + opcode_name(opcode) +
                    " record claims a content length of " + std::to_string(length) + " bytes but only " +
                    std::to_string(available) + " remain before offset " + std::to_string(end) +
                    " (truncated or corrupt file)");
  }
}

void DataSectionScanner::read_content(std::uint64_t offset, std::uint64_t length, ByteBuffer& out, const char* what) {
  out.resize(length);
  if (length > 0) file_.read_at(offset, out.data(), length, what);
}

void DataSectionScanner::decode_chunk_content(const RecordView& record, DecodedChunk& out) {
  const std::string where = file_.path() + ": " + record.location() + ": Chunk";
  out.header = parse_chunk_header(record);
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
  // Frame every inner record (and parse the definitions) now, so that visiting cannot fail.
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
    try {
      if (inner.opcode == static_cast<std::uint8_t>(Opcode::schema)) parse_schema(inner);
      if (inner.opcode == static_cast<std::uint8_t>(Opcode::channel)) parse_channel(inner);
      if (inner.opcode == static_cast<std::uint8_t>(Opcode::message)) parse_message_header(inner);
    } catch (const McapError& error) {
      throw McapError(file_.path() + ": " + error.what());
    }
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
  if (opcode != static_cast<std::uint8_t>(Opcode::chunk)) {
    throw McapError(file_.path() + ": offset " + std::to_string(offset) + ": expected a Chunk record, found " +
                    opcode_name(opcode));
  }
  read_content(offset + kRecordPrefixSize, length, content_, "chunk");
  RecordView record{opcode, content_.data(), length, offset, false, 0};
  decode_chunk_content(record, out);
}

ScanOutcome DataSectionScanner::scan(std::uint64_t end, ScanMode mode, bool tolerant, ScanVisitor& visitor) {
  ScanOutcome outcome;
  // Runs one parsing step; a tolerant walk turns its failure into the outcome instead of throwing.
  const auto guarded = [&](auto&& step) {
    if (!tolerant) {
      step();
      return true;
    }
    try {
      step();
      return true;
    } catch (const std::exception& error) {
      outcome.failure = error.what();
      return false;
    }
  };
  const bool full = mode == ScanMode::full;
  Crc32 data_crc;
  std::uint8_t magic[8];
  if (!guarded([&] {
        file_.read_at(0, magic, sizeof magic, "leading magic");
        if (std::memcmp(magic, kMcapMagic.data(), sizeof magic) != 0) {
          throw McapError(file_.path() + ": offset 0: not an MCAP file (wrong magic)");
        }
      })) {
    return outcome;
  }
  data_crc.update(magic, sizeof magic);
  outcome.end_offset = sizeof magic;

  DecodedChunk chunk;
  std::uint64_t offset = sizeof magic;
  bool first = true;
  while (true) {
    if (offset >= end) {
      const std::string message = file_.path() + ": offset " + std::to_string(offset) +
                                  ": the data section ends without a Data End record (truncated file?)";
      if (!tolerant) throw McapError(message);
      outcome.failure = message;
      return outcome;
    }
    std::uint8_t opcode = 0;
    std::uint64_t length = 0;
    if (!guarded([&] { read_prefix(offset, end, opcode, length); })) return outcome;
    const std::uint64_t record_size = kRecordPrefixSize + length;
    const std::uint64_t content_offset = offset + kRecordPrefixSize;
    RecordView view{opcode, nullptr, length, offset, false, 0};
    const auto fail_here = [&](const std::string& what) {
      throw McapError(file_.path() + ": offset " + std::to_string(offset) + ": " + what);
    };
    const auto read_whole = [&](const char* what) {
      read_content(content_offset, length, content_, what);
      view.content = content_.data();
      if (full) {
        std::uint8_t prefix[kRecordPrefixSize];
        prefix[0] = opcode;
        for (int i = 0; i < 8; ++i) prefix[1 + i] = static_cast<std::uint8_t>(length >> (8 * i));
        data_crc.update(prefix, sizeof prefix);
        data_crc.update(content_.data(), content_.size());
      }
    };
    const auto rethrow_with_path = [&](auto&& parse) {
      try {
        return parse();
      } catch (const McapError& error) {
        throw McapError(file_.path() + ": " + error.what());
      }
    };
    if (first && opcode != static_cast<std::uint8_t>(Opcode::header)) {
      if (!guarded([&] { fail_here("expected a Header record (opcode 0x01), found " + opcode_name(opcode)); })) {
        return outcome;
      }
    }
    first = false;

    switch (static_cast<Opcode>(opcode)) {
      case Opcode::header: {
        Header header;
        if (!guarded([&] {
              read_whole("header");
              header = rethrow_with_path([&] { return parse_header(view); });
            })) {
          return outcome;
        }
        visitor.header(header);
        break;
      }
      case Opcode::schema: {
        Schema schema;
        if (!guarded([&] {
              read_whole("schema");
              schema = rethrow_with_path([&] { return parse_schema(view); });
            })) {
          return outcome;
        }
        visitor.schema(schema);
        break;
      }
      case Opcode::channel: {
        Channel channel;
        if (!guarded([&] {
              read_whole("channel");
              channel = rethrow_with_path([&] { return parse_channel(view); });
            })) {
          return outcome;
        }
        visitor.channel(channel);
        break;
      }
      case Opcode::metadata: {
        Metadata metadata;
        if (!guarded([&] {
              read_whole("metadata");
              metadata = rethrow_with_path([&] { return parse_metadata(view); });
            })) {
          return outcome;
        }
        visitor.metadata(metadata, offset, record_size);
        break;
      }
      case Opcode::attachment: {
        Attachment attachment;
        if (!guarded([&] {
              read_whole("attachment");
              attachment = rethrow_with_path([&] { return parse_attachment(view); });
            })) {
          return outcome;
        }
        visitor.attachment(attachment, offset, record_size);
        break;
      }
      case Opcode::message: {
        if (full) {
          MessageHeader header;
          if (!guarded([&] {
                read_whole("message");
                header = rethrow_with_path([&] { return parse_message_header(view); });
              })) {
            return outcome;
          }
          if (!visitor.message(header, view.content + kMessageFixedSize, length - kMessageFixedSize, view)) {
            outcome.stopped_by_visitor = true;
            outcome.end_offset = offset + record_size;
            return outcome;
          }
        } else {
          std::uint64_t log_time = 0;
          if (!guarded([&] {
                if (length < kMessageFixedSize) fail_here("Message record shorter than its 22 fixed bytes");
                std::uint8_t fixed[kMessageFixedSize];
                file_.read_at(content_offset, fixed, sizeof fixed, "message");
                log_time = load_u64(fixed + 6);
              })) {
            return outcome;
          }
          visitor.unchunked_message(offset, log_time);
        }
        break;
      }
      case Opcode::chunk: {
        if (full) {
          if (!guarded([&] {
                read_whole("chunk");
                decode_chunk_content(view, chunk);
              })) {
            return outcome;
          }
          for (const RecordView& inner : chunk.entries) {
            switch (static_cast<Opcode>(inner.opcode)) {
              case Opcode::schema: visitor.schema(parse_schema(inner)); break;
              case Opcode::channel: visitor.channel(parse_channel(inner)); break;
              case Opcode::message:
                if (!visitor.message(parse_message_header(inner), inner.content + kMessageFixedSize,
                                     inner.length - kMessageFixedSize, inner)) {
                  outcome.stopped_by_visitor = true;
                  outcome.end_offset = offset + record_size;
                  return outcome;
                }
                break;
              default: break;  // other records have no meaning inside a chunk
            }
          }
          visitor.chunk(chunk.header, offset, record_size);
        } else {
          ChunkHeader header;
          if (!guarded([&] {
                if (length < 16) fail_here("Chunk record too short for its message times");
                std::uint8_t times[16];
                file_.read_at(content_offset, times, sizeof times, "chunk");
                header.message_start_time = load_u64(times);
                header.message_end_time = load_u64(times + 8);
              })) {
            return outcome;
          }
          visitor.chunk(header, offset, record_size);
        }
        break;
      }
      case Opcode::data_end: {
        const std::uint32_t computed = data_crc.value();
        if (!guarded([&] {
              read_whole("data end");
              const DataEnd data_end = rethrow_with_path([&] { return parse_data_end(view); });
              if (full && verify_crcs_ && data_end.data_section_crc != 0 && data_end.data_section_crc != computed) {
                fail_here("data section CRC mismatch: Data End stores " + std::to_string(data_end.data_section_crc) +
                          ", the data section has " + std::to_string(computed));
              }
            })) {
          return outcome;
        }
        outcome.reached_data_end = true;
        outcome.end_offset = offset + record_size;
        return outcome;
      }
      case Opcode::footer: {
        if (!guarded([&] { fail_here("Footer record inside the data section (no Data End record before it)"); })) {
          return outcome;
        }
        break;
      }
      default: {
        // Message indexes, summary records out of place and extension records: skipped, but
        // still part of the data section CRC.
        if (full) {
          if (!guarded([&] { read_whole("record"); })) return outcome;
        }
        break;
      }
    }
    offset += record_size;
    outcome.end_offset = offset;
  }
}

}  // namespace gpipm::bag::detail
