#pragma once
// Replays an MCAP recording onto DDS: every selected channel gets a writer with the QoS the recording
// stored for it (reliability, durability, history depth) and the recorded CDR is written byte for byte,
// with the original spacing in log time divided by the rate factor. Types need not be known here:
// writers match typed readers by type name (the schema name).
#include <dds/dds.h>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <string>

#include "gpipm_bag/topic_selection.hpp"

namespace gpipm::bag {

struct PlayerOptions {
  double rate = 1.0;              // 2.0 plays twice as fast
  double start_offset_s = 0.0;    // skip this much of the recording's beginning
  TopicSelection selection;
  bool loop = false;
  bool publish_clock = false;     // /clock (rosgraph_msgs::msg::Clock) in recording time
  double clock_hz = 100.0;
  // Before the first message, wait until every writer has a matched reader, at most this long.
  std::chrono::milliseconds wait_for_subscribers{0};
  std::chrono::milliseconds progress_period{1000};
};

class Player {
 public:
  // Opens and checks the file (throws McapError) and creates the writers (throws DdsError or
  // std::invalid_argument for a channel whose encoding is not CDR). Throws std::invalid_argument, naming
  // the bag's topics or time range, when the selection or the start offset leaves nothing to play.
  Player(dds_entity_t participant, const std::string& path, PlayerOptions options);
  ~Player();
  Player(const Player&) = delete;
  Player& operator=(const Player&) = delete;

  // Plays until the end (or, looping, until request_stop()). Returns the number of messages published.
  std::uint64_t run();
  void request_stop();

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace gpipm::bag
