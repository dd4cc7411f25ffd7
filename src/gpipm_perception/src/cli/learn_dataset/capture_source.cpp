#include "capture_source.hpp"

#include <gpipm_interfaces/type_names.hpp>
#include <sensor_msgs/msg/point_cloud2.hpp>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <vector>

#include "gpipm_bag/mcap_reader.hpp"
#include "gpipm_bag/recorded_message.hpp"
#include "gpipm_perception/cloud_io.hpp"
#include "gpipm_perception/pcl_conversion.hpp"

namespace gpipm::perception::dataset {

namespace {

namespace fs = std::filesystem;
using Cloud = pcl::PointCloud<pcl::PointXYZRGBA>;

constexpr char kPointCloud2[] = "sensor_msgs/msg/PointCloud2";

// Our recordings name schemas by the ROS type; older gpipm files used the DDS name.
bool is_point_cloud(const gpipm::bag::MessageView& m) {
  return m.schema != nullptr && gpipm_interfaces::ros_type_name(m.schema->name) == kPointCloud2;
}

// The topic to read: --topic (which must carry PointCloud2), or the recording's only PointCloud2 topic.
std::string chosen_topic(const gpipm::bag::McapReader& reader, const std::string& wanted) {
  std::vector<std::string> clouds;
  std::string all;
  for (const auto& [id, channel] : reader.channels()) {
    const auto schema = reader.schemas().find(channel.schema_id);
    const std::string type =
        schema == reader.schemas().end() ? "no schema" : gpipm_interfaces::ros_type_name(schema->second.name);
    all += (all.empty() ? "" : ", ") + channel.topic + " (" + type + ")";
    if (type == kPointCloud2) clouds.push_back(channel.topic);
    if (!wanted.empty() && channel.topic == wanted && type != kPointCloud2)
      throw std::runtime_error(reader.path() + ": --topic " + wanted + " carries " + type + ", not " + kPointCloud2);
  }
  if (all.empty()) all = "none";
  if (!wanted.empty()) {
    for (const auto& t : clouds)
      if (t == wanted) return t;
    throw std::runtime_error(reader.path() + ": no topic " + wanted + " (topics: " + all + ")");
  }
  if (clouds.size() == 1) return clouds.front();
  if (clouds.empty()) throw std::runtime_error(reader.path() + ": no " + kPointCloud2 + " topic (topics: " + all + ")");
  throw std::runtime_error(reader.path() + ": several " + kPointCloud2 + " topics, choose one with --topic (topics: " +
                           all + ")");
}

bool visit_recording(const std::string& input, const CaptureOptions& options,
                     const std::function<bool(const Capture&)>& visit) {
  const gpipm::bag::McapReader reader(input);
  const std::string topic = chosen_topic(reader, options.topic);
  const std::string stem = fs::path(input).stem().string();
  std::size_t index = 0;
  bool stopped = false;
  reader.read_messages(
      [&](const gpipm::bag::MessageView& m) {
        if (m.channel->topic != topic || !is_point_cloud(m)) return true;
        const std::size_t k = index++;
        if (k % static_cast<std::size_t>(options.every) != 0) return true;
        Capture c;
        c.input = input;
        c.id = stem + "_" + std::to_string(k);
        c.where = input + " message " + std::to_string(k) + " on " + topic;
        c.load = [&m, &c, &input]() -> Cloud::Ptr {
          const auto message = gpipm::bag::decode_recorded<sensor_msgs::msg::PointCloud2>(m, input);
          try {
            return to_pcl(message);
          } catch (const CloudError& e) {
            throw CloudError(c.where + ": " + e.what());
          }
        };
        stopped = !visit(c);
        return !stopped;
      },
      gpipm::bag::ReadOrder::log_time);
  if (index == 0) throw std::runtime_error(input + ": no message on " + topic);
  return !stopped;
}

}  // namespace

bool is_recording(const std::string& path) {
  static const char magic[] = "\x89MCAP0\r\n";
  char head[8] = {};
  std::ifstream in(path, std::ios::binary);
  return in.read(head, 8) && std::equal(head, head + 8, magic);
}

bool visit_captures(const std::string& input, const CaptureOptions& options,
                    const std::function<bool(const Capture&)>& visit) {
  if (is_recording(input)) return visit_recording(input, options, visit);
  const std::string ext = fs::path(input).extension().string();
  if (fs::is_regular_file(input) && ext != ".pcd") {
    try {
      check_pcd_file(input);
    } catch (const CloudError& e) {
      throw std::runtime_error(input + ": neither an MCAP recording nor a PCD file (" + e.what() + ")");
    }
  }
  Capture c;
  c.input = input;
  c.id = fs::path(input).stem().string();
  c.where = input;
  c.load = [input] { return load_pcd_as_pcl(input); };
  return visit(c);
}

}  // namespace gpipm::perception::dataset
