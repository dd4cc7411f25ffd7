// Our files read by an independent reader: @mcap/core (the MCAP project's TypeScript reader, versions pinned in
// test/interop/package-lock.json, installed with `npm ci` into the build tree) with CRC validation on, for each
// compression mode. Message counts, payload bytes and checksums per topic, schemas, channels and metadata must be
// what this test wrote. Skips, saying why, where node or npm is missing or the registry cannot be reached.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "gpipm_bag/mcap_reader.hpp"
#include "gpipm_bag/mcap_recover.hpp"
#include "gpipm_bag/mcap_writer.hpp"
#include "shell_command.hpp"

using namespace gpipm::bag;
namespace fs = std::filesystem;

namespace {

using test::run_shell;

uint32_t fnv1a(const std::vector<uint8_t>& bytes, uint32_t hash) {
  for (uint8_t b : bytes) hash = (hash ^ b) * 16777619u;
  return hash;
}

struct Expected {
  uint64_t messages = 0, bytes = 0;
  uint32_t fnv = 2166136261u;
};

// Two topics, several chunks, messages of 0 to 300 000 bytes, metadata; returns what each topic holds.
std::map<std::string, Expected> write_file(const std::string& path, Compression compression) {
  McapWriterOptions options;
  options.compression = compression;
  options.chunk_size = 1 << 20;
  options.profile = "gpipm";
  McapWriter writer(path, options);
  const uint16_t schema =
      writer.add_schema("std_msgs/msg/String", "ros2msg", std::string("string data\n"));
  const uint16_t chatter = writer.add_channel(schema, "/chatter", "cdr", {{"qos", "reliable"}});
  const uint16_t big = writer.add_channel(schema, "/big", "cdr");
  writer.add_metadata("session", {{"launch", "demo.launch.yaml"}});
  std::map<std::string, Expected> expected;
  for (uint32_t i = 0; i < 100; ++i) {
    std::vector<uint8_t> small(i % 50);
    for (size_t k = 0; k < small.size(); ++k) small[k] = static_cast<uint8_t>(k + i);
    writer.write_message(chatter, i, 1000 + i, 1000 + i, small);
    auto& e = expected["/chatter"];
    ++e.messages;
    e.bytes += small.size();
    e.fnv = fnv1a(small, e.fnv);
    if (i % 10 == 0) {
      // One payload larger than a chunk: uncompressed, it becomes a chunk of its own (the zero-copy path).
      std::vector<uint8_t> payload(i == 50 ? 1600000 : 300000);
      for (size_t k = 0; k < payload.size(); ++k) payload[k] = static_cast<uint8_t>((k * 7 + i) % 251);
      writer.write_message(big, i, 1000 + i, 1000 + i, payload);
      auto& b = expected["/big"];
      ++b.messages;
      b.bytes += payload.size();
      b.fnv = fnv1a(payload, b.fnv);
    }
  }
  return expected;
}

// The directory holding the @mcap/core reader (installed once), or "" when node or npm is missing.
std::string mcap_core_dir(std::string& why) {
  if (run_shell("command -v node && command -v npm").exit_code != 0) {
    why = "node or npm not installed";
    return "";
  }
  const fs::path dir = GPIPM_BAG_INTEROP_DIR;
  if (!fs::exists(dir / "node_modules/@mcap/core")) {
    const auto install = run_shell("cd '" + dir.string() + "' && npm ci --no-audit --no-fund");
    if (install.exit_code != 0) {
      why = "npm ci failed (no registry?):\n" + install.output;
      return "";
    }
  }
  return dir.string();
}

TEST(McapInterop, McapCoreReadsEveryCompressionModeWithCrcsValidated) {
  std::string why;
  const fs::path dir = mcap_core_dir(why);
  if (dir.empty()) GTEST_SKIP() << why;
  for (const auto& [compression, name] : {std::pair{Compression::none, "none"}, {Compression::zstd, "zstd"},
                                          {Compression::lz4, "lz4"}}) {
    SCOPED_TRACE(name);
    const std::string path = "/tmp/gpipm_mcap_interop_" + std::to_string(getpid()) + "_" + name + ".mcap";
    const auto expected = write_file(path, compression);
    const auto r = run_shell("node '" + (dir / "read_with_mcap_core.cjs").string() + "' '" + path + "'");
    std::remove(path.c_str());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const std::string& o = r.output;
    EXPECT_NE(o.find("\"statistics_messages\":110"), std::string::npos) << o;
    EXPECT_NE(o.find("\"schemas\":[\"std_msgs/msg/String|ros2msg\"]"), std::string::npos) << o;
    EXPECT_NE(o.find("\"channels\":[\"/chatter|cdr\",\"/big|cdr\"]"), std::string::npos) << o;
    EXPECT_NE(o.find("\"metadata\":[\"session\"]"), std::string::npos) << o;
    for (const auto& [topic, e] : expected) {
      const std::string entry = "\"" + topic + "\":{\"messages\":" + std::to_string(e.messages) +
                                ",\"bytes\":" + std::to_string(e.bytes) + ",\"fnv\":" + std::to_string(e.fnv) + "}";
      EXPECT_NE(o.find(entry), std::string::npos) << "expected " << entry << " in " << o;
    }
    EXPECT_NE(o.find("\"Footer\":1"), std::string::npos) << o;
  }
}

// A file recovered past a damaged chunk is a valid MCAP file for the independent reader too.
TEST(McapInterop, McapCoreReadsARecoveredFile) {
  std::string why;
  const fs::path dir = mcap_core_dir(why);
  if (dir.empty()) GTEST_SKIP() << why;
  const std::string path = "/tmp/gpipm_mcap_interop_" + std::to_string(getpid()) + "_damaged.mcap";
  const std::string fixed = path + ".recovered.mcap";
  write_file(path, Compression::zstd);
  std::vector<ChunkIndex> chunks;
  {
    const McapReader reader(path);
    chunks = reader.chunk_indexes();
  }
  ASSERT_GE(chunks.size(), 3u);
  {
    std::fstream file(path, std::ios::binary | std::ios::in | std::ios::out);
    file.seekp(static_cast<std::streamoff>(chunks[1].chunk_start_offset + chunks[1].chunk_length / 2));
    file.write(std::string(64, '\x77').data(), 64);
  }
  const RecoverReport report = recover(path, fixed);
  ASSERT_EQ(report.lost_chunks.size(), 1u);
  ASSERT_TRUE(report.lost_messages.has_value());
  const auto r = run_shell("node '" + (dir / "read_with_mcap_core.cjs").string() + "' '" + fixed + "'");
  std::remove(path.c_str());
  std::remove(fixed.c_str());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("\"statistics_messages\":" + std::to_string(110 - *report.lost_messages)), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("\"Footer\":1"), std::string::npos) << r.output;
}

}  // namespace
