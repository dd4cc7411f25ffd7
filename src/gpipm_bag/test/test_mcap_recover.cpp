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

// A file of 300 messages in many small chunks, its chunk index and the messages of each chunk.
struct Session {
  Bytes bytes;
  std::vector<ChunkIndex> chunks;
  std::vector<std::uint64_t> messages_per_chunk;
  Footer footer;
};

Session write_chunked_session(const std::string& path, Compression compression) {
  McapWriterOptions options;
  options.compression = compression;
  options.chunk_size = 8 * 1024;
  {
    McapWriter writer(path, options);
    write_session(writer, 300, false);
  }
  Session session;
  session.bytes = read_bytes(path);
  const McapReader reader(path);
  session.chunks = reader.chunk_indexes();
  session.footer = reader.footer();
  for (const ChunkIndex& chunk : session.chunks) {
    session.messages_per_chunk.push_back((chunk.message_index_length - chunk.message_index_offsets.size() * 15) / 16);
  }
  return session;
}

// The recovered file holds, in order and byte for byte, every message of the original except those of the
// chunks in `lost` (whose sequence ranges the chunk index times give: log time = 1000 + sequence).
void expect_all_but(const std::string& path, const Session& session, const std::vector<std::size_t>& lost) {
  std::vector<std::uint32_t> expected;
  for (std::uint32_t i = 0; i < 300; ++i) {
    bool in_lost = false;
    for (std::size_t c : lost) {
      in_lost = in_lost || (1000u + i >= session.chunks[c].message_start_time && 1000u + i <= session.chunks[c].message_end_time);
    }
    if (!in_lost) expected.push_back(i);
  }
  McapReader reader(path);
  EXPECT_EQ(reader.statistics().message_count, expected.size());
  std::size_t next = 0;
  reader.read_messages([&](const MessageView& message) {
    if (next >= expected.size()) return false;
    EXPECT_EQ(message.sequence, expected[next]);
    EXPECT_TRUE(Bytes(message.data, message.data + message.size) == message_payload(expected[next]));
    ++next;
    return true;
  });
  EXPECT_EQ(next, expected.size());
}

class RecoverDamage : public ::testing::TestWithParam<Compression> {
 protected:
  void SetUp() override { session_ = write_chunked_session(original_, GetParam()); }
  void TearDown() override {
    for (const std::string& path : {original_, damaged_, recovered_}) std::remove(path.c_str());
  }
  RecoverReport recover_with(const Bytes& bytes, std::size_t size) {
    write_bytes(damaged_, bytes, size);
    return recover(damaged_, recovered_);
  }
  std::uint64_t total_except(std::size_t c) const { return 300 - session_.messages_per_chunk[c]; }

  std::string original_ = temp_path("damage_original");
  std::string damaged_ = temp_path("damage_input");
  std::string recovered_ = temp_path("damage_recovered");
  Session session_;
};

TEST_P(RecoverDamage, OverwrittenMiddleChunkLosesOnlyThatChunk) {
  const std::size_t c = session_.chunks.size() / 2;
  const ChunkIndex& chunk = session_.chunks[c];
  // Bytes inside the chunk's records, then (second case) its length field too.
  for (const std::uint64_t at : {chunk.chunk_start_offset + chunk.chunk_length / 2, chunk.chunk_start_offset + 1}) {
    SCOPED_TRACE("overwritten at " + std::to_string(at));
    Bytes bytes = session_.bytes;
    for (std::uint64_t i = 0; i < 64; ++i) bytes[at + i] = 0xA5;
    const RecoverReport report = recover_with(bytes, bytes.size());
    EXPECT_EQ(report.messages, total_except(c));
    EXPECT_EQ(report.chunks, session_.chunks.size() - 1);
    EXPECT_FALSE(report.input_complete);
    EXPECT_TRUE(report.used_summary);
    EXPECT_NE(report.stop_reason.find(damaged_), std::string::npos) << report.stop_reason;
    ASSERT_EQ(report.damaged.size(), 1u);
    EXPECT_EQ(report.damaged[0].offset, chunk.chunk_start_offset);
    ASSERT_EQ(report.lost_chunks.size(), 1u);
    const LostChunk& lost = report.lost_chunks[0];
    EXPECT_EQ(lost.offset, chunk.chunk_start_offset);
    EXPECT_EQ(lost.message_start_time, chunk.message_start_time);
    EXPECT_EQ(lost.message_end_time, chunk.message_end_time);
    EXPECT_TRUE(lost.messages_known);
    EXPECT_EQ(lost.messages, session_.messages_per_chunk[c]);
    EXPECT_EQ(lost.messages_by_topic.at("/even") + lost.messages_by_topic.at("/odd"), lost.messages);
    ASSERT_TRUE(report.lost_messages.has_value());
    EXPECT_EQ(*report.lost_messages, session_.messages_per_chunk[c]);
    EXPECT_FALSE(report.nothing_kept());
    expect_all_but(recovered_, session_, {c});
    const McapReader check(recovered_);
    EXPECT_EQ(check.read_metadata().size(), 1u);
  }
}

