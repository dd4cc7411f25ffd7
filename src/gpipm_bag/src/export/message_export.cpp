#include "gpipm_bag/message_export.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <system_error>

#include "gpipm_bag/cdr_decoder.hpp"
#include "json_text.hpp"
#include <fmt/format.h>
#include "media_files.hpp"

namespace gpipm::bag {

namespace {

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// The IDL name's last component.
// "PointCloud2" of "sensor_msgs/msg/PointCloud2", "sensor_msgs::msg::dds_::PointCloud2_" or "a::b::PointCloud2".
std::string short_name(const std::string& qualified) {
  std::string name = qualified;
  const std::size_t colons = name.rfind("::");
  const std::size_t slash = name.rfind('/');
  if (colons != std::string::npos && (slash == std::string::npos || colons > slash)) name = name.substr(colons + 2);
  else if (slash != std::string::npos) name = name.substr(slash + 1);
  if (qualified.find("::dds_::") != std::string::npos && !name.empty() && name.back() == '_') name.pop_back();
  return name;
}

void flatten_columns(const StructDef& type, const std::string& prefix, std::vector<std::string>& out, int depth) {
  for (const MemberDef& m : type.members) {
    if (m.type->kind == TypeNode::Kind::structure && depth < 32)
      flatten_columns(*m.type->structure, prefix + m.name + ".", out, depth + 1);
    else
      out.push_back(prefix + m.name);
  }
}

void append_csv_cell(std::string& row, const std::string& cell) {
  if (cell.find_first_of(",\"\r\n") == std::string::npos) {
    row += cell;
    return;
  }
  row += '"';
  for (const char c : cell) {
    if (c == '"') row += '"';
    row += c;
  }
  row += '"';
}

std::string csv_number(double value, bool is_float32) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  return detail::shortest_number_text(value, is_float32);
}

// Cells in the order csv_columns() names them: structures are walked, everything else is one cell.
void flatten_cells(const DecodedValue& value, std::string& row, const detail::JsonOptions& json, int depth) {
  for (const DecodedValue::Field& f : value.fields) {
    const DecodedValue& v = f.value;
    if (v.kind == DecodedValue::Kind::structure && depth < 32) {
      flatten_cells(v, row, json, depth + 1);
      continue;
    }
    row += ',';
    std::string cell;
    switch (v.kind) {
      case DecodedValue::Kind::boolean: cell = v.boolean ? "true" : "false"; break;
      case DecodedValue::Kind::signed_integer: cell = std::to_string(v.signed_integer); break;
      case DecodedValue::Kind::unsigned_integer: cell = std::to_string(v.unsigned_integer); break;
      case DecodedValue::Kind::real: cell = csv_number(v.real, v.is_float32); break;
      case DecodedValue::Kind::text: cell = std::string(v.text); break;
      case DecodedValue::Kind::enumerator:
        cell = v.text.empty() ? std::to_string(v.signed_integer) : std::string(v.text);
        break;
      default: cell = detail::json_line(detail::to_json(v, json)); break;
    }
    append_csv_cell(row, cell);
  }
}

struct TopicSchema {
  MessageSchema schema;
  const StructDef* root;
};

std::string index_name(const std::string& slug, std::uint64_t index, const char* extension) {
  return fmt::format("{}_{:06}{}", slug, index, extension);
}

void make_directory(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw ExportError("cannot create directory " + dir + ": " + ec.message());
}

}  // namespace

ExportFormat export_format_from_name(const std::string& name) {
  if (name == "jsonl") return ExportFormat::jsonl;
  if (name == "csv") return ExportFormat::csv;
  throw std::invalid_argument("unknown export format '" + name + "' (expected csv or jsonl)");
}

std::string topic_slug(const std::string& topic) {
  std::string slug;
  for (const char c : topic) {
    const bool keep = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-';
    if (keep) slug += c;
    else if (!slug.empty() && slug.back() != '_') slug += '_';
  }
  while (!slug.empty() && slug.back() == '_') slug.pop_back();
  return slug.empty() ? "topic" : slug;
}

std::vector<std::string> csv_columns(const StructDef& type) {
  std::vector<std::string> columns;
  flatten_columns(type, "", columns, 0);
  return columns;
}

