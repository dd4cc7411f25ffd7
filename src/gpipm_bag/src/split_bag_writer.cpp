#include "gpipm_bag/split_bag_writer.hpp"

#include <cstdio>
#include <utility>

#include "gpipm_bag/mcap_error.hpp"

namespace gpipm::bag {

SplitBagWriter::SplitBagWriter(std::string path, McapWriterOptions writer_options, SplitOptions split,
                               std::vector<std::pair<std::string, KeyValueMap>> session_metadata)
    : path_(std::move(path)),
      writer_options_(std::move(writer_options)),
      split_(split),
      session_metadata_(std::move(session_metadata)) {
  // The first file exists from the start, so a recording that receives nothing is still a valid file.
  open_next(0);
}

SplitBagWriter::~SplitBagWriter() {
  try {
    close();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "[bag] closing %s failed: %s\n", path_.c_str(), e.what());
  }
}

std::string SplitBagWriter::file_name(std::size_t index) const {
  if (split_.max_bytes == 0 && split_.max_duration_ns == 0) return path_;
  std::string stem = path_;
  const std::string suffix = ".mcap";
  if (stem.size() > suffix.size() && stem.compare(stem.size() - suffix.size(), suffix.size(), suffix) == 0)
    stem.resize(stem.size() - suffix.size());
  return stem + "_" + std::to_string(index) + suffix;
}

void SplitBagWriter::open_next(std::uint64_t first_log_time) {
  if (writer_) {
    if (on_close_) on_close_(*writer_);
    writer_->close();
  }
  files_.push_back(file_name(files_.size()));
  writer_ = std::make_unique<McapWriter>(files_.back(), writer_options_);
  for (const auto& [name, values] : session_metadata_) writer_->add_metadata(name, values);
  for (const Attached& a : attachments_) writer_->add_attachment(a.name, a.media_type, a.time, a.time, a.data);
  channel_ids_.assign(topics_.size(), -1);
  file_start_time_ = first_log_time;
  file_has_messages_ = false;
}

std::size_t SplitBagWriter::add_topic(BagTopic topic) {
  topics_.push_back(std::move(topic));
  channel_ids_.push_back(-1);
  return topics_.size() - 1;
}

std::uint16_t SplitBagWriter::channel_in_current_file(std::size_t topic_index) {
  int& id = channel_ids_.at(topic_index);
  if (id < 0) {
    const BagTopic& t = topics_[topic_index];
    // A type without a known definition still gets a schema record naming it (encoding and data empty), as rosbag2
    // writes one: `ros2 bag play` needs every channel's type name.
    const std::uint16_t schema =
        t.type_name.empty() ? 0 : writer_->add_schema(t.type_name, t.schema_encoding, t.schema_text);
    id = writer_->add_channel(schema, t.topic, "cdr", t.channel_metadata);
  }
  return static_cast<std::uint16_t>(id);
}

bool SplitBagWriter::should_split(std::uint64_t log_time) const {
  if (!file_has_messages_) return false;
  if (split_.max_bytes != 0 && writer_->bytes_written() >= split_.max_bytes) return true;
  return split_.max_duration_ns != 0 && log_time >= file_start_time_ + split_.max_duration_ns;
}

void SplitBagWriter::write(std::size_t topic_index, std::uint32_t sequence, std::uint64_t log_time,
                           std::uint64_t publish_time, const std::uint8_t* data, std::size_t size) {
  if (closed_) throw McapError("SplitBagWriter: write after close (" + path_ + ")");
  if (should_split(log_time)) open_next(log_time);
  if (!file_has_messages_) {
    file_start_time_ = log_time;
    file_has_messages_ = true;
  }
  writer_->write_message(channel_in_current_file(topic_index), sequence, log_time, publish_time, data, size);
  ++total_messages_;
}

void SplitBagWriter::add_attachment(const std::string& name, const std::string& media_type, std::uint64_t time,
                                    const std::vector<std::uint8_t>& data) {
  attachments_.push_back({name, media_type, time, data});
  writer_->add_attachment(name, media_type, time, time, data);
}

void SplitBagWriter::close() {
  if (closed_) return;
  closed_ = true;
  if (on_close_) on_close_(*writer_);
  writer_->close();
}

}  // namespace gpipm::bag
