#pragma once
// `gpipm bag info --json`: what is in an MCAP file as one JSON object (nlohmann-json).
#include <nlohmann/json.hpp>

#include <string>

#include "gpipm_bag/mcap_reader.hpp"

namespace gpipm::bag::cli {

// path, size, profile, library, messages, start_ns, end_ns, duration_s, chunks, compression (chunks per
// compression), topics (topic, type, encoding, messages, rate_hz), metadata (name, entries), attachments.
nlohmann::ordered_json info_json(const McapReader& reader, const std::string& path);

}  // namespace gpipm::bag::cli
