#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "gpipm_bag/compression.hpp"

namespace gpipm::bag {

struct RecoverOptions {
  Compression compression = Compression::zstd;
  std::size_t chunk_size = 4 * 1024 * 1024;
};

// Bytes of the input that were skipped: from a record that could not be read to where reading resumed.
struct DamagedRange {
  std::uint64_t offset = 0;
  std::uint64_t length = 0;
  std::string reason;  // the first problem found there (names the file and offset)
};

// A chunk the input's chunk index lists but that could not be read.
struct LostChunk {
  std::uint64_t offset = 0;
  std::uint64_t length = 0;
  std::uint64_t message_start_time = 0;  // log times, ns, from the chunk index
  std::uint64_t message_end_time = 0;
  bool messages_known = false;  // its Message Index records (or their total size) gave the counts
  std::uint64_t messages = 0;
  std::map<std::string, std::uint64_t> messages_by_topic;  // when its Message Index records were readable
};

struct RecoverReport {
  std::uint64_t input_size = 0;
  std::uint64_t valid_bytes = 0;  // bytes of the input in complete, valid records that were read
  bool input_complete = false;    // the input reached its Data End record with nothing skipped
  std::string stop_reason;        // the first problem (empty when complete)
  std::uint64_t messages = 0;
  std::uint64_t chunks = 0;  // complete chunks read from the input
  std::uint64_t schemas = 0;
  std::uint64_t channels = 0;
  std::uint64_t metadata = 0;
  std::uint64_t attachments = 0;

  // Where the input was damaged and what that cost.
  bool used_summary = false;     // the input's summary (chunk index) located the records past damage
  std::string summary_problem;   // why the summary could not be used (empty when used or not needed)
  std::vector<DamagedRange> damaged;
  std::vector<LostChunk> lost_chunks;  // only known from a readable chunk index
  std::optional<std::uint64_t> lost_messages;  // the input's statistics minus what was kept
  std::map<std::string, std::uint64_t> lost_messages_by_topic;  // idem, per topic
  std::uint64_t orphan_messages = 0;  // messages dropped because their channel's definition was lost

  // Nothing of the input could be kept (no message, metadata or attachment) although it was damaged.
  bool nothing_kept() const { return !input_complete && messages == 0 && metadata == 0 && attachments == 0; }
};

// Rewrites the MCAP file at in_path, which may lack its footer and summary (a killed writer, a full
// disk) or hold damaged records, into a valid file at out_path: every complete, valid record (chunks
// whole or not at all), with ids, payloads and times unchanged and a new summary. Past damage,
// reading resumes at the next chunk (or metadata, attachment) the input's chunk index lists when its
// summary is readable, else at the next record that reads as a valid chunk. The report says what was
// lost. Throws McapError when in_path is not an MCAP file or out_path cannot be written.
RecoverReport recover(const std::string& in_path, const std::string& out_path, const RecoverOptions& options = {});

}  // namespace gpipm::bag
