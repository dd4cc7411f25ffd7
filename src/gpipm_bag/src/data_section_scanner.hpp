#pragma once

// Walks the records of an MCAP data section in file order: decodes chunks, checks chunk and data
// section CRCs and hands records to a visitor. Shared by McapReader (OnDamage::raise: every problem
// throws) and recover (OnDamage::stop: the walk ends at the first incomplete or invalid record, and
// recover resumes it past the damage). Private.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "gpipm_bag/compression.hpp"
#include "gpipm_bag/crc32.hpp"
#include "gpipm_bag/mcap_records.hpp"
#include "posix_file.hpp"

namespace gpipm::bag::detail {

class ScanVisitor {
 public:
  virtual ~ScanVisitor() = default;
  virtual void header(const Header& /*header*/) {}
  virtual void schema(const Schema& /*schema*/) {}
  virtual void channel(const Channel& /*channel*/) {}
  // Returning false stops the walk.
  virtual bool message(const MessageHeader& /*header*/, const std::uint8_t* /*data*/, std::size_t /*size*/,
                       const RecordView& /*where*/) {
    return true;
  }
  // After the chunk's records were visited (full walk) or when it is found (locating walk).
  virtual void chunk(const ChunkHeader& /*header*/, std::uint64_t /*offset*/, std::uint64_t /*record_size*/) {}
  virtual void metadata(const Metadata& /*metadata*/, std::uint64_t /*offset*/, std::uint64_t /*record_size*/) {}
  virtual void attachment(const Attachment& /*attachment*/, std::uint64_t /*offset*/, std::uint64_t /*record_size*/) {}
  // Locating walk only: a message stored outside any chunk.
  virtual void unchunked_message(std::uint64_t /*offset*/, std::uint64_t /*log_time*/) {}
};

enum class ScanMode {
  full,    // read every byte, decode chunks, check CRCs
  locate,  // read only record prefixes and the fixed fields of chunks and unchunked messages
};

// What a walk does with a record it cannot read. The visitor's own exceptions always propagate.
enum class OnDamage {
  raise,  // throw McapError naming the file and offset
  stop,   // end the walk; ScanOutcome says where and why
};

struct ScanOutcome {
  std::uint64_t end_offset = 0;  // just past the last record read completely
  bool reached_data_end = false;
  bool stopped_by_visitor = false;
  std::string failure;  // OnDamage::stop: why the walk ended before Data End
};

// One decoded chunk: its uncompressed records and their positions.
struct DecodedChunk {
  ChunkHeader header;
  ByteBuffer records;
  std::vector<RecordView> entries;
};

class DataSectionScanner {
 public:
  DataSectionScanner(const ReadOnlyFile& file, std::uint64_t max_chunk_size, bool verify_crcs);
  ~DataSectionScanner();

  // Walks from the magic and the header (offset 8) to the Data End record or `end` (exclusive).
  ScanOutcome scan(std::uint64_t end, ScanMode mode, OnDamage on_damage, ScanVisitor& visitor);
  // A full walk that stops at damage, from the record at `offset` (past damage: no Header is expected
  // there and the data section CRC, which covers the lost bytes too, is not checked).
  ScanOutcome resume(std::uint64_t offset, std::uint64_t end, ScanVisitor& visitor);
  // Reads, decompresses and checks the chunk record at `offset` (which must end before `end`).
  void read_chunk(std::uint64_t offset, std::uint64_t end, DecodedChunk& out);
  // The offset of the first Chunk record at or after `from` whose framing, decompression and CRC all
  // check out: where a walk can resume past damage when no chunk index says where the chunks are.
  std::optional<std::uint64_t> find_chunk(std::uint64_t from, std::uint64_t end);

 private:
  struct Walk;
  struct Parsed;
  enum class Step { next, stop_by_visitor, data_end };

  ScanOutcome walk(Walk& walk, ScanVisitor& visitor);
  // Reads and checks one record (throws McapError on damage); delivers it to the visitor (whose
  // exceptions are not damage).
  Parsed parse_record(Walk& walk, std::uint8_t opcode, std::uint64_t length);
  Step deliver(const Parsed& parsed, ScanVisitor& visitor);
  void check_magic(Walk& walk);
  void check_data_end(const Walk& walk, const RecordView& view, std::uint32_t computed);
  void read_whole(Walk& walk, RecordView& view, const char* what);
  // Reads the record prefix at `offset`, checking that the record ends before `end`.
  void read_prefix(std::uint64_t offset, std::uint64_t end, std::uint8_t& opcode, std::uint64_t& length);
  void decode_chunk_content(const RecordView& record, DecodedChunk& out);
  void frame_chunk_records(const RecordView& record, DecodedChunk& out);
  static void check_claimed_size(Compression compression, const std::uint8_t* stored, std::uint64_t size,
                                 std::uint64_t claimed, const std::string& where);
  void read_content(std::uint64_t offset, std::uint64_t length, ByteBuffer& out, const char* what);
  [[noreturn]] void fail_at(std::uint64_t offset, const std::string& what) const;

  const ReadOnlyFile& file_;
  std::uint64_t max_chunk_size_;
  bool verify_crcs_;
  Decompressor decompressor_;
  ByteBuffer content_;
  DecodedChunk chunk_;
};

}  // namespace gpipm::bag::detail
