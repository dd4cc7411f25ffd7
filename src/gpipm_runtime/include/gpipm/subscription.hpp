#pragma once
// Typed subscription. Messages from this process arrive as the publisher's own shared_ptr (intra-process);
// messages from other processes are taken from DDS as serialized bytes and read once into the message. The local queue is
// bounded like the DDS history: keep-last drops the oldest and counts it.
#include <gpipm_interfaces/cdr_reader.hpp>
#include <gpipm_interfaces/message_traits.hpp>

#include <algorithm>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <type_traits>

#include "gpipm/context.hpp"
#include "gpipm/dds_entity.hpp"
#include "gpipm/intra_process.hpp"
#include "gpipm/message_pool.hpp"
#include "gpipm/peer_status.hpp"
#include "gpipm/qos.hpp"
#include "gpipm/waitable.hpp"

namespace gpipm {

class SubscriptionBase : public Waitable {
 public:
  SubscriptionBase(std::shared_ptr<Context> context, const std::string& topic_fqn, const char* type_name,
                   const QoS& qos);
  ~SubscriptionBase() override;

  const std::string& topic_name() const { return topic_; }
  const QoS& qos() const { return qos_; }
  void conditions(std::vector<dds_entity_t>& out) const override;
  // Writers in other processes currently matched.
  size_t remote_publisher_count() const;
  uint64_t received_count() const { return received_; }
  uint64_t dropped_count() const { return dropped_; }
  // Samples from other processes that could not be read (malformed, or another layout under the same name).
  uint64_t rejected_count() const { return rejected_; }
  dds_entity_t reader() const { return reader_.get(); }
  // Told (on DDS's listener thread) when a publisher in another process is found, gone, or no longer alive.
  void on_peers_changed(std::function<void(const PeerChange&)> callback) { peers_->set_callback(std::move(callback)); }
  // Publishers in other processes that went away or stopped being alive so far.
  uint64_t lost_publisher_count() const { return peers_->lost(); }

 protected:
  // Registers with the intra-process manager; called by the typed constructor once it can receive.
  void register_local(const char* type_name, IntraProcessManager::Push push);
  void wake_local();
  void reset_local_wake();
  size_t queue_limit() const;

  std::shared_ptr<Context> context_;
  std::string topic_;
  QoS qos_;
  DdsEntity topic_entity_;
  std::unique_ptr<PeerStatus> peers_;  // before reader_: the reader's listener uses it until the reader is gone
  DdsEntity reader_;
  DdsEntity read_condition_;
  DdsEntity local_guard_;
  uint64_t intra_id_ = 0;
  std::atomic<uint64_t> received_{0};
  std::atomic<uint64_t> dropped_{0};

  // Takes one batch of serialized samples from DDS and hands each valid one to `read` (bytes start with the
  // encapsulation header). A sample `read` rejects with CdrError is counted in rejected_count() and logged once
  // per subscription; the rest of the batch is still delivered.
  using SerializedReader = std::function<void(const void* bytes, size_t size)>;
  void take_serialized(const SerializedReader& read);

 private:
  static constexpr int kBatch = 8;
  std::atomic<uint64_t> rejected_{0};
};

template <class T>
class Subscription : public SubscriptionBase, public std::enable_shared_from_this<Subscription<T>> {
  static_assert(is_message_v<T>, "Subscription<T> needs a gpipm_interfaces message type");
  using Traits = MessageTraits<T>;

 public:
  using Callback = std::function<void(const std::shared_ptr<const T>&)>;

  Subscription(std::shared_ptr<Context> context, const std::string& topic_fqn, const QoS& qos, Callback cb)
      : SubscriptionBase(std::move(context), topic_fqn, Traits::type_name, qos),
        callback_(std::move(cb)) {}

  // Must be called after construction by a shared_ptr owner (Node does): local delivery holds a weak reference.
  void start() {
    std::weak_ptr<Subscription<T>> weak = this->shared_from_this();
    register_local(Traits::type_name, [weak](const std::shared_ptr<const void>& m) {
      if (auto self = weak.lock()) self->enqueue(std::static_pointer_cast<const T>(m));
    });
  }

  bool collect() override {
    reset_local_wake();
    take_from_dds();
    std::lock_guard<std::mutex> lock(mutex_);
    return !queue_.empty();
  }

  void execute() override {
    for (;;) {
      std::shared_ptr<const T> m;
      {
        std::lock_guard<std::mutex> lock(mutex_);
        if (queue_.empty()) return;
        m = std::move(queue_.front());
        queue_.pop_front();
      }
      callback_(m);
    }
  }

 private:
  void enqueue(std::shared_ptr<const T> m) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      push_locked(std::move(m));
    }
    wake_local();
  }

  // The local queue is the subscription's history: keep-last drops (and counts) the oldest.
  void push_locked(std::shared_ptr<const T> m) {
    queue_.push_back(std::move(m));
    ++received_;
    while (queue_.size() > queue_limit()) {
      queue_.pop_front();
      ++dropped_;
    }
  }

  // One batch per collect(): looping until DDS is empty never ends while the receive thread keeps up, and then no
  // callback runs and the queue grows without bound. The read condition stays triggered, so the executor comes
  // back for the rest after running the callbacks. Samples are read from their serialized bytes straight into
  // the message (one copy; the C struct route would copy twice).
  void take_from_dds() {
    take_serialized([this](const void* bytes, size_t size) {
      std::shared_ptr<T> m = pool_.acquire();
      gpipm_interfaces::CdrReader in(bytes, size, Traits::type_name);
      Traits::from_cdr(in, *m);
      std::lock_guard<std::mutex> lock(mutex_);
      push_locked(std::move(m));
    });
  }

  // Converting into a message delivered earlier that nobody holds any more reuses its vectors' capacity.
  MessagePool<T> pool_;

  Callback callback_;
  std::mutex mutex_;
  std::deque<std::shared_ptr<const T>> queue_;
};

}  // namespace gpipm
