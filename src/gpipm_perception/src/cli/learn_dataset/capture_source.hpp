#pragma once
// The captures of `gpipm learn dataset`'s inputs: a PCD file is one capture, an MCAP recording (ours or rosbag2's)
// one per PointCloud2 message on its topic (or every Nth). Clouds are read one at a time, when asked for.
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <functional>
#include <string>

namespace gpipm::perception::dataset {

struct CaptureOptions {
  std::string topic;  // "" = the recording's only PointCloud2 topic
  int every = 1;      // keep messages 0, N, 2N, ... of the topic
};

struct Capture {
  std::string input;  // the file as given
  std::string id;     // the file's stem, or the recording's stem + "_" + the message's index on the topic
  std::string where;  // for messages: "FILE message K on TOPIC"
  // Reads and converts the cloud; throws naming `where`.
  std::function<pcl::PointCloud<pcl::PointXYZRGBA>::Ptr()> load;
};

// True when the file starts with MCAP's magic (false for a file that cannot be opened).
bool is_recording(const std::string& path);

// Calls `visit` for every capture of `input` until it returns false; returns false when stopped. Throws a
// std::runtime_error naming the file for a file that is neither a PCD file nor an MCAP recording, a damaged
// recording, a missing topic or one that is not PointCloud2, and a recording with several such topics and no
// --topic.
bool visit_captures(const std::string& input, const CaptureOptions& options,
                    const std::function<bool(const Capture&)>& visit);

}  // namespace gpipm::perception::dataset
