#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "gpipm_bag/crc32.hpp"
#include "gpipm_bag/mcap_error.hpp"
#include "gpipm_bag/mcap_reader.hpp"
#include "gpipm_bag/mcap_records.hpp"
#include "gpipm_bag/mcap_writer.hpp"

using namespace gpipm::bag;

namespace {

std::string temp_path(const std::string& name) {
  return "/tmp/gpipm_bag_test_" + std::to_string(::getpid()) + "_" + name + ".mcap";
}

std::vector<std::uint8_t> file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::vector<std::uint8_t>(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

std::uint64_t u64_at(const std::vector<std::uint8_t>& bytes, std::size_t at) {
  std::uint64_t value = 0;
  for (int i = 7; i >= 0; --i) value = (value << 8) | bytes[at + i];
  return value;
}

// Deterministic payload whose bytes depend on the message, so any mix-up is detected.
std::vector<std::uint8_t> payload(std::size_t size, std::uint32_t seed) {
  std::vector<std::uint8_t> bytes(size);
  std::uint32_t state = seed * 2654435761u + 1;
  for (auto& byte : bytes) {
    state ^= state << 13;
    state ^= state >> 17;
    state ^= state << 5;
    byte = static_cast<std::uint8_t>(state);
  }
  return bytes;
}

// A point-cloud-like payload: x, y, z, intensity floats on a smooth surface with a little noise.
struct WrittenMessage {
  std::uint16_t channel;
  std::uint32_t sequence;
  std::uint64_t log_time;
  std::uint64_t publish_time;
  std::vector<std::uint8_t> data;
};

class RoundTrip : public ::testing::TestWithParam<Compression> {};

TEST_P(RoundTrip, EveryRecordTypeComesBackIdentical) {
  const std::string path = temp_path("round_trip_" + std::string(compression_name(GetParam())));
  McapWriterOptions options;
  options.compression = GetParam();
  options.chunk_size = 64 * 1024;  // several chunks
  options.profile = "x-gpipm";
  options.library = "gpipm_bag test";
  const std::string idl = "module pkg { module msg { struct Point { double x; double y; }; }; };";
  std::vector<WrittenMessage> written;
  {
    McapWriter writer(path, options);
    const std::uint16_t point = writer.add_schema("pkg::msg::dds_::Point_", "omgidl", idl);
    const std::uint16_t cloud = writer.add_schema("pkg::msg::dds_::Cloud_", "omgidl", std::string("struct Cloud {};"));
    EXPECT_EQ(point, 1);
    EXPECT_EQ(cloud, 2);
    const std::uint16_t a = writer.add_channel(point, "/points", "cdr", {{"qos", "reliable"}, {"offered", "2"}});
    const std::uint16_t b = writer.add_channel(cloud, "/cloud", "cdr");
    const std::uint16_t c = writer.add_channel(0, "/raw", "x-bytes");
    writer.add_metadata("session", {{"launch_file", "sort.launch.yaml"}, {"host", "robot-1"}});
    for (std::uint32_t i = 0; i < 400; ++i) {
      const std::uint16_t channel = i % 3 == 0 ? a : (i % 3 == 1 ? b : c);
      std::size_t size = 16 + (i * 37) % 3000;
      if (i % 50 == 7) size = 0;                    // empty messages
      if (i == 200) size = 5 * 1024 * 1024;         // a message larger than a chunk
      // Log times not monotonic across channels, to exercise log-time ordering.
      const std::uint64_t log_time = 1'000'000'000ull + i * 1000ull + (channel == b ? 500'000ull : 0ull);
      written.push_back({channel, i, log_time, log_time - 10, payload(size, i)});
      writer.write_message(channel, i, log_time, log_time - 10, written.back().data);
    }
    writer.add_metadata("params", {{"/sorter.threshold", "0.7"}});
    writer.add_attachment("calibration.yaml", "text/yaml", 42, 41, payload(333, 99));
    writer.close();
    EXPECT_FALSE(writer.is_open());
    writer.close();  // a second close does nothing
  }

  McapReader reader(path);
  EXPECT_TRUE(reader.has_summary());
  EXPECT_EQ(reader.header().profile, "x-gpipm");
  EXPECT_EQ(reader.header().library, "gpipm_bag test");
  ASSERT_EQ(reader.schemas().size(), 2u);
  EXPECT_EQ(reader.schemas().at(1).name, "pkg::msg::dds_::Point_");
  EXPECT_EQ(reader.schemas().at(1).encoding, "omgidl");
  EXPECT_EQ(std::string(reader.schemas().at(1).data.begin(), reader.schemas().at(1).data.end()), idl);
  ASSERT_EQ(reader.channels().size(), 3u);
  EXPECT_EQ(reader.channels().at(0).topic, "/points");
  EXPECT_EQ(reader.channels().at(0).message_encoding, "cdr");
  EXPECT_EQ(reader.channels().at(0).metadata.at("qos"), "reliable");
  EXPECT_EQ(reader.channels().at(2).schema_id, 0);

  const Statistics& statistics = reader.statistics();
  EXPECT_EQ(statistics.message_count, 400u);
  EXPECT_EQ(statistics.schema_count, 2u);
  EXPECT_EQ(statistics.channel_count, 3u);
  EXPECT_EQ(statistics.metadata_count, 2u);
  EXPECT_EQ(statistics.attachment_count, 1u);
  EXPECT_GT(statistics.chunk_count, 5u);
  EXPECT_EQ(statistics.chunk_count, reader.chunk_indexes().size());
  EXPECT_EQ(statistics.channel_message_counts.at(0), 134u);
  EXPECT_EQ(statistics.channel_message_counts.at(1), 133u);
  EXPECT_EQ(statistics.channel_message_counts.at(2), 133u);
  EXPECT_EQ(statistics.message_start_time, 1'000'000'000ull);
  EXPECT_EQ(statistics.message_end_time, 1'000'000'000ull + 397 * 1000ull + 500'000ull);
  EXPECT_EQ(reader.first_chunk_compression(), std::string(compression_name(GetParam())));

  const std::vector<Metadata> metadata = reader.read_metadata();
  ASSERT_EQ(metadata.size(), 2u);
  EXPECT_EQ(metadata[0].name, "session");
  EXPECT_EQ(metadata[0].metadata.at("host"), "robot-1");
  EXPECT_EQ(metadata[1].metadata.at("/sorter.threshold"), "0.7");
  const std::vector<Attachment> attachments = reader.read_attachments();
  ASSERT_EQ(attachments.size(), 1u);
  EXPECT_EQ(attachments[0].name, "calibration.yaml");
  EXPECT_EQ(attachments[0].media_type, "text/yaml");
  EXPECT_EQ(attachments[0].log_time, 42u);
  EXPECT_EQ(attachments[0].create_time, 41u);
  EXPECT_EQ(attachments[0].data, payload(333, 99));
  EXPECT_NE(attachments[0].crc, 0u);

  // File order: exactly what was written.
  std::size_t index = 0;
  const std::uint64_t visited = reader.read_messages([&](const MessageView& message) {
    const WrittenMessage& expected = written.at(index++);
    EXPECT_EQ(message.channel->id, expected.channel);
    EXPECT_EQ(message.sequence, expected.sequence);
    EXPECT_EQ(message.log_time, expected.log_time);
    EXPECT_EQ(message.publish_time, expected.publish_time);
    EXPECT_TRUE(std::vector<std::uint8_t>(message.data, message.data + message.size) == expected.data)
        << "payload of message " << expected.sequence;
    EXPECT_EQ(message.schema == nullptr, expected.channel == 2);
    return true;
  });
  EXPECT_EQ(visited, 400u);

  // Log-time order: sorted, and the same messages.
  std::vector<std::uint32_t> sequences;
  std::uint64_t previous = 0;
  reader.read_messages(
      [&](const MessageView& message) {
        EXPECT_GE(message.log_time, previous);
        previous = message.log_time;
        sequences.push_back(message.sequence);
        EXPECT_TRUE(std::vector<std::uint8_t>(message.data, message.data + message.size) ==
                    written.at(message.sequence).data);
        return true;
      },
      ReadOrder::log_time);
  ASSERT_EQ(sequences.size(), 400u);
  std::sort(sequences.begin(), sequences.end());
  for (std::uint32_t i = 0; i < 400; ++i) ASSERT_EQ(sequences[i], i);

  // Early stop.
  EXPECT_EQ(reader.read_messages([](const MessageView&) { return false; }), 1u);

  // Message indexes: every message is indexed once, at the offset of a message record of its
  // channel inside the chunk; chunk index fields match the chunk records.
  const std::vector<std::uint8_t> bytes = file_bytes(path);
  std::uint64_t indexed = 0;
  for (const ChunkIndex& chunk : reader.chunk_indexes()) {
    ASSERT_EQ(bytes.at(chunk.chunk_start_offset), static_cast<std::uint8_t>(Opcode::chunk));
    EXPECT_EQ(u64_at(bytes, chunk.chunk_start_offset + 1) + kRecordPrefixSize, chunk.chunk_length);
    EXPECT_EQ(chunk.compression, std::string(compression_name(GetParam())));
    if (GetParam() == Compression::none) {
      EXPECT_EQ(chunk.compressed_size, chunk.uncompressed_size);
    }
    std::uint64_t index_bytes = 0;
    for (const auto& [channel, offset] : chunk.message_index_offsets) {
      ASSERT_EQ(bytes.at(offset), static_cast<std::uint8_t>(Opcode::message_index));
      const std::uint64_t length = u64_at(bytes, offset + 1);
      const MessageIndex message_index =
          parse_message_index(RecordView{bytes[offset], bytes.data() + offset + 9, length, offset, false, 0});
      EXPECT_EQ(message_index.channel_id, channel);
      for (const auto& entry : message_index.records) {
        EXPECT_GE(entry.first, chunk.message_start_time);
        EXPECT_LE(entry.first, chunk.message_end_time);
        EXPECT_LT(entry.second, chunk.uncompressed_size);
      }
      indexed += message_index.records.size();
      index_bytes += kRecordPrefixSize + length;
    }
    EXPECT_EQ(index_bytes, chunk.message_index_length);
  }
  EXPECT_EQ(indexed, 400u);

  // Summary offsets name the groups; Data End holds the data section CRC of everything before it.
  const Footer& footer = reader.footer();
  std::vector<std::uint8_t> groups;
  for (std::uint64_t at = footer.summary_offset_start; at < bytes.size() - 8 - kFooterRecordSize;) {
    const std::uint64_t length = u64_at(bytes, at + 1);
    const SummaryOffset offset = parse_summary_offset(RecordView{bytes[at], bytes.data() + at + 9, length, at, false, 0});
    EXPECT_EQ(bytes.at(offset.group_start), offset.group_opcode);
    groups.push_back(offset.group_opcode);
    at += kRecordPrefixSize + length;
  }
  EXPECT_EQ(groups, (std::vector<std::uint8_t>{0x03, 0x04, 0x0B, 0x08, 0x0A, 0x0D}));
  const std::uint64_t data_end = footer.summary_start - kRecordPrefixSize - 4;
  ASSERT_EQ(bytes.at(data_end), static_cast<std::uint8_t>(Opcode::data_end));
  const std::uint32_t stored_crc = static_cast<std::uint32_t>(u64_at(bytes, data_end + 9) & 0xFFFFFFFFu);
  EXPECT_EQ(stored_crc, crc32(bytes.data(), data_end));
  EXPECT_NE(footer.summary_crc, 0u);
  std::remove(path.c_str());
}

INSTANTIATE_TEST_SUITE_P(Compressions, RoundTrip,
                         ::testing::Values(Compression::none, Compression::zstd, Compression::lz4),
                         [](const ::testing::TestParamInfo<Compression>& info) {
                           return info.param == Compression::none ? std::string("none")
                                                                  : std::string(compression_name(info.param));
                         });

TEST(McapRecords, EncodeTheSpecifiedByteLayout) {
  ByteBuffer out;
  append_record(out, Channel{7, 3, "/t", "cdr", {{"k", "v"}}});
  const std::vector<std::uint8_t> expected = {
      0x04,                                            // opcode
      31, 0, 0, 0, 0, 0, 0, 0,                         // content length
      7, 0, 3, 0,                                      // id, schema id
      2, 0, 0, 0, '/', 't',                            // topic
      3, 0, 0, 0, 'c', 'd', 'r',                       // message encoding
      10, 0, 0, 0, 1, 0, 0, 0, 'k', 1, 0, 0, 0, 'v'};  // metadata map
  EXPECT_EQ(out, expected);

  out.clear();
  append_message(out, MessageHeader{2, 5, 0x0102030405060708ull, 9}, reinterpret_cast<const std::uint8_t*>("ab"), 2);
  const std::vector<std::uint8_t> message = {0x05, 24, 0, 0, 0, 0, 0, 0, 0, 2, 0, 5, 0, 0, 0, 8, 7, 6, 5, 4, 3,
                                             2,    1,  9, 0, 0, 0, 0, 0, 0, 0, 'a', 'b'};
  EXPECT_EQ(out, message);
}

TEST(McapRecords, EveryRecordParsesBackToItsFields) {
  const auto view = [](const ByteBuffer& bytes) {
    return RecordView{bytes[0], bytes.data() + 9, u64_at(bytes, 1), 0, false, 0};
  };
  ByteBuffer out;
  append_record(out, Header{"ros2", "lib"});
  EXPECT_EQ(parse_header(view(out)).library, "lib");
  out.clear();
  append_record(out, Footer{11, 22, 33});
  EXPECT_EQ(parse_footer(view(out)).summary_offset_start, 22u);
  EXPECT_EQ(out.size(), kFooterRecordSize);
  out.clear();
  ChunkIndex chunk_index{1, 2, 3, 4, {{5, 6}, {7, 8}}, 9, "zstd", 10, 11};
  append_record(out, chunk_index);
  const ChunkIndex parsed_index = parse_chunk_index(view(out));
  EXPECT_EQ(parsed_index.message_index_offsets, chunk_index.message_index_offsets);
  EXPECT_EQ(parsed_index.compression, "zstd");
  EXPECT_EQ(parsed_index.uncompressed_size, 11u);
  out.clear();
  append_record(out, AttachmentIndex{1, 2, 3, 4, 5, "n", "m"});
  EXPECT_EQ(parse_attachment_index(view(out)).media_type, "m");
  out.clear();
  Statistics statistics;
  statistics.message_count = 12;
  statistics.schema_count = 2;
  statistics.chunk_count = 3;
  statistics.channel_message_counts = {{1, 5}, {2, 7}};
  append_record(out, statistics);
  const Statistics parsed_statistics = parse_statistics(view(out));
  EXPECT_EQ(parsed_statistics.message_count, 12u);
  EXPECT_EQ(parsed_statistics.chunk_count, 3u);
  EXPECT_EQ(parsed_statistics.channel_message_counts, statistics.channel_message_counts);
  out.clear();
  append_record(out, MetadataIndex{100, 50, "session"});
  EXPECT_EQ(parse_metadata_index(view(out)).length, 50u);
  out.clear();
  append_record(out, SummaryOffset{0x08, 1000, 200});
  EXPECT_EQ(parse_summary_offset(view(out)).group_length, 200u);
  out.clear();
  append_record(out, DataEnd{0xDEADBEEF});
  EXPECT_EQ(parse_data_end(view(out)).data_section_crc, 0xDEADBEEFu);
  out.clear();
  append_record(out, MessageIndex{4, {{10, 0}, {20, 40}}});
  EXPECT_EQ(parse_message_index(view(out)).records.at(1).second, 40u);
  out.clear();
  append_record(out, Schema{3, "s", "omgidl", {1, 2, 3}});
  EXPECT_TRUE(parse_schema(view(out)) == (Schema{3, "s", "omgidl", {1, 2, 3}}));
}

TEST(McapWriterTest, ManyChannelsEmptyFileAndErrors) {
  const std::string path = temp_path("many_channels");
  {
    McapWriter writer(path, McapWriterOptions{});
    const std::uint16_t schema = writer.add_schema("S", "omgidl", std::string("struct S {};"));
    for (int i = 0; i < 1000; ++i) writer.add_channel(schema, "/topic_" + std::to_string(i), "cdr");
    for (int i = 0; i < 1000; ++i) {
      const std::vector<std::uint8_t> data = payload(static_cast<std::size_t>(i % 5), static_cast<std::uint32_t>(i));
      writer.write_message(static_cast<std::uint16_t>(i), 0, static_cast<std::uint64_t>(1000 - i), 0, data);
    }
    try {
      writer.write_message(5000, 0, 0, 0, nullptr, 0);
      ADD_FAILURE() << "unknown channel accepted";
    } catch (const McapError& error) {
      EXPECT_NE(std::string(error.what()).find(path), std::string::npos);
      EXPECT_NE(std::string(error.what()).find("unknown channel id 5000"), std::string::npos);
    }
    EXPECT_THROW(writer.add_channel(9, "/x", "cdr"), McapError);
  }  // the destructor closes
  McapReader reader(path);
  EXPECT_EQ(reader.channels().size(), 1000u);
  EXPECT_EQ(reader.statistics().message_count, 1000u);
  EXPECT_EQ(reader.statistics().channel_message_counts.at(999), 1u);
  std::uint64_t previous = 0;
  std::uint64_t count = 0;
  reader.read_messages(
      [&](const MessageView& message) {
        EXPECT_GE(message.log_time, previous);
        previous = message.log_time;
        EXPECT_EQ(message.channel->topic, "/topic_" + std::to_string(1000 - message.log_time));
        ++count;
        return true;
      },
      ReadOrder::log_time);
  EXPECT_EQ(count, 1000u);

  const std::string empty = temp_path("empty");
  { McapWriter writer(empty, McapWriterOptions{}); }
  McapReader empty_reader(empty);
  EXPECT_EQ(empty_reader.statistics().message_count, 0u);
  EXPECT_EQ(empty_reader.read_messages([](const MessageView&) { return true; }), 0u);
  EXPECT_TRUE(empty_reader.chunk_indexes().empty());
  std::remove(path.c_str());
  std::remove(empty.c_str());
}

// A chunk closes before a message that would overflow its buffer (chunk_size + 1/8), not after: the buffer never
// grows, and each chunk stays within it. Every message still comes back, in order, with its own bytes.
TEST(McapWriterTest, ChunksCloseBeforeAMessageThatWouldOverflowThem) {
  for (const Compression compression : {Compression::zstd, Compression::none}) {
    const std::string path = temp_path("chunk_bound");
    McapWriterOptions options;
    options.compression = compression;
    options.chunk_size = 1000;
    std::vector<std::size_t> sizes;
    {
      McapWriter writer(path, options);
      const std::uint16_t schema = writer.add_schema("S", "omgidl", std::string("struct S {};"));
      writer.add_channel(schema, "/t", "cdr");
      for (std::uint32_t i = 0; i < 200; ++i) {
        sizes.push_back(60 + (i * 37) % 240);  // 60..299 bytes: some land past 1000 but within 1125, some not
        writer.write_message(0, i, 1000 + i, 0, payload(sizes.back(), i));
      }
    }
    McapReader reader(path);
    ASSERT_GT(reader.chunk_indexes().size(), 10u);
    for (const ChunkIndex& chunk : reader.chunk_indexes()) EXPECT_LE(chunk.uncompressed_size, 1125u);
    std::uint32_t next = 0;
    reader.read_messages(
        [&](const MessageView& m) {
          EXPECT_EQ(m.sequence, next);
          EXPECT_EQ(m.log_time, 1000u + next);
          const std::vector<std::uint8_t> expected = payload(sizes.at(next), next);
          EXPECT_TRUE(m.size == expected.size() && std::equal(expected.begin(), expected.end(), m.data));
          ++next;
          return true;
        },
        ReadOrder::file);
    EXPECT_EQ(next, 200u);
    std::remove(path.c_str());
  }
}

}  // namespace

