#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "gpipm_bag/mcap_error.hpp"
#include "gpipm_bag/mcap_reader.hpp"
#include "gpipm_bag/mcap_recover.hpp"
#include "gpipm_bag/mcap_writer.hpp"

using namespace gpipm::bag;

namespace {

using Bytes = std::vector<std::uint8_t>;

std::string temp_path(const std::string& name) {
  return "/tmp/gpipm_bag_recover_" + std::to_string(::getpid()) + "_" + name + ".mcap";
}

Bytes read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return Bytes(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

void write_bytes(const std::string& path, const Bytes& bytes, std::size_t size) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(size));
}

Bytes message_payload(std::uint32_t i) {
  Bytes bytes(200 + (i * 13) % 700);
  for (std::size_t k = 0; k < bytes.size(); ++k) bytes[k] = static_cast<std::uint8_t>(i * 7 + k);
  return bytes;
}

// Reads the recovered file strictly (all CRCs) and checks it holds messages 0..count-1 of the
// original in order, byte for byte.
void expect_prefix_of_original(const std::string& path, std::uint64_t count) {
  McapReader reader(path);
  ASSERT_TRUE(reader.has_summary());
  EXPECT_EQ(reader.statistics().message_count, count);
  std::uint32_t next = 0;
  reader.read_messages([&](const MessageView& message) {
    EXPECT_EQ(message.sequence, next);
    EXPECT_EQ(message.log_time, 1000u + next);
    EXPECT_EQ(message.channel->topic, next % 2 == 0 ? "/even" : "/odd");
    EXPECT_TRUE(Bytes(message.data, message.data + message.size) == message_payload(next)) << "message " << next;
    ++next;
    return true;
  });
  EXPECT_EQ(next, count);
}

void write_session(McapWriter& writer, std::uint32_t count, bool flush_every_ten) {
  const std::uint16_t schema = writer.add_schema("S", "omgidl", std::string("struct S { sequence<octet> d; };"));
  const std::uint16_t even = writer.add_channel(schema, "/even", "cdr", {{"k", "v"}});
  const std::uint16_t odd = writer.add_channel(schema, "/odd", "cdr");
  writer.add_metadata("session", {{"host", "robot"}});
  for (std::uint32_t i = 0; i < count; ++i) {
    writer.write_message(i % 2 == 0 ? even : odd, i, 1000u + i, 999u + i, message_payload(i));
    if (flush_every_ten && i % 10 == 9) writer.flush_chunk();
  }
}

TEST(Recover, TruncatedAtManyPointsKeepsEveryCompleteChunk) {
  for (Compression compression : {Compression::none, Compression::zstd, Compression::lz4}) {
    const std::string original = temp_path("original");
    McapWriterOptions options;
    options.compression = compression;
    options.chunk_size = 8 * 1024;
    {
      McapWriter writer(original, options);
      write_session(writer, 300, false);
    }
    const Bytes bytes = read_bytes(original);
    const McapReader reader(original);
    const std::vector<ChunkIndex> chunks = reader.chunk_indexes();
    ASSERT_GT(chunks.size(), 10u);
    // Messages per chunk, from the message index sizes: each Message Index record is a prefix (9),
    // a channel id (2), an array length (4) and 16 bytes per message.
    std::vector<std::uint64_t> messages_per_chunk;
    for (const ChunkIndex& chunk : chunks) {
      messages_per_chunk.push_back((chunk.message_index_length - chunk.message_index_offsets.size() * 15) / 16);
    }

    std::vector<std::size_t> cuts;
    for (std::size_t cut = 0; cut < bytes.size(); cut += bytes.size() / 37) cuts.push_back(cut);
    for (const ChunkIndex& chunk : {chunks[0], chunks[3], chunks[chunks.size() - 1]}) {
      const std::size_t end = chunk.chunk_start_offset + chunk.chunk_length;
      cuts.insert(cuts.end(), {end - 1, end, end + 1, static_cast<std::size_t>(chunk.chunk_start_offset)});
    }
    cuts.push_back(bytes.size() - 1);
    cuts.push_back(bytes.size());

    const std::string cut_path = temp_path("cut");
    const std::string recovered = temp_path("recovered");
    for (std::size_t cut : cuts) {
      SCOPED_TRACE("compression '" + std::string(compression_name(compression)) + "', cut at " + std::to_string(cut));
      write_bytes(cut_path, bytes, cut);
      if (cut < 8) {
        EXPECT_THROW(recover(cut_path, recovered), McapError);
        continue;
      }
      const RecoverReport report = recover(cut_path, recovered);
      std::uint64_t expected = 0;
      std::uint64_t complete_chunks = 0;
      for (std::size_t c = 0; c < chunks.size(); ++c) {
        if (chunks[c].chunk_start_offset + chunks[c].chunk_length <= cut) {
          expected += messages_per_chunk[c];
          ++complete_chunks;
        }
      }
      EXPECT_EQ(report.messages, expected);
      EXPECT_EQ(report.chunks, complete_chunks);
      EXPECT_EQ(report.input_size, cut);
      EXPECT_LE(report.valid_bytes, cut);
      EXPECT_EQ(report.input_complete, cut >= reader.footer().summary_start);
      EXPECT_EQ(report.stop_reason.empty(), report.input_complete);
      if (!report.input_complete) {
        EXPECT_NE(report.stop_reason.find("offset"), std::string::npos);
      }
      expect_prefix_of_original(recovered, expected);
      if (cut > 200) {
        const McapReader check(recovered);
        EXPECT_EQ(check.read_metadata().size(), 1u);
        EXPECT_EQ(check.channels().at(0).metadata.at("k"), "v");
      }
    }
    EXPECT_THROW(recover(original, original), McapError);
    std::remove(original.c_str());
    std::remove(cut_path.c_str());
    std::remove(recovered.c_str());
  }
}

TEST(Recover, WriterKilledWithSigkillLosesOnlyTheOpenChunk) {
  const std::string path = temp_path("killed");
  const std::string recovered = temp_path("killed_recovered");
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    McapWriterOptions options;
    options.chunk_size = 1 << 20;  // only flush_chunk writes chunks
    McapWriter writer(path, options);
    write_session(writer, 125, true);  // 12 chunks written, 5 messages in the open chunk
    ::raise(SIGKILL);
    ::_exit(3);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFSIGNALED(status));
  EXPECT_THROW(McapReader{path}, McapError);
  const RecoverReport report = recover(path, recovered);
  EXPECT_FALSE(report.input_complete);
  EXPECT_EQ(report.chunks, 12u);
  EXPECT_EQ(report.messages, 120u);
  EXPECT_EQ(report.valid_bytes, report.input_size);
  expect_prefix_of_original(recovered, 120);
  std::remove(path.c_str());
  std::remove(recovered.c_str());
}

TEST(Recover, NotAnMcapFile) {
  const std::string path = temp_path("not_mcap");
  const Bytes junk(100, 0x42);
  write_bytes(path, junk, junk.size());
  try {
    recover(path, temp_path("never"));
    ADD_FAILURE() << "no error";
  } catch (const McapError& error) {
    EXPECT_NE(std::string(error.what()).find("offset 0"), std::string::npos) << error.what();
  }
  std::remove(path.c_str());
}

}  // namespace