namespace {

// The channels of the exported topic, each with its schema parsed (once per schema).
struct TopicChannels {
  std::map<std::uint16_t, std::shared_ptr<TopicSchema>> by_channel;
  std::uint64_t total = 0;  // messages, as the statistics count them
  std::string type_name;
};

std::shared_ptr<TopicSchema> parse_topic_schema(const Schema& schema, const std::string& topic) {
  try {
    const std::string_view text(reinterpret_cast<const char*>(schema.data.data()), schema.data.size());
    MessageSchema model = schema.encoding == "ros2msg" ? MessageSchema::from_ros2msg(text, schema.name)
                                                       : MessageSchema::from_omgidl(text);
    const StructDef* root = &model.root(schema.name);
    return std::make_shared<TopicSchema>(TopicSchema{std::move(model), root});
  } catch (const SchemaError& e) {
    throw ExportError(topic + ": schema '" + schema.name + "': " + e.what());
  }
}

// The schema of a channel of the topic, checked for what the export decodes.
const Schema& decodable_schema(const McapReader& reader, std::uint16_t id, const Channel& channel,
                               const std::string& topic) {
  if (channel.message_encoding != "cdr")
    throw ExportError(topic + ": message encoding '" + channel.message_encoding + "' (only cdr is decoded)");
  const auto schema_it = reader.schemas().find(channel.schema_id);
  if (schema_it == reader.schemas().end())
    throw ExportError(topic + ": channel " + std::to_string(id) + " has no schema to decode with");
  const Schema& schema = schema_it->second;
  if (schema.encoding != "omgidl" && schema.encoding != "ros2msg")
    throw ExportError(topic + ": schema '" + schema.name + "' has encoding '" + schema.encoding +
                      "' (ros2msg and omgidl are decoded)");
  return schema;
}

TopicChannels topic_channels(const McapReader& reader, const std::string& topic) {
  TopicChannels found;
  std::map<std::uint16_t, std::shared_ptr<TopicSchema>> by_schema;
  std::string topics;
  for (const auto& [id, channel] : reader.channels()) {
    topics += (topics.empty() ? "" : ", ") + channel.topic;
    if (channel.topic != topic) continue;
    const Schema& schema = decodable_schema(reader, id, channel, topic);
    if (!found.type_name.empty() && found.type_name != schema.name)
      throw ExportError(topic + ": channels carry different types (" + found.type_name + " and " + schema.name + ")");
    found.type_name = schema.name;
    auto& parsed = by_schema[schema.id];
    if (!parsed) parsed = parse_topic_schema(schema, topic);
    found.by_channel[id] = parsed;
    const auto count = reader.statistics().channel_message_counts.find(id);
    if (count != reader.statistics().channel_message_counts.end()) found.total += count->second;
  }
  if (found.by_channel.empty())
    throw ExportError("topic '" + topic + "' is not in " + reader.path() +
                      " (topics: " + (topics.empty() ? std::string("none") : topics) + ")");
  return found;
}

// Which messages also go to media files (PointCloud2 to PCD, Image to PNG), named after the topic and index.
class MediaWriter {
 public:
  MediaWriter(const ExportOptions& options, const std::string& type_name) : options_(options) {
    const std::string short_type = short_name(type_name);
    is_cloud_ = ends_with(short_type, "PointCloud2") && !options.pcd_dir.empty();
    is_image_ = short_type == "Image" && !options.png_dir.empty();
    if (is_cloud_) make_directory(options.pcd_dir);
    if (is_image_) make_directory(options.png_dir);
    slug_ = topic_slug(options.topic);
  }

  // The file name written for message `index` ("" when none), counted in `summary`.
  std::string write(const DecodedValue& value, std::uint64_t index, ExportSummary& summary) const {
    if (is_cloud_) {
      const std::string file = index_name(slug_, index, ".pcd");
      detail::write_point_cloud_pcd(value, (std::filesystem::path(options_.pcd_dir) / file).string());
      ++summary.pcd_files;
      return file;
    }
    if (is_image_) {
      const std::string file = index_name(slug_, index, ".png");
      detail::write_image_png(value, (std::filesystem::path(options_.png_dir) / file).string());
      ++summary.png_files;
      return file;
    }
    return "";
  }

 private:
  const ExportOptions& options_;
  bool is_cloud_ = false, is_image_ = false;
  std::string slug_;
};

std::string csv_header(const StructDef& root) {
  std::string line = "log_time,publish_time";
  for (const std::string& c : csv_columns(root)) {
    line += ',';
    append_csv_cell(line, c);
  }
  return line + "\r\n";
}

// One message as its JSONL line or CSV row.
std::string format_row(const MessageView& m, const DecodedValue& value, const std::string& media_file,
                       const ExportOptions& options, const detail::JsonOptions& json) {
  if (options.format == ExportFormat::jsonl) {
    detail::Json row = {{"log_time", m.log_time}, {"publish_time", m.publish_time}, {"topic", options.topic},
                        {"message", detail::to_json(value, json)}};
    if (!media_file.empty()) row["file"] = media_file;
    return detail::json_line(row) + "\n";
  }
  std::string line = std::to_string(m.log_time) + "," + std::to_string(m.publish_time);
  flatten_cells(value, line, json, 0);
  return line + "\r\n";
}

}  // namespace

ExportSummary export_topic(const McapReader& reader, const ExportOptions& options, std::ostream& out) {
  const TopicChannels channels = topic_channels(reader, options.topic);
  const MediaWriter media(options, channels.type_name);
  detail::JsonOptions json;
  json.byte_summary_limit = options.byte_summary_limit;
  json.full_bytes = options.full_bytes;
  ExportSummary summary;
  summary.type_name = channels.type_name;
  if (options.format == ExportFormat::csv) out << csv_header(*channels.by_channel.begin()->second->root);

  reader.read_messages(
      [&](const MessageView& m) {
        const auto it = channels.by_channel.find(m.channel->id);
        if (it == channels.by_channel.end()) return true;
        const std::uint64_t index = summary.messages;
        const auto where = [&]() {
          return options.topic + " message " + std::to_string(index) + " (log_time " + std::to_string(m.log_time) + ")";
        };
        DecodedValue value;
        std::string media_file;
        try {
          value = decode_cdr(*it->second->root, m.data, m.size);
          media_file = media.write(value, index, summary);
        } catch (const std::runtime_error& e) {  // CdrDecodeError, or a media file that cannot be written
          throw ExportError(where() + ": " + e.what());
        }
        out << format_row(m, value, media_file, options, json);
        if (!out) throw ExportError(where() + ": writing the output failed");
        ++summary.messages;
        if (options.progress) options.progress(summary.messages, channels.total);
        return true;
      },
      ReadOrder::log_time);
  out.flush();
  return summary;
}

}  // namespace gpipm::bag
