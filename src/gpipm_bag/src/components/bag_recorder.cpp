// gpipm_bag::BagRecorder: the recorder as a component, so a launch file can record its own session.
// It records on its container's participant from load until unload (unloading drains and closes the
// file, as SIGINT does for the command). Parameters as the command's options.
#include <cstdio>
#include <thread>

#include "gpipm/component.hpp"
#include "gpipm/node.hpp"
#include "gpipm_bag/compression.hpp"
#include "gpipm_bag/recorder.hpp"

namespace gpipm::bag {

class BagRecorder : public gpipm::Node {
 public:
  explicit BagRecorder(const gpipm::NodeOptions& options) : Node("bag_recorder", options) {
    gpipm::bag::RecorderOptions o;
    o.output = declare_parameter<std::string>("output", "session.mcap", "the MCAP file (the first, when splitting)");
    const auto topics =
        declare_parameter<std::vector<std::string>>("topics", {}, "topics to record; empty: every topic discovered");
    const auto regex = declare_parameter<std::string>("regex", "", "record the topics matching this regex");
    const auto exclude = declare_parameter<std::string>("exclude", "", "leave out the topics matching this regex");
    o.selection = gpipm::bag::TopicSelection(topics, regex, exclude);
    const auto compression = declare_parameter<std::string>("compression", "zstd", "zstd, lz4 or none");
    if (compression == "zstd") o.writer.compression = gpipm::bag::Compression::zstd;
    else if (compression == "lz4") o.writer.compression = gpipm::bag::Compression::lz4;
    else if (compression == "none") o.writer.compression = gpipm::bag::Compression::none;
    else throw std::invalid_argument("parameter compression must be zstd, lz4 or none, got '" + compression + "'");
    o.split.max_bytes = static_cast<uint64_t>(declare_parameter<double>("split_size_mb", 0.0, "0: no split") * 1e6);
    o.split.max_duration_ns =
        static_cast<uint64_t>(declare_parameter<double>("split_duration_s", 0.0, "0: no split") * 1e9);
    for (const auto& path : declare_parameter<std::vector<std::string>>("attach", {}, "files stored in the recording"))
      o.attachments.push_back(path);
    o.progress_period = std::chrono::milliseconds(0);
    recorder_ = std::make_unique<gpipm::bag::Recorder>(context()->participant(), o);
    thread_ = std::thread([this] {
      try {
        recorder_->run();
      } catch (const std::exception& e) {
        std::fprintf(stderr, "[bag_recorder] recording stopped: %s\n", e.what());
      }
    });
  }

  ~BagRecorder() override {
    recorder_->request_stop();
    thread_.join();
    std::fprintf(stderr, "[bag_recorder] closed %s\n%s", recorder_->files().back().c_str(),
                 gpipm::bag::format_counts(recorder_->counts()).c_str());
  }

 private:
  std::unique_ptr<gpipm::bag::Recorder> recorder_;
  std::thread thread_;
};

}  // namespace gpipm::bag

GPIPM_REGISTER_COMPONENT_AS(gpipm_bag, BagRecorder, gpipm::bag::BagRecorder)
