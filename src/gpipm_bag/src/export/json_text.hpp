#pragma once

// JSON of decoded CDR values (nlohmann-json), for the JSONL export and the sequence cells of the CSV export.

#include <nlohmann/json.hpp>

#include <cstddef>
#include <cstdint>
#include <string>

#include "gpipm_bag/cdr_decoder.hpp"

namespace gpipm::bag::detail {

// Objects keep their members in the order written: a message's fields in the schema's order.
using Json = nlohmann::ordered_json;

struct JsonOptions {
  // Byte blocks longer than this become {"bytes": n, "fnv1a": "<16 hex digits>"} unless full_bytes.
  std::size_t byte_summary_limit = 64;
  bool full_bytes = false;
};

// 64-bit FNV-1a of the bytes.
std::uint64_t fnv1a64(const std::uint8_t* data, std::size_t size);

// Shortest text that reads back to the same value (a float32 as a float32); for finite values.
std::string shortest_number_text(double value, bool is_float32);
Json to_json(const DecodedValue& value, const JsonOptions& options);
// One line of JSON; bytes that are not valid UTF-8 become U+FFFD, so the output is always valid JSON.
std::string json_line(const Json& json);

}  // namespace gpipm::bag::detail
