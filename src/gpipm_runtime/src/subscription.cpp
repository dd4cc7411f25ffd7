#include "gpipm/subscription.hpp"

#include <climits>
#include <cstring>
#include <new>

#include "gpipm/dds_error.hpp"
#include "gpipm/dds_topic.hpp"
#include "gpipm/intra_process.hpp"
#include "gpipm/names.hpp"

namespace gpipm {

SubscriptionBase::SubscriptionBase(std::shared_ptr<Context> context, const std::string& topic_fqn,
                                   const char* type_name, const dds_topic_descriptor_t* descriptor, const QoS& qos)
    : context_(std::move(context)), topic_(topic_fqn), qos_(qos), descriptor_(descriptor) {
  topic_entity_ = create_dds_topic(*context_, topic_fqn, NameKind::Topic, type_name, descriptor);
  auto dds_qos = to_dds_qos(qos);
  // Samples written in this process arrive intra-process; DDS must not deliver them a second time.
  dds_qset_ignorelocal(dds_qos.get(), DDS_IGNORELOCAL_PARTICIPANT);
  reader_ = DdsEntity(dds_check_entity(
      dds_create_reader(context_->participant(), topic_entity_.get(), dds_qos.get(), nullptr),
      "creating reader for '" + topic_fqn + "'"));
  read_condition_ = DdsEntity(dds_check_entity(dds_create_readcondition(reader_.get(), DDS_ANY_STATE),
                                               "creating read condition for '" + topic_fqn + "'"));
  local_guard_ = DdsEntity(dds_check_entity(dds_create_guardcondition(context_->participant()),
                                            "creating guard condition for '" + topic_fqn + "'"));
}

SubscriptionBase::~SubscriptionBase() {
  if (intra_id_) context_->intra_process().remove_subscription(intra_id_);
  read_condition_.reset();
  for (void* s : owned_) dds_sample_free(s, descriptor_, DDS_FREE_ALL);
}

void* const* SubscriptionBase::owned_samples() {
  if (owned_.empty()) {
    for (int i = 0; i < kBatch; ++i) {
      void* s = dds_alloc(descriptor_->m_size);
      if (s == nullptr) throw std::bad_alloc();
      std::memset(s, 0, descriptor_->m_size);  // empty sequences, null strings: dds_take fills and grows them
      owned_.push_back(s);
    }
  }
  return owned_.data();
}

void SubscriptionBase::register_local(const char* type_name, IntraProcessManager::Push push) {
  intra_id_ = context_->intra_process().add_subscription(topic_, type_name, qos_, std::move(push));
}

void SubscriptionBase::conditions(std::vector<dds_entity_t>& out) const {
  out.push_back(read_condition_.get());
  out.push_back(local_guard_.get());
}

void SubscriptionBase::wake_local() { (void)dds_set_guardcondition(local_guard_.get(), true); }
void SubscriptionBase::reset_local_wake() { (void)dds_set_guardcondition(local_guard_.get(), false); }

size_t SubscriptionBase::queue_limit() const {
  return qos_.history == QoS::History::KeepAll ? SIZE_MAX : static_cast<size_t>(qos_.depth);
}

size_t SubscriptionBase::remote_publisher_count() const {
  dds_subscription_matched_status_t st{};
  if (dds_get_subscription_matched_status(reader_.get(), &st) < 0) return 0;
  return st.current_count;
}

}  // namespace gpipm
