// `gpipm-bag info|recover` on files this test writes: the table and JSON a user reads, a killed writer's file
// repaired, and bad input reported with the file named.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include <cstdio>
#include <fstream>
#include <string>

#include "gpipm_bag/mcap_reader.hpp"
#include "gpipm_bag/mcap_writer.hpp"
#include "shell_command.hpp"

using namespace gpipm::bag;

namespace {

test::ShellResult run(const std::string& args) { return test::run_shell(std::string(GPIPM_BAG_COMMAND) + " " + args); }

std::string temp_path(const std::string& name) {
  return "/tmp/gpipm_bag_command_" + std::to_string(::getpid()) + "_" + name;
}

// Two topics over one second: 100 small messages and 10 of 1 MB (several chunks), with session metadata.
void write_session(const std::string& path, Compression compression) {
  McapWriterOptions options;
  options.compression = compression;
  options.chunk_size = 1 << 20;
  options.profile = "gpipm";
  McapWriter writer(path, options);
  const uint16_t s = writer.add_schema("std_msgs/msg/String", "ros2msg", std::string("string data\n"));
  const uint16_t a = writer.add_channel(s, "/chatter", "cdr");
  const uint16_t b = writer.add_channel(s, "/big", "cdr");
  writer.add_metadata("session", {{"launch", "bringup/demo.launch.yaml"}, {"host", "test"}});
  const std::vector<uint8_t> small(40, 7), big(1 << 20, 3);
  for (uint32_t i = 0; i <= 100; ++i) {
    const uint64_t t = 1'000'000'000ull + i * 10'000'000ull;
    writer.write_message(a, i, t, t, small);
    if (i % 10 == 0 && i < 100) writer.write_message(b, i / 10, t, t, big);
  }
}

TEST(BagCommand, InfoPrintsTopicsCountsRatesAndMetadata) {
  const std::string path = temp_path("info.mcap");
  write_session(path, Compression::zstd);
  auto r = run("info " + path);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("messages:    111 in 1.000 s"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("zstd"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("/chatter"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("101     101.00"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("launch: bringup/demo.launch.yaml"), std::string::npos) << r.output;
  r = run("info " + path + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  nlohmann::json info;
  ASSERT_NO_THROW(info = nlohmann::json::parse(r.output)) << r.output;
  EXPECT_EQ(info.at("path"), path);
  EXPECT_GT(info.at("compression").at("zstd").get<int>(), 0) << r.output;
  bool big = false;
  for (const nlohmann::json& t : info.at("topics"))
    if (t.at("topic") == "/big") {
      big = true;
      EXPECT_EQ(t.at("type"), "std_msgs/msg/String");
      EXPECT_EQ(t.at("encoding"), "cdr");
      EXPECT_EQ(t.at("messages"), 10);
    }
  EXPECT_TRUE(big) << r.output;
  EXPECT_EQ(info.at("metadata").at(0).at("entries").at("launch"), "bringup/demo.launch.yaml") << r.output;
  std::remove(path.c_str());
}

TEST(BagCommand, RecoverRepairsATruncatedFile) {
  const std::string path = temp_path("cut.mcap"), fixed = temp_path("fixed.mcap");
  write_session(path, Compression::lz4);
  std::ifstream in(path, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(bytes.data(), static_cast<std::streamsize>(bytes.size() * 2 / 3));
  auto r = run("info " + path);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find(path), std::string::npos) << r.output;
  r = run("recover " + path + " -o " + fixed);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("stopped"), std::string::npos) << r.output;
  const McapReader reader(fixed);
  EXPECT_GT(reader.statistics().message_count, 0u);
  EXPECT_LT(reader.statistics().message_count, 111u);
  r = run("info " + fixed);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  std::remove(path.c_str());
  std::remove(fixed.c_str());
}

std::string read_all(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

void write_all(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

// Bytes overwritten in a middle chunk: the chunks after it (located through the chunk index) are kept, and
// the loss is reported.
TEST(BagCommand, RecoverKeepsTheChunksAfterADamagedOne) {
  const std::string path = temp_path("damaged.mcap"), fixed = temp_path("damaged_fixed.mcap");
  write_session(path, Compression::zstd);
  std::vector<ChunkIndex> chunks;
  {
    const McapReader reader(path);
    chunks = reader.chunk_indexes();
  }
  ASSERT_GE(chunks.size(), 5u);
  const ChunkIndex& middle = chunks[chunks.size() / 2];
  std::string bytes = read_all(path);
  for (std::size_t i = 0; i < 256; ++i) bytes[middle.chunk_start_offset + middle.chunk_length / 2 + i] = '\x5a';
  write_all(path, bytes);
  const auto r = run("recover " + path + " -o " + fixed);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("lost chunk at offset " + std::to_string(middle.chunk_start_offset)), std::string::npos)
      << r.output;
  const McapReader reader(fixed);
  std::uint64_t lost = 0;  // the middle chunk's messages, from its message index sizes
  lost = (middle.message_index_length - middle.message_index_offsets.size() * 15) / 16;
  EXPECT_EQ(reader.statistics().message_count, 111u - lost);
  EXPECT_NE(r.output.find("lost " + std::to_string(lost) + " messages in all"), std::string::npos) << r.output;
  std::remove(path.c_str());
  std::remove(fixed.c_str());
}

// One chunk with a bad CRC and nothing else: nothing can be kept, so no file and exit code 1.
TEST(BagCommand, RecoverFailsWhenNothingCanBeKept) {
  const std::string path = temp_path("one_chunk.mcap"), fixed = temp_path("one_chunk_fixed.mcap");
  {
    McapWriter writer(path, McapWriterOptions{});
    const uint16_t s = writer.add_schema("std_msgs/msg/String", "ros2msg", std::string("string data\n"));
    const uint16_t c = writer.add_channel(s, "/chatter", "cdr");
    for (uint32_t i = 0; i < 5; ++i) writer.write_message(c, i, 1000 + i, 1000 + i, std::vector<uint8_t>(40, 7));
  }
  ChunkIndex chunk;
  {
    const McapReader reader(path);
    ASSERT_EQ(reader.chunk_indexes().size(), 1u);
    chunk = reader.chunk_indexes()[0];
  }
  std::string bytes = read_all(path);
  bytes[chunk.chunk_start_offset + 9 + 24] ^= 1;  // the chunk's CRC
  write_all(path, bytes);
  const auto r = run("recover " + path + " -o " + fixed);
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find(path), std::string::npos) << r.output;
  EXPECT_NE(::access(fixed.c_str(), F_OK), 0) << "an empty output was left behind";
  std::remove(path.c_str());
  std::remove(fixed.c_str());
}

TEST(BagCommand, DirectoryGivenForAFile) {
  const std::string dir = temp_path("dir");
  ASSERT_EQ(::mkdir(dir.c_str(), 0755), 0);
  for (const std::string& args : {"info " + dir + "/", "recover " + dir + " -o " + temp_path("never.mcap"),
                                  "play " + dir + " --no-progress"}) {
    const auto r = run(args);
    EXPECT_EQ(r.exit_code, 1) << args << "\n" << r.output;
    EXPECT_NE(r.output.find(dir), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("is a directory"), std::string::npos) << r.output;
  }
  ::rmdir(dir.c_str());
}

// A topic the bag does not hold, or a start past its end: an error naming what the bag holds, exit code 1.
TEST(BagCommand, PlayWithNothingSelected) {
  const std::string path = temp_path("play.mcap");
  write_session(path, Compression::zstd);
  auto r = run("play " + path + " --topic /nope --no-progress");
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("/nope"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("/chatter"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("/big"), std::string::npos) << r.output;
  r = run("play " + path + " --start 5 --no-progress");
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("--start"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("1.000 s"), std::string::npos) << r.output;  // the recording's length
  std::remove(path.c_str());
}

TEST(BagCommand, UsageErrors) {
  EXPECT_EQ(run("info").exit_code, 2);
  EXPECT_EQ(run("recover x.mcap").exit_code, 2);
  const auto r = run("info /nonexistent/file.mcap");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("/nonexistent/file.mcap"), std::string::npos) << r.output;
}

// record and play read their options with CLI11: a bad value is refused (exit 2) before anything starts, naming
// the option; --help is not an error.
TEST(BagCommand, RecordAndPlayRefuseBadValuesNamingTheOption) {
  for (const std::string args : {"record --duration abc", "record --split-size -5", "record --metadata novalue",
                                 "record --no-such-option", "play x.mcap --wait-for-subscribers -1",
                                 "play x.mcap --start -1", "play", "play a.mcap b.mcap"}) {
    const auto r = run(args);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.output;
    const auto dash = args.find("--");
    if (dash == std::string::npos) continue;  // a wrong number of FILEs: no option to name
    const std::string option = args.substr(dash, args.find(' ', dash) - dash);
    EXPECT_NE(r.output.find(option), std::string::npos) << args << "\n" << r.output;
  }
  EXPECT_EQ(run("record --help").exit_code, 0);
  EXPECT_EQ(run("play -h").exit_code, 0);
}

}  // namespace
