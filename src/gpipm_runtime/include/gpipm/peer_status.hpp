#pragma once
// What a publisher or a subscription hears from DDS about its peers in other processes: a matched reader or
// writer found or gone (deleted, or its participant's lease ran out: a crashed process, a cut link), and a matched
// writer that stops being alive. Reported from DDS's listener thread to a callback the user sets, counted, and
// logged at debug level (logger "peers"; GPIPM_LOG_LEVEL=debug shows them).
#include <cstdint>
#include <functional>
#include <mutex>
#include <string>

#include <dds/dds.h>

namespace gpipm {

struct PeerChange {
  std::string topic;
  int32_t matched = 0;           // peers in other processes matched now
  int32_t change = 0;            // +n found, -n gone, since the last report
  bool liveliness_lost = false;  // (subscriptions) a matched writer stopped being alive; matched may stay
};

class PeerStatus {
 public:
  explicit PeerStatus(std::string topic) : topic_(std::move(topic)) {}
  // Called on DDS's listener thread: keep it short. Replaces an earlier callback.
  void set_callback(std::function<void(const PeerChange&)> callback);
  uint64_t lost() const;  // peers gone (and writers that stopped being alive) so far

  // A listener for a writer (publication matched) or a reader (subscription matched, liveliness changed) that
  // reports here; the caller owns it (dds_delete_listener) and this object must outlive the entity.
  dds_listener_t* make_writer_listener();
  dds_listener_t* make_reader_listener();

  // What the listeners call (the topic is filled in here).
  void report(PeerChange change);

 private:
  std::string topic_;
  mutable std::mutex mutex_;
  std::function<void(const PeerChange&)> callback_;
  uint64_t lost_ = 0;
  int32_t matched_ = 0;
};

}  // namespace gpipm
