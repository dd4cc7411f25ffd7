#include "gpipm_bag/player.hpp"

#include "gpipm_bag/rosbag2_conventions.hpp"
#include "gpipm_interfaces/type_names.hpp"

#include <dds/ddsi/ddsi_serdata.h>
#include <unistd.h>

#include <cinttypes>
#include <cstdio>
#include <array>
#include <cstring>
#include <map>
#include <stdexcept>
#include <thread>

#include "gpipm/dds_entity.hpp"
#include "gpipm/dds_error.hpp"
#include "gpipm/names.hpp"
#include "gpipm_bag/mcap_reader.hpp"
#include "gpipm/raw_cdr_type.hpp"

namespace gpipm::bag {
namespace {

using WallClock = std::chrono::steady_clock;

std::string meta(const Channel& c, const char* key, const char* fallback) {
  const auto it = c.metadata.find(key);
  return it == c.metadata.end() ? fallback : it->second;
}

// A topic and writer of the raw CDR type.
struct RawWriter {
  DdsEntity topic, writer;
  const ddsi_sertype* sertype = nullptr;
  std::string name;
};

RawWriter make_writer(dds_entity_t participant, const std::string& dds_topic, const std::string& type_name,
                      bool reliable, bool latched, std::int32_t depth) {
  RawWriter w;
  w.name = dds_topic;
  ddsi_sertype* st = gpipm::make_raw_cdr_sertype(type_name);
  const dds_entity_t topic = dds_create_topic_sertype(participant, dds_topic.c_str(), &st, nullptr, nullptr, nullptr);
  w.topic = DdsEntity(dds_check_entity(topic, "creating topic " + dds_topic + " of type " + type_name));
  w.sertype = st;
  dds_qos_t* q = dds_create_qos();
  dds_qset_reliability(q, reliable ? DDS_RELIABILITY_RELIABLE : DDS_RELIABILITY_BEST_EFFORT, DDS_SECS(10));
  dds_qset_durability(q, latched ? DDS_DURABILITY_TRANSIENT_LOCAL : DDS_DURABILITY_VOLATILE);
  dds_qset_history(q, DDS_HISTORY_KEEP_LAST, depth);
  if (latched) dds_qset_durability_service(q, 0, DDS_HISTORY_KEEP_LAST, depth, -1, -1, -1);
  const dds_entity_t writer = dds_create_writer(participant, w.topic.get(), q, nullptr);
  dds_delete_qos(q);
  w.writer = DdsEntity(dds_check_entity(writer, "creating a writer for " + dds_topic));
  return w;
}

void write_raw(const RawWriter& w, const std::uint8_t* data, std::size_t size) {
  ddsi_serdata* sd = gpipm::make_raw_cdr_serdata(w.sertype, data, size);
  if (!sd) throw std::bad_alloc();
  dds_check(dds_writecdr(w.writer.get(), sd), "publishing on " + w.name);  // consumes the reference
}

// rosgraph_msgs::msg::Clock in little-endian plain CDR: { Time { int32 sec; uint32 nanosec } }.
std::array<std::uint8_t, 12> clock_cdr(std::uint64_t t_ns) {
  std::array<std::uint8_t, 12> b{0x00, 0x01, 0x00, 0x00};
  const std::int32_t sec = static_cast<std::int32_t>(t_ns / 1000000000ull);
  const std::uint32_t nsec = static_cast<std::uint32_t>(t_ns % 1000000000ull);
  for (int i = 0; i < 4; ++i) {
    b[4 + i] = static_cast<std::uint8_t>(static_cast<std::uint32_t>(sec) >> (8 * i));
    b[8 + i] = static_cast<std::uint8_t>(nsec >> (8 * i));
  }
  return b;
}

}  // namespace

class Player::Impl {
 public:
  Impl(dds_entity_t participant, const std::string& path, PlayerOptions options)
      : participant_(participant), reader_(path), options_(std::move(options)) {
    if (!(options_.rate > 0)) throw std::invalid_argument("--rate must be > 0, got " + std::to_string(options_.rate));
    for (const auto& [id, channel] : reader_.channels()) {
      if (!options_.selection.selects(channel.topic)) continue;
      if (channel.message_encoding != "cdr")
        throw std::invalid_argument(path + ": channel " + std::to_string(id) + " (" + channel.topic +
                                    ") has message encoding '" + channel.message_encoding + "', only cdr can be played");
      const auto schema = reader_.schemas().find(channel.schema_id);
      if (schema == reader_.schemas().end())
        throw std::invalid_argument(path + ": channel " + channel.topic + " has no schema, so its type name is unknown");
      std::string dds_topic = meta(channel, "dds_topic", "");
      if (dds_topic.empty()) dds_topic = to_dds_topic_name(channel.topic, NameKind::Topic);
      bool reliable = meta(channel, "reliability", "reliable") == "reliable";
      bool latched = meta(channel, "durability", "volatile") == "transient_local";
      std::int32_t depth = 10;
      try {
        depth = std::max(1, std::stoi(meta(channel, "history_depth", "10")));
      } catch (const std::exception&) {
      }
      // rosbag2's record of the writers' QoS wins: as `ros2 bag play`, the first writer's, keep-last.
      if (const std::string offered = meta(channel, "offered_qos_profiles", ""); !offered.empty()) {
        try {
          const std::vector<OfferedQos> profiles = parse_offered_qos_profiles(offered);
          if (!profiles.empty()) {
            reliable = profiles.front().reliable;
            latched = profiles.front().transient_local;
            depth = profiles.front().depth > 0 ? profiles.front().depth : 10;
          }
        } catch (const QosProfileError& e) {
          throw std::invalid_argument(path + ": channel " + channel.topic + ": " + e.what());
        }
      }
      // Channels of the same topic (one per split file) share a writer.
      auto existing = writers_by_topic_.find(dds_topic);
      if (existing == writers_by_topic_.end())
        existing = writers_by_topic_
                       .emplace(dds_topic, make_writer(participant_, dds_topic, gpipm_interfaces::dds_type_name(schema->second.name), reliable, latched,
                                                       std::max(depth, 1)))
                       .first;
      writer_of_channel_[id] = &existing->second;
    }
    if (options_.publish_clock)
      // Reliable keep-last-1: matches reliable and best-effort readers alike, and never blocks.
      clock_ = make_writer(participant_, "rt/clock", "rosgraph_msgs::msg::dds_::Clock_", true, false, 1);
    const Statistics& s = reader_.statistics();
    first_time_ = s.message_start_time;
    last_time_ = s.message_end_time;
    check_something_selected(path);
  }

