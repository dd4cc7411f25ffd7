#pragma once
// Typed publisher. Local subscriptions get the very shared_ptr that was published (intra-process, no copy);
// DDS carries the message only when another process is listening (or for late joiners of a latched topic).
#include <gpipm_interfaces/message_traits.hpp>

#include <chrono>
#include <functional>
#include <memory>
#include <string>
#include <thread>

#include "gpipm/context.hpp"
#include "gpipm/dds_entity.hpp"
#include "gpipm/dds_error.hpp"
#include "gpipm/intra_process.hpp"
#include "gpipm/message_pool.hpp"
#include "gpipm/names.hpp"
#include "gpipm/peer_status.hpp"
#include "gpipm/qos.hpp"
#include "gpipm/serialized_message.hpp"

struct ddsi_sertype;
struct ddsi_serdata;

namespace gpipm {

class CdrBufferPool;

struct PublisherOptions {
  // Serialize each sample into a block of a pool that gets it back once DDS is done with the sample, instead of a
  // block allocated and freed per sample. For large messages published again and again (camera frames): per-sample
  // blocks of megabytes fragment the heap.
  bool buffer_pool = false;
};

// Type-independent part: the DDS writer, its topic, matching and the intra-process registration.
class PublisherBase {
 public:
  PublisherBase(std::shared_ptr<Context> context, const std::string& topic_fqn, const char* type_name,
                const QoS& qos, const PublisherOptions& options = {});
  virtual ~PublisherBase();
  PublisherBase(const PublisherBase&) = delete;
  PublisherBase& operator=(const PublisherBase&) = delete;

  const std::string& topic_name() const { return topic_; }
  const QoS& qos() const { return qos_; }
  // Readers in other processes currently matched.
  size_t remote_subscription_count() const;
  size_t local_subscription_count() const;
  size_t subscription_count() const { return remote_subscription_count() + local_subscription_count(); }
  // True once at least n subscriptions (local + remote) are matched, false on timeout.
  bool wait_for_subscriptions(size_t n, std::chrono::milliseconds timeout) const;
  dds_entity_t writer() const { return writer_.get(); }
  uint64_t published_count() const { return published_; }
  // Told (on DDS's listener thread) when a subscription in another process is found or gone (peer_status.hpp).
  void on_peers_changed(std::function<void(const PeerChange&)> callback) { peers_->set_callback(std::move(callback)); }
  // Subscriptions in other processes that went away so far (deleted, or their process or host lost).
  uint64_t lost_subscription_count() const { return peers_->lost(); }
  // The serialization blocks (PublisherOptions::buffer_pool), or null.
  const CdrBufferPool* buffer_pool() const { return pool_.get(); }

 protected:
  // Writes a serialized sample (consumes the reference).
  void write_serdata(ddsi_serdata* sample);
  bool needs_dds() const { return qos_.is_latched() || remote_subscription_count() > 0; }

  std::shared_ptr<Context> context_;
  std::string topic_;
  QoS qos_;
  DdsEntity topic_entity_;
  std::unique_ptr<PeerStatus> peers_;  // before writer_: the writer's listener uses it until the writer is gone
  DdsEntity writer_;
  uint64_t intra_id_ = 0;
  std::atomic<uint64_t> published_{0};
  const ddsi_sertype* raw_type_ = nullptr;  // the topic's raw CDR type
  std::shared_ptr<CdrBufferPool> pool_;      // with PublisherOptions::buffer_pool
};

template <class T>
class Publisher : public PublisherBase {
  static_assert(is_message_v<T>, "Publisher<T> needs a gpipm_interfaces message type");
  using Traits = MessageTraits<T>;

 public:
  Publisher(std::shared_ptr<Context> context, const std::string& topic_fqn, const QoS& qos,
            const PublisherOptions& options = {})
      : PublisherBase(std::move(context), topic_fqn, Traits::type_name, qos, options) {}

  // A message to fill and publish that keeps its vectors' capacity from the last time (message_pool.hpp): one this
  // publisher published before and nobody holds any more, with its old contents, or a new one. For large messages
  // published again and again, such as camera frames. Every field must be set before publishing it.
  std::shared_ptr<T> loan() { return loans_.acquire(); }

  void publish(std::shared_ptr<const T> message) {
    context_->intra_process().publish(intra_id_, message);
    if (needs_dds()) {
      ddsi_serdata* sample = nullptr;
      try {
        sample = serialize_message(raw_type_, *message, pool_);
      } catch (const std::length_error& e) {
        throw std::length_error("publishing on '" + topic_ + "': " + e.what());
      }
      write_serdata(sample);
    }
    ++published_;
  }
  void publish(const T& message) { publish(std::make_shared<const T>(message)); }
  void publish(T&& message) { publish(std::make_shared<const T>(std::move(message))); }

 private:
  MessagePool<T> loans_;
};

}  // namespace gpipm
