#pragma once
// The bounded hand-over between the thread that takes samples from DDS and the thread that writes
// them: push() waits while the queued bytes exceed the limit, pop() waits for an item or close().
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <mutex>
#include <optional>

#include "gpipm_bag/split_bag_writer.hpp"
#include "serialized_sample.hpp"

namespace gpipm::bag::detail {

struct QueuedItem {
  std::optional<BagTopic> new_topic;  // registers the next topic index; no message then
  std::size_t topic_index = 0;
  std::uint32_t sequence = 0;
  std::uint64_t log_time = 0;
  std::uint64_t publish_time = 0;
  SerializedSample sample;
};

class SampleQueue {
 public:
  explicit SampleQueue(std::size_t max_bytes) : max_bytes_(max_bytes) {}

  // Returns false (and drops the item) once the queue is closed.
  bool push(QueuedItem item) {
    std::unique_lock<std::mutex> lock(mutex_);
    not_full_.wait(lock, [&] { return closed_ || bytes_ < max_bytes_ || items_.empty(); });
    if (closed_) return false;
    bytes_ += item.sample.size();
    items_.push_back(std::move(item));
    not_empty_.notify_one();
    return true;
  }

  // nullopt once closed and empty.
  std::optional<QueuedItem> pop() {
    std::unique_lock<std::mutex> lock(mutex_);
    not_empty_.wait(lock, [&] { return finished_ || !items_.empty(); });
    if (items_.empty()) return std::nullopt;
    QueuedItem item = std::move(items_.front());
    items_.pop_front();
    bytes_ -= item.sample.size();
    not_full_.notify_one();
    return item;
  }

  // No more pushes; pop() returns what is queued, then nullopt.
  void finish() {
    std::lock_guard<std::mutex> lock(mutex_);
    finished_ = true;
    not_empty_.notify_all();
  }

  // The consumer gave up: pushes fail from now on, waiting producers return.
  void close() {
    std::lock_guard<std::mutex> lock(mutex_);
    closed_ = finished_ = true;
    items_.clear();
    bytes_ = 0;
    not_full_.notify_all();
    not_empty_.notify_all();
  }

  std::size_t queued_bytes() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return bytes_;
  }

 private:
  const std::size_t max_bytes_;
  mutable std::mutex mutex_;
  std::condition_variable not_full_, not_empty_;
  std::deque<QueuedItem> items_;
  std::size_t bytes_ = 0;
  bool finished_ = false, closed_ = false;
};

}  // namespace gpipm::bag::detail
