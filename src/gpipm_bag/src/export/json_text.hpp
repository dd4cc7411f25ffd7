#pragma once

// JSON text of decoded CDR values, for the JSONL export and the sequence cells of the CSV export.

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "gpipm_bag/cdr_decoder.hpp"

namespace gpipm::bag::detail {

struct JsonOptions {
  // Byte blocks longer than this become {"bytes": n, "fnv1a": "<16 hex digits>"} unless full_bytes.
  std::size_t byte_summary_limit = 64;
  bool full_bytes = false;
};

// 64-bit FNV-1a of the bytes.
std::uint64_t fnv1a64(const std::uint8_t* data, std::size_t size);

// Appends `text` as a JSON string literal; control characters are escaped and bytes that are not
// valid UTF-8 become U+FFFD, so the output is always valid JSON.
void append_json_string(std::string& out, std::string_view text);
// Shortest text that reads back to the same value; NaN and infinities become null.
void append_json_number(std::string& out, double value, bool is_float32);
void append_json(std::string& out, const DecodedValue& value, const JsonOptions& options);

}  // namespace gpipm::bag::detail