  void request_stop() { stop_.store(true); }

  std::uint64_t run() {
    wait_for_subscribers();
    std::uint64_t published = 0;
    do {
      published += play_once();
    } while (options_.loop && !stop_.load());
    // Reliable samples still unacknowledged would be lost if the process exits now.
    for (const auto& [n, w] : writers_by_topic_) (void)dds_wait_for_acks(w.writer.get(), DDS_SECS(5));
    if (options_.progress_period.count() > 0) std::fprintf(stderr, "%s[play] %" PRIu64 " messages published\n", isatty(2) ? "\n" : "", published);
    return published;
  }

 private:
  // Playing nothing is a mistake the user should hear about: a topic name that is not in the bag, or a
  // start past its end.
  void check_something_selected(const std::string& path) const {
    if (writer_of_channel_.empty()) {
      std::string asked, present;
      for (const std::string& t : options_.selection.topics()) asked += (asked.empty() ? "" : ", ") + t;
      for (const auto& [id, channel] : reader_.channels()) present += (present.empty() ? "" : ", ") + channel.topic;
      throw std::invalid_argument(path + ": the topic selection" + (asked.empty() ? "" : " (" + asked + ")") +
                                  " matches none of the recording's topics: " +
                                  (present.empty() ? "(none)" : present));
    }
    const Statistics& s = reader_.statistics();
    const double duration_s = s.message_count == 0 ? 0.0 : (last_time_ - first_time_) / 1e9;
    if (s.message_count == 0 || options_.start_offset_s > duration_s) {
      char text[256];
      std::snprintf(text, sizeof text, ": --start %.3f s is past the end of the recording, which holds %" PRIu64
                    " messages over %.3f s (log time %.3f .. %.3f s)", options_.start_offset_s, s.message_count,
                    duration_s, first_time_ / 1e9, last_time_ / 1e9);
      throw std::invalid_argument(path + text);
    }
  }

