#include "gpipm/peer_status.hpp"

#include "gpipm/logger.hpp"

namespace gpipm {

namespace {

const Logger& peers_logger() {
  static const Logger logger("peers");
  return logger;
}

void on_publication_matched(dds_entity_t, const dds_publication_matched_status_t status, void* arg) {
  if (status.current_count_change == 0) return;
  PeerChange c;
  c.matched = static_cast<int32_t>(status.current_count);
  c.change = status.current_count_change;
  static_cast<PeerStatus*>(arg)->report(std::move(c));
}

void on_subscription_matched(dds_entity_t, const dds_subscription_matched_status_t status, void* arg) {
  if (status.current_count_change == 0) return;
  PeerChange c;
  c.matched = static_cast<int32_t>(status.current_count);
  c.change = status.current_count_change;
  static_cast<PeerStatus*>(arg)->report(std::move(c));
}

void on_liveliness_changed(dds_entity_t, const dds_liveliness_changed_status_t status, void* arg) {
  if (status.not_alive_count_change <= 0) return;
  PeerChange c;
  c.matched = -1;  // filled in by report() from the last matched count (no DDS call from inside a listener)
  c.liveliness_lost = true;
  static_cast<PeerStatus*>(arg)->report(std::move(c));
}

}  // namespace

void PeerStatus::set_callback(std::function<void(const PeerChange&)> callback) {
  std::lock_guard<std::mutex> lock(mutex_);
  callback_ = std::move(callback);
}

uint64_t PeerStatus::lost() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return lost_;
}

void PeerStatus::report(PeerChange change) {
  change.topic = topic_;
  std::function<void(const PeerChange&)> callback;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (change.change < 0) lost_ += static_cast<uint64_t>(-change.change);
    if (change.liveliness_lost) ++lost_;
    if (change.matched < 0) change.matched = matched_;
    matched_ = change.matched;
    callback = callback_;
  }
  if (change.liveliness_lost)
    peers_logger().debug("%s: a matched writer is no longer alive (%d matched)", topic_.c_str(), change.matched);
  else
    peers_logger().debug("%s: %+d peer(s) in other processes, %d matched", topic_.c_str(), change.change,
                         change.matched);
  if (callback) callback(change);
}

dds_listener_t* PeerStatus::make_writer_listener() {
  dds_listener_t* l = dds_create_listener(this);
  dds_lset_publication_matched(l, on_publication_matched);
  return l;
}

dds_listener_t* PeerStatus::make_reader_listener() {
  dds_listener_t* l = dds_create_listener(this);
  dds_lset_subscription_matched(l, on_subscription_matched);
  dds_lset_liveliness_changed(l, on_liveliness_changed);
  return l;
}

}  // namespace gpipm
