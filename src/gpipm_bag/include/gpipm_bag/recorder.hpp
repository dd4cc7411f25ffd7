#pragma once
// Records DDS topics into MCAP without compile-time knowledge of their types: publications are found
// through the DCPSPublication built-in topic, each type is resolved from the type information its
// writers announce (Cyclone's XTypes type lookup), and samples are taken as serialized CDR
// (dds_takecdr) and stored byte for byte. Reader QoS follows what the writers offer: reliable only
// when every writer of the topic is reliable, transient-local (so latched history arrives) only when
// every writer is; when a writer joins that the reader cannot match, the reader is recreated to match
// it. Taking and writing run on two threads joined by a bounded queue; when the queue is full, the
// taking thread waits (reliable writers then block instead of losing samples).
#include <dds/dds.h>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "gpipm_bag/mcap_writer.hpp"
#include "gpipm_bag/split_bag_writer.hpp"
#include "gpipm_bag/topic_selection.hpp"

namespace gpipm::bag {

struct RecorderOptions {
  std::string output = "session.mcap";
  TopicSelection selection;
  McapWriterOptions writer;
  SplitOptions split;
  // Services' request and reply topics are left out unless asked for.
  bool include_services = false;
  std::chrono::milliseconds discovery_period{100};
  // After a stop request: take what DDS already received, then keep taking what writers sent before the
  // stop until none arrived for `drain_quiet`, at most `drain_limit`. Samples sent later are not recorded.
  std::chrono::milliseconds drain_quiet{500};
  std::chrono::milliseconds drain_limit{10000};
  std::size_t max_queue_bytes = std::size_t{1} << 30;
  // Stored as the "gpipm.session" metadata record (start time, host and git revision are added).
  KeyValueMap session_metadata;
  // Files stored as attachments (launch file, parameter files), named by their path.
  std::vector<std::string> attachments;
  // Progress line on stderr every `progress_period` (0: none).
  std::chrono::milliseconds progress_period{1000};
};

struct TopicCounts {
  std::string topic;
  std::string type_name;
  std::string qos;          // what the reader requested, e.g. "reliable transient_local"
  std::uint64_t received = 0;
  std::uint64_t dropped = 0;  // lost (DDS sample-lost status) + rejected (sample-rejected status)
};

class Recorder {
 public:
  // Uses `participant` (the process's, or a component's context); does not own it.
  Recorder(dds_entity_t participant, RecorderOptions options);
  ~Recorder();
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

  // Records until request_stop() (from any thread), then drains and closes the files. Throws
  // McapError or DdsError when writing or DDS fails; what was written up to then stays readable.
  void run();
  void request_stop();

  std::vector<TopicCounts> counts() const;
  std::vector<std::string> files() const;

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

// "  topic  type  qos  received  dropped" lines, for the end of a recording.
std::string format_counts(const std::vector<TopicCounts>& counts);

}  // namespace gpipm::bag
