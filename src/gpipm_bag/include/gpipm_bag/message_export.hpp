#pragma once

// `gpipm bag export`: the messages of one topic of an MCAP file, decoded with the omgidl schema the
// file stores, as JSON Lines or CSV rows a notebook reads; PointCloud2 messages also as PCD files
// and Image messages as PNG files.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "gpipm_bag/mcap_reader.hpp"
#include "gpipm_bag/message_schema.hpp"

namespace gpipm::bag {

// A topic that is not in the file, a schema that is not omgidl, a message that does not decode, a
// media file that cannot be written: the message names the topic, the message index and its log time.
class ExportError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class ExportFormat { jsonl, csv };
// "jsonl" / "csv"; throws std::invalid_argument otherwise.
ExportFormat export_format_from_name(const std::string& name);

struct ExportOptions {
  std::string topic;
  ExportFormat format = ExportFormat::jsonl;
  // JSONL: octet sequences longer than this are written as {"bytes": n, "fnv1a": "..."}.
  std::size_t byte_summary_limit = 64;
  bool full_bytes = false;
  // Where PointCloud2 messages go as <topic-slug>_<index>.pcd and Image messages as
  // <topic-slug>_<index>.png; empty: not written. Created if missing.
  std::string pcd_dir;
  std::string png_dir;
  // Called after every message with (messages done, messages on the topic; 0 if unknown).
  std::function<void(std::uint64_t, std::uint64_t)> progress;
};

struct ExportSummary {
  std::string type_name;
  std::uint64_t messages = 0;
  std::uint64_t pcd_files = 0;
  std::uint64_t png_files = 0;
};

// JSONL: one object per message, {"log_time": ns, "publish_time": ns, "topic": "...", "message": {...}}
// (plus "file": "<name>" when a PCD or PNG file was written for it). NaN and infinities are null.
// CSV: a header row (log_time, publish_time, then the members flattened with '.', e.g.
// header.stamp.sec), then one row per message; sequences and arrays are one cell of JSON text;
// cells are quoted per RFC 4180, rows end in CRLF. Messages are read in log-time order.
ExportSummary export_topic(const McapReader& reader, const ExportOptions& options, std::ostream& out);

// "/camera/points" -> "camera_points": the topic as a file name part.
std::string topic_slug(const std::string& topic);
// The CSV header columns for `type` (without log_time and publish_time).
std::vector<std::string> csv_columns(const StructDef& type);

}  // namespace gpipm::bag
