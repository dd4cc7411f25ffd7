#include "gpipm/publisher.hpp"

#include <stdexcept>

#include "gpipm/cdr_buffer_pool.hpp"
#include "gpipm/dds_topic.hpp"
#include "gpipm/raw_cdr_type.hpp"

namespace gpipm {

PublisherBase::PublisherBase(std::shared_ptr<Context> context, const std::string& topic_fqn, const char* type_name,
                             const QoS& qos, const PublisherOptions& options)
    : context_(std::move(context)), topic_(topic_fqn), qos_(qos) {
  topic_entity_ = create_dds_topic(*context_, topic_fqn, NameKind::Topic, type_name, &raw_type_);
  if (options.buffer_pool) {
    // What a keep-last writer can have in flight: its history, and the sample being written.
    const std::size_t blocks = qos.history == QoS::History::KeepLast ? static_cast<std::size_t>(qos.depth) + 1 : 4;
    pool_ = std::make_shared<CdrBufferPool>(blocks);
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

void PublisherBase::write_serdata(ddsi_serdata* sample) {
  dds_check(dds_writecdr(writer_.get(), sample), "publishing on '" + topic_ + "'");  // consumes the reference
}

}  // namespace gpipm
