#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "gpipm_bag/mcap_error.hpp"
#include "gpipm_bag/mcap_reader.hpp"
#include "gpipm_bag/mcap_records.hpp"
#include "gpipm_bag/mcap_writer.hpp"

using namespace gpipm::bag;

namespace {

using Bytes = std::vector<std::uint8_t>;

std::string temp_path(const std::string& name) {
  return "/tmp/gpipm_bag_bad_" + std::to_string(::getpid()) + "_" + name + ".mcap";
}

Bytes read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return Bytes(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

void write_bytes(const std::string& path, const Bytes& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

void put_u64(Bytes& bytes, std::size_t at, std::uint64_t value) {
  for (int i = 0; i < 8; ++i) bytes[at + i] = static_cast<std::uint8_t>(value >> (8 * i));
}

std::uint64_t get_u64(const Bytes& bytes, std::size_t at) {
  std::uint64_t value = 0;
  for (int i = 7; i >= 0; --i) value = (value << 8) | bytes[at + i];
  return value;
}

// Opens the file and reads every message; returns the McapError message ("" if none was thrown).
std::string read_error(const std::string& path) {
  try {
    McapReader reader(path);
    reader.read_messages([](const MessageView&) { return true; });
    reader.read_messages([](const MessageView&) { return true; }, ReadOrder::log_time);
    reader.read_metadata();
  } catch (const McapError& error) {
    return error.what();
  }
  return "";
}

class BadInput : public ::testing::Test {
 protected:
  void SetUp() override {
    for (Compression compression : {Compression::none, Compression::zstd}) {
      const std::string path = temp_path(compression == Compression::none ? "valid_none" : "valid_zstd");
      McapWriterOptions options;
      options.compression = compression;
      options.chunk_size = 4096;
      McapWriter writer(path, options);
      const std::uint16_t schema = writer.add_schema("S", "omgidl", std::string("struct S { long x; };"));
      const std::uint16_t channel = writer.add_channel(schema, "/s", "cdr");
      writer.add_metadata("session", {{"host", "h"}});
      for (std::uint32_t i = 0; i < 100; ++i) writer.write_message(channel, i, i, i, Bytes(100, static_cast<std::uint8_t>(i)));
      writer.close();
      McapReader reader(path);
      (compression == Compression::none ? none_chunks_ : zstd_chunks_) = reader.chunk_indexes();
      (compression == Compression::none ? none_ : zstd_) = read_bytes(path);
      (compression == Compression::none ? none_footer_ : zstd_footer_) = reader.footer();
      std::remove(path.c_str());
    }
    bad_ = temp_path("case");
  }
  void TearDown() override { std::remove(bad_.c_str()); }

  // Writes `bytes` as the bad file and expects an McapError containing every fragment.
  void expect_error(const Bytes& bytes, const std::vector<std::string>& fragments) {
    write_bytes(bad_, bytes);
    const std::string message = read_error(bad_);
    ASSERT_FALSE(message.empty()) << "no error for this input";
    EXPECT_NE(message.find(bad_), std::string::npos) << message;
    for (const std::string& fragment : fragments) EXPECT_NE(message.find(fragment), std::string::npos) << message;
  }

  Bytes none_, zstd_;
  std::vector<ChunkIndex> none_chunks_, zstd_chunks_;
  Footer none_footer_, zstd_footer_;
  std::string bad_;
};

TEST_F(BadInput, ValidFilesReadWithoutError) {
  write_bytes(bad_, none_);
  EXPECT_EQ(read_error(bad_), "");
  write_bytes(bad_, zstd_);
  EXPECT_EQ(read_error(bad_), "");
  ASSERT_GT(none_chunks_.size(), 2u);
}

TEST_F(BadInput, EmptyAndTinyFiles) {
  expect_error({}, {"offset 0", "too short for the 8-byte MCAP magic"});
  expect_error(Bytes(none_.begin(), none_.begin() + 3), {"offset 0", "too short"});
  expect_error(Bytes(none_.begin(), none_.begin() + 20), {"offset 20", "ends after 20 bytes"});
}

TEST_F(BadInput, WrongMagic) {
  Bytes bytes = none_;
  bytes[1] = 'X';
  expect_error(bytes, {"offset 0", "wrong magic", "expected 89 4d 43 41 50 30 0d 0a", "found 89 58"});
  Bytes png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  png.resize(200, 0);
  expect_error(png, {"offset 0", "wrong magic"});
}

TEST_F(BadInput, TruncatedAnywhere) {
  for (std::size_t size = 8; size < zstd_.size(); size += 97) {
    Bytes bytes(zstd_.begin(), zstd_.begin() + static_cast<std::ptrdiff_t>(size));
    write_bytes(bad_, bytes);
    const std::string message = read_error(bad_);
    ASSERT_FALSE(message.empty()) << "truncated at " << size;
    EXPECT_NE(message.find("offset "), std::string::npos) << message;
    if (size >= 62) {
      EXPECT_NE(message.find("offset " + std::to_string(size - 8) + ": trailing magic missing"), std::string::npos)
          << message;
    }
  }
}

TEST_F(BadInput, ChunkWithBadCrc) {
  const ChunkIndex& chunk = none_chunks_.at(1);
  Bytes bytes = none_;
  bytes[chunk.chunk_start_offset + chunk.chunk_length - 5] ^= 0x40;  // a payload byte
  expect_error(bytes, {"offset " + std::to_string(chunk.chunk_start_offset), "CRC mismatch"});
}

TEST_F(BadInput, CorruptCompressedChunk) {
  const ChunkIndex& chunk = zstd_chunks_.at(1);
  Bytes bytes = zstd_;
  for (std::uint64_t i = 0; i < 8; ++i) bytes[chunk.chunk_start_offset + chunk.chunk_length - 20 + i] ^= 0x5A;
  expect_error(bytes, {"offset " + std::to_string(chunk.chunk_start_offset), "Chunk"});
}

TEST_F(BadInput, ChunkClaimingAHugeSize) {
  // uncompressed_size sits after the record prefix and the two message times.
  const ChunkIndex& chunk = none_chunks_.at(0);
  Bytes bytes = none_;
  put_u64(bytes, chunk.chunk_start_offset + 9 + 16, std::uint64_t{1} << 60);
  expect_error(bytes, {"offset " + std::to_string(chunk.chunk_start_offset), "uncompressed size of 1152921504606846976",
                       "limit"});
  // Below the reader's limit but more than a small zstd frame can hold.
  const ChunkIndex& zchunk = zstd_chunks_.at(0);
  Bytes zbytes = zstd_;
  put_u64(zbytes, zchunk.chunk_start_offset + 9 + 16, std::uint64_t{900} << 20);
  expect_error(zbytes, {"offset " + std::to_string(zchunk.chunk_start_offset), "claims 943718400 uncompressed bytes"});
}

TEST_F(BadInput, RecordLengthPastTheEnd) {
  // The schema record follows the magic and the header.
  const std::uint64_t schema_offset = 8 + 9 + get_u64(none_, 9);
  ASSERT_EQ(none_.at(schema_offset), 0x03);
  Bytes bytes = none_;
  put_u64(bytes, schema_offset + 1, std::uint64_t{1} << 40);
  expect_error(bytes, {"offset " + std::to_string(schema_offset), "Schema record claims a content length of 1099511627776"});

  // A string inside a record longer than the record.
  Bytes field = none_;
  field[schema_offset + 9 + 2] = 0xFF;  // name length low byte
  expect_error(field, {"offset " + std::to_string(schema_offset), "field 'name'"});

  // Inside a chunk: the first inner record's length.
  const ChunkIndex& chunk = none_chunks_.at(0);
  const std::uint64_t records = chunk.chunk_start_offset + 9 + 8 + 8 + 8 + 4 + 4 + 0 + 8;
  Bytes inner = none_;
  put_u64(inner, records + 1, 1 << 20);
  // Keep the chunk CRC out of the way so the framing check is what fails.
  for (int i = 0; i < 4; ++i) inner[chunk.chunk_start_offset + 9 + 24 + i] = 0;
  expect_error(inner, {"offset 0 in the records of the chunk at offset " + std::to_string(chunk.chunk_start_offset),
                       "claims a content length of 1048576"});
}

TEST_F(BadInput, UnknownCompression) {
  const ChunkIndex& chunk = zstd_chunks_.at(2);
  Bytes bytes = zstd_;
  const std::uint64_t name = chunk.chunk_start_offset + 9 + 8 + 8 + 8 + 4 + 4;
  ASSERT_EQ(std::string(bytes.begin() + name, bytes.begin() + name + 4), "zstd");
  bytes[name + 1] = 'z';
  expect_error(bytes, {"offset " + std::to_string(chunk.chunk_start_offset), "unknown compression 'zztd'"});
}

// The chunk's own fields (not those of its records) fail with the file named, in file and log-time order.
TEST_F(BadInput, ChunkFieldErrorsNameTheFile) {
  for (const std::uint64_t field : {std::uint64_t{8 + 8 + 8 + 4}, std::uint64_t{8 + 8 + 8 + 4 + 4 + 4}}) {
    const ChunkIndex& chunk = zstd_chunks_.at(1);
    Bytes bytes = zstd_;
    for (int i = 0; i < 4; ++i) bytes[chunk.chunk_start_offset + 9 + field + i] = 0xFF;  // name or records length
    write_bytes(bad_, bytes);
    for (ReadOrder order : {ReadOrder::file, ReadOrder::log_time}) {
      try {
        McapReader reader(bad_);
        reader.read_messages([](const MessageView&) { return true; }, order);
        ADD_FAILURE() << "no error";
      } catch (const McapError& error) {
        EXPECT_NE(std::string(error.what()).find(bad_ + ": offset " + std::to_string(chunk.chunk_start_offset)),
                  std::string::npos) << error.what();
      }
    }
  }
}

TEST_F(BadInput, DirectoryIsNamedAsSuch) {
  const std::string dir = "/tmp/gpipm_bag_bad_dir_" + std::to_string(::getpid());
  ASSERT_EQ(::mkdir(dir.c_str(), 0755), 0);
  try {
    McapReader reader(dir);
    ADD_FAILURE() << "no error";
  } catch (const McapError& error) {
    EXPECT_NE(std::string(error.what()).find(dir + ": is a directory"), std::string::npos) << error.what();
  }
  ::rmdir(dir.c_str());
}

TEST_F(BadInput, BadSummaryAndDataSectionCrcs) {
  Bytes summary = none_;
  summary[none_footer_.summary_start + 20] ^= 1;
  expect_error(summary, {"summary CRC mismatch"});

  // A byte of the header's library name: still parses, but the data section CRC disagrees.
  Bytes data = none_;
  data[8 + 9 + 4 + 4] ^= 1;
  expect_error(data, {"data section CRC mismatch", "offset " + std::to_string(none_footer_.summary_start - 13)});
}

TEST_F(BadInput, FooterPointingOutsideTheFile) {
  Bytes bytes = none_;
  const std::size_t footer = bytes.size() - 8 - kFooterRecordSize;
  put_u64(bytes, footer + 9, bytes.size() * 2);
  expect_error(bytes, {"offset " + std::to_string(footer), "summary_start"});
  Bytes opcode = none_;
  opcode[footer] = 0x07;
  expect_error(opcode, {"offset " + std::to_string(footer), "expected a Footer record"});
}

TEST_F(BadInput, RandomByteFlipsNeverCrash) {
  std::uint32_t state = 1;
  for (int round = 0; round < 400; ++round) {
    Bytes bytes = round % 2 == 0 ? none_ : zstd_;
    for (int flips = 0; flips < 1 + round % 4; ++flips) {
      state = state * 1664525u + 1013904223u;
      bytes[state % bytes.size()] ^= static_cast<std::uint8_t>(1u << (state >> 29));
    }
    write_bytes(bad_, bytes);
    try {
      McapReader reader(bad_, McapReaderOptions{false, 1 << 24});  // CRCs off: reach the parsers
      reader.read_messages([](const MessageView&) { return true; });
      reader.read_messages([](const MessageView&) { return true; }, ReadOrder::log_time);
      reader.read_metadata();
    } catch (const McapError& error) {
      EXPECT_NE(std::string(error.what()).find("offset"), std::string::npos) << error.what();
    }
  }
}

}  // namespace
