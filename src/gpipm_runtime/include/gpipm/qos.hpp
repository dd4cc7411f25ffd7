#pragma once
// QoS profiles with the names ROS 2 users know, and their translation to DDS QoS.
#include <dds/dds.h>

#include <cstdint>
#include <memory>
#include <string>

namespace gpipm {

struct QoS {
  enum class Reliability { BestEffort, Reliable };
  enum class Durability { Volatile, TransientLocal };
  enum class History { KeepLast, KeepAll };

  Reliability reliability = Reliability::Reliable;
  Durability durability = Durability::Volatile;
  History history = History::KeepLast;
  int32_t depth = 10;
  // 0 = infinite. A publisher asserts liveliness automatically within this lease.
  int64_t liveliness_lease_ns = 0;

  // Best effort, keep last 5: camera frames where the newest matters and old ones may be lost.
  static QoS sensor_data();
  // Reliable, keep last `depth`.
  static QoS reliable(int32_t depth = 10);
  // Reliable transient-local: late joiners receive the last `depth` samples (not just one, see to_dds).
  static QoS latched(int32_t depth = 1);
  // Reliable, keep all: nothing is dropped while resources last.
  static QoS keep_all();

  QoS& keep_last(int32_t d) { history = History::KeepLast; depth = d; return *this; }
  QoS& best_effort() { reliability = Reliability::BestEffort; return *this; }
  QoS& transient_local() { durability = Durability::TransientLocal; return *this; }

  bool is_reliable() const { return reliability == Reliability::Reliable; }
  bool is_latched() const { return durability == Durability::TransientLocal; }
  std::string to_string() const;
};

struct DdsQosDeleter {
  void operator()(dds_qos_t* q) const noexcept { dds_delete_qos(q); }
};
using DdsQosPtr = std::unique_ptr<dds_qos_t, DdsQosDeleter>;

// The DDS QoS for a writer or reader with this profile. For transient-local writers the durability-service
// history is set to the same depth: Cyclone otherwise keeps only one sample for late joiners.
DdsQosPtr to_dds_qos(const QoS& qos);

}  // namespace gpipm
