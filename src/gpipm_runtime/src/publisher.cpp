#include "gpipm/publisher.hpp"

#include <stdexcept>

#include "gpipm/cdr_buffer_pool.hpp"
#include "gpipm/dds_topic.hpp"
#include "gpipm/raw_cdr_type.hpp"

namespace gpipm {

PublisherBase::PublisherBase(std::shared_ptr<Context> context, const std::string& topic_fqn, const char* type_name,
                             const dds_topic_descriptor_t* descriptor, const QoS& qos, const PublisherOptions& options)
    : context_(std::move(context)), topic_(topic_fqn), qos_(qos) {
  if (options.buffer_pool && descriptor->m_nkeys != 0)
    throw std::invalid_argument("publisher on '" + topic_fqn + "': a buffer pool needs a keyless type, " + type_name +
                                " has keys");
  if (options.buffer_pool) {
    topic_entity_ = create_raw_cdr_topic(*context_, topic_fqn, type_name, &raw_type_);
    descriptor_ = descriptor;
    // What a keep-last writer can have in flight: its history, and the sample being written.
    const std::size_t blocks = qos.history == QoS::History::KeepLast ? static_cast<std::size_t>(qos.depth) + 1 : 4;
    pool_ = std::make_shared<CdrBufferPool>(blocks);
  } else {
    topic_entity_ = create_dds_topic(*context_, topic_fqn, NameKind::Topic, type_name, descriptor);
  }
  auto dds_qos = to_dds_qos(qos);
  peers_ = std::make_unique<PeerStatus>(topic_fqn);
  std::unique_ptr<dds_listener_t, decltype(&dds_delete_listener)> listener(peers_->make_writer_listener(),
                                                                           &dds_delete_listener);
  writer_ = DdsEntity(dds_check_entity(dds_create_writer(context_->participant(), topic_entity_.get(),
                                                         dds_qos.get(), listener.get()),
                                       "creating writer for '" + topic_fqn + "'"));
  intra_id_ = context_->intra_process().add_publisher(topic_fqn, type_name, qos);
}

PublisherBase::~PublisherBase() { context_->intra_process().remove_publisher(intra_id_); }

size_t PublisherBase::remote_subscription_count() const {
  dds_publication_matched_status_t st{};
  if (dds_get_publication_matched_status(writer_.get(), &st) < 0) return 0;
  return st.current_count;
}

size_t PublisherBase::local_subscription_count() const {
  return context_->intra_process().subscription_count(topic_);
}

bool PublisherBase::wait_for_subscriptions(size_t n, std::chrono::milliseconds timeout) const {
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (subscription_count() < n) {
    if (std::chrono::steady_clock::now() >= end) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

void PublisherBase::write_c(const void* c_sample) {
  if (pool_) {
    ddsi_serdata* serdata = nullptr;
    try {
      serdata = serialize_into_pool(raw_type_, descriptor_, c_sample, pool_);
    } catch (const std::exception& e) {
      throw std::runtime_error("publishing on '" + topic_ + "': " + e.what());
    }
    dds_check(dds_writecdr(writer_.get(), serdata), "publishing on '" + topic_ + "'");  // consumes the reference
    return;
  }
  dds_check(dds_write(writer_.get(), c_sample), "publishing on '" + topic_ + "'");
}

}  // namespace gpipm
