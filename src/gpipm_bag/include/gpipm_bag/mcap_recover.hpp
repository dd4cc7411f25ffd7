#pragma once

#include <cstdint>
#include <string>

#include "gpipm_bag/compression.hpp"

namespace gpipm::bag {

struct RecoverOptions {
  Compression compression = Compression::zstd;
  std::size_t chunk_size = 4 * 1024 * 1024;
};

struct RecoverReport {
  std::uint64_t input_size = 0;
  std::uint64_t valid_bytes = 0;  // the input's prefix that held complete, valid records
  bool input_complete = false;    // the input reached its Data End record
  std::string stop_reason;        // why reading stopped early (empty when complete)
  std::uint64_t messages = 0;
  std::uint64_t chunks = 0;  // complete chunks read from the input
  std::uint64_t schemas = 0;
  std::uint64_t channels = 0;
  std::uint64_t metadata = 0;
  std::uint64_t attachments = 0;
};

// Rewrites the MCAP file at in_path, which may lack its footer and summary (a killed writer, a full
// disk), into a valid file at out_path: every complete record up to the first incomplete or invalid
// one (chunks whole or not at all), with ids, payloads and times unchanged and a new summary.
// Throws McapError when in_path is not an MCAP file or out_path cannot be written.
RecoverReport recover(const std::string& in_path, const std::string& out_path, const RecoverOptions& options = {});

}  // namespace gpipm::bag