  void wait_for_subscribers() {
    const auto deadline = WallClock::now() + options_.wait_for_subscribers;
    while (!stop_.load() && WallClock::now() < deadline) {
      bool all = true;
      for (const auto& [n, w] : writers_by_topic_) {
        dds_publication_matched_status_t st{};
        if (dds_get_publication_matched_status(w.writer.get(), &st) != DDS_RETCODE_OK || st.current_count == 0) all = false;
      }
      if (all) return;
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  }

  // Sleeps until `wall`, publishing /clock on the way; false when stopped.
  bool sleep_until(WallClock::time_point wall, std::uint64_t bag_time_at_wall) {
    for (;;) {
      if (stop_.load()) return false;
      const auto now = WallClock::now();
      if (now >= wall) return true;
      auto next = wall;
      if (clock_.writer) {
        const auto step = std::chrono::duration_cast<WallClock::duration>(std::chrono::duration<double>(1.0 / options_.clock_hz));
        next = std::min(wall, now + step);
        const double ahead_ns = std::chrono::duration<double, std::nano>(wall - now).count() * options_.rate;
        publish_clock(bag_time_at_wall - static_cast<std::uint64_t>(std::min<double>(ahead_ns, double(bag_time_at_wall))));
      } else {
        next = std::min(wall, now + std::chrono::milliseconds(100));  // stays responsive to stop
      }
      std::this_thread::sleep_until(next);
    }
  }

  void publish_clock(std::uint64_t t) {
    const auto b = clock_cdr(t);
    write_raw(clock_, b.data(), b.size());
  }

  std::uint64_t play_once() {
    const std::uint64_t start = first_time_ + static_cast<std::uint64_t>(options_.start_offset_s * 1e9);
    const auto wall_start = WallClock::now();
    auto next_progress = wall_start + options_.progress_period;
    std::uint64_t published = 0;
    const bool tty = isatty(2);
    reader_.read_messages(
        [&](const MessageView& m) {
          if (m.log_time < start) return true;
          const auto it = writer_of_channel_.find(m.channel->id);
          if (it == writer_of_channel_.end()) return true;
          const auto offset = std::chrono::duration<double, std::nano>(double(m.log_time - start) / options_.rate);
          const auto due = wall_start + std::chrono::duration_cast<WallClock::duration>(offset);
          if (!sleep_until(due, m.log_time)) return false;
          if (clock_.writer) publish_clock(m.log_time);
          write_raw(*it->second, m.data, m.size);
          ++published;
          if (options_.progress_period.count() > 0 && WallClock::now() >= next_progress) {
            std::fprintf(stderr, "%s[play] %.1f / %.1f s  %" PRIu64 " messages%s", tty ? "\r" : "",
                         (m.log_time - first_time_) / 1e9, (last_time_ - first_time_) / 1e9, published, tty ? "" : "\n");
            next_progress = WallClock::now() + options_.progress_period;
          }
          return true;
        },
        ReadOrder::log_time);
    return published;
  }

  dds_entity_t participant_;
  McapReader reader_;
  PlayerOptions options_;
  std::map<std::string, RawWriter> writers_by_topic_;
  std::map<std::uint16_t, const RawWriter*> writer_of_channel_;
  RawWriter clock_;
  std::uint64_t first_time_ = 0, last_time_ = 0;
  std::atomic<bool> stop_{false};
};

Player::Player(dds_entity_t participant, const std::string& path, PlayerOptions options)
    : impl_(std::make_unique<Impl>(participant, path, std::move(options))) {}
Player::~Player() = default;
std::uint64_t Player::run() { return impl_->run(); }
void Player::request_stop() { impl_->request_stop(); }

}  // namespace gpipm::bag
