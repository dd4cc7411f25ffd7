#include "info_json.hpp"

#include <cmath>
#include <map>

namespace gpipm::bag::cli {

namespace {

using Json = nlohmann::ordered_json;

double rounded(double value, double scale) { return std::round(value * scale) / scale; }

Json topics_json(const McapReader& reader, double duration) {
  Json topics = Json::array();
  const Statistics& st = reader.statistics();
  for (const auto& [id, ch] : reader.channels()) {
    const auto count = st.channel_message_counts.find(id);
    const std::uint64_t n = count == st.channel_message_counts.end() ? 0 : count->second;
    const auto schema = reader.schemas().find(ch.schema_id);
    topics.push_back({{"topic", ch.topic},
                      {"type", schema == reader.schemas().end() ? std::string("(no schema)") : schema->second.name},
                      {"encoding", ch.message_encoding},
                      {"messages", n},
                      {"rate_hz", duration > 0 ? rounded(static_cast<double>(n) / duration, 1e3) : 0.0}});
  }
  return topics;
}

Json metadata_json(const McapReader& reader) {
  Json metadata = Json::array();
  for (const Metadata& m : reader.read_metadata()) {
    Json entries = Json::object();
    for (const auto& [k, v] : m.metadata) entries[k] = v;
    metadata.push_back({{"name", m.name}, {"entries", entries}});
  }
  return metadata;
}

Json attachments_json(const McapReader& reader) {
  Json attachments = Json::array();
  for (const AttachmentIndex& a : reader.attachment_indexes())
    attachments.push_back({{"name", a.name}, {"media_type", a.media_type}, {"bytes", a.data_size}});
  return attachments;
}

}  // namespace

Json info_json(const McapReader& reader, const std::string& path) {
  const Statistics& st = reader.statistics();
  const double duration = st.message_count ? (st.message_end_time - st.message_start_time) * 1e-9 : 0.0;
  std::map<std::string, std::uint64_t> chunks;  // per compression
  for (const ChunkIndex& c : reader.chunk_indexes()) chunks[c.compression.empty() ? "none" : c.compression]++;
  return {{"path", path},
          {"size", reader.file_size()},
          {"profile", reader.header().profile},
          {"library", reader.header().library},
          {"messages", st.message_count},
          {"start_ns", st.message_start_time},
          {"end_ns", st.message_end_time},
          {"duration_s", rounded(duration, 1e9)},
          {"chunks", st.chunk_count},
          {"compression", chunks},
          {"topics", topics_json(reader, duration)},
          {"metadata", metadata_json(reader)},
          {"attachments", attachments_json(reader)}};
}

}  // namespace gpipm::bag::cli
