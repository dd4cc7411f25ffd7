#pragma once
// A recording that may span several MCAP files: it starts a new file when the current one reaches a
// size or a duration, and registers in each new file the schemas and channels its messages use, so
// every file is valid and readable on its own.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "gpipm_bag/mcap_writer.hpp"

namespace gpipm::bag {

// One recorded topic as the files describe it.
struct BagTopic {
  std::string topic;            // "/sensor/points"
  std::string type_name;        // schema name, the ROS 2 type: "sensor_msgs/msg/PointCloud2"
  std::string schema_encoding;  // "ros2msg", or empty when the type's definition is unknown (empty schema)
  std::string schema_text;
  KeyValueMap channel_metadata;  // offered_qos_profiles (rosbag2's), DDS topic name
};

struct SplitOptions {
  // 0 = never split on that criterion.
  std::uint64_t max_bytes = 0;
  std::uint64_t max_duration_ns = 0;
};

class SplitBagWriter {
 public:
  // `path` names the first file; when splitting, files are "<stem>_<i>.mcap" (i from 0) instead.
  // `on_close` is called just before each file is closed, to add records (e.g. counts) to it.
  SplitBagWriter(std::string path, McapWriterOptions writer_options, SplitOptions split,
                 std::vector<std::pair<std::string, KeyValueMap>> session_metadata = {});
  ~SplitBagWriter();
  SplitBagWriter(const SplitBagWriter&) = delete;
  SplitBagWriter& operator=(const SplitBagWriter&) = delete;

  void set_on_close(std::function<void(McapWriter&)> on_close) { on_close_ = std::move(on_close); }

  // Returns the topic's index for write().
  std::size_t add_topic(BagTopic topic);
  void write(std::size_t topic_index, std::uint32_t sequence, std::uint64_t log_time, std::uint64_t publish_time,
             const std::uint8_t* data, std::size_t size);
  // Adds an attachment to the current file and remembers it for later files.
  void add_attachment(const std::string& name, const std::string& media_type, std::uint64_t time,
                      const std::vector<std::uint8_t>& data);
  void close();

  const std::vector<std::string>& files() const { return files_; }
  std::uint64_t message_count() const { return total_messages_; }

 private:
  void open_next(std::uint64_t first_log_time);
  bool should_split(std::uint64_t log_time) const;
  std::string file_name(std::size_t index) const;
  std::uint16_t channel_in_current_file(std::size_t topic_index);

  std::string path_;
  McapWriterOptions writer_options_;
  SplitOptions split_;
  std::vector<std::pair<std::string, KeyValueMap>> session_metadata_;
  struct Attached {
    std::string name, media_type;
    std::uint64_t time;
    std::vector<std::uint8_t> data;
  };
  std::vector<Attached> attachments_;
  std::function<void(McapWriter&)> on_close_;

  std::vector<BagTopic> topics_;
  // Per topic, its channel id in the current file, or -1 while not yet registered there.
  std::vector<int> channel_ids_;
  std::unique_ptr<McapWriter> writer_;
  std::uint64_t file_start_time_ = 0;
  bool file_has_messages_ = false;
  std::vector<std::string> files_;
  std::uint64_t total_messages_ = 0;
  bool closed_ = false;
};

}  // namespace gpipm::bag