TEST_P(RecoverDamage, BadCrcOnTheFirstChunkKeepsTheOthers) {
  Bytes bytes = session_.bytes;
  bytes[session_.chunks[0].chunk_start_offset + 9 + 24] ^= 0x01;  // the uncompressed CRC's low byte
  const RecoverReport report = recover_with(bytes, bytes.size());
  EXPECT_EQ(report.messages, total_except(0));
  EXPECT_EQ(report.chunks, session_.chunks.size() - 1);
  ASSERT_EQ(report.lost_chunks.size(), 1u);
  EXPECT_EQ(report.lost_chunks[0].offset, session_.chunks[0].chunk_start_offset);
  expect_all_but(recovered_, session_, {0});
}

// No footer, so no chunk index: past the damage, the next valid chunk is found by scanning.
TEST_P(RecoverDamage, WithoutSummaryTheNextValidChunkIsFoundByScanning) {
  const std::size_t c = 2;
  Bytes bytes = session_.bytes;
  const ChunkIndex& chunk = session_.chunks[c];
  for (std::uint64_t i = 0; i < 32; ++i) bytes[chunk.chunk_start_offset + chunk.chunk_length / 3 + i] ^= 0x3C;
  const ChunkIndex& last = session_.chunks.back();
  const std::size_t cut = static_cast<std::size_t>(last.chunk_start_offset + last.chunk_length);  // footer gone
  const RecoverReport report = recover_with(bytes, cut);
  EXPECT_FALSE(report.used_summary);
  EXPECT_FALSE(report.summary_problem.empty());
  EXPECT_EQ(report.messages, total_except(c));
  EXPECT_EQ(report.chunks, session_.chunks.size() - 1);
  ASSERT_GE(report.damaged.size(), 1u);
  EXPECT_EQ(report.damaged[0].offset, chunk.chunk_start_offset);
  EXPECT_TRUE(report.lost_chunks.empty());
  EXPECT_FALSE(report.lost_messages.has_value());
  expect_all_but(recovered_, session_, {c});
}

TEST_P(RecoverDamage, EveryChunkDamagedKeepsNothing) {
  Bytes bytes = session_.bytes;
  for (const ChunkIndex& chunk : session_.chunks) bytes[chunk.chunk_start_offset + 9 + 24] ^= 0x01;
  const RecoverReport report = recover_with(bytes, bytes.size());
  EXPECT_EQ(report.messages, 0u);
  EXPECT_EQ(report.lost_chunks.size(), session_.chunks.size());
  EXPECT_EQ(*report.lost_messages, 300u);
  EXPECT_EQ(report.metadata, 1u);  // the metadata record is intact
}

INSTANTIATE_TEST_SUITE_P(Compressions, RecoverDamage,
                         ::testing::Values(Compression::none, Compression::zstd, Compression::lz4),
                         [](const ::testing::TestParamInfo<Compression>& info) {
                           return std::string(compression_name(info.param)).empty()
                                      ? std::string("none")
                                      : std::string(compression_name(info.param));
                         });

}  // namespace
