#include "gpipm/subscription.hpp"

#include <climits>
#include <cstdio>

#include "dds/ddsi/ddsi_serdata.h"
#include "gpipm_interfaces/cdr_reader.hpp"

#include "gpipm/dds_error.hpp"
#include "gpipm/dds_topic.hpp"
#include "gpipm/intra_process.hpp"
#include "gpipm/names.hpp"

namespace gpipm {

SubscriptionBase::SubscriptionBase(std::shared_ptr<Context> context, const std::string& topic_fqn,
                                   const char* type_name, const QoS& qos)
    : context_(std::move(context)), topic_(topic_fqn), qos_(qos) {
  topic_entity_ = create_dds_topic(*context_, topic_fqn, NameKind::Topic, type_name, nullptr);
  auto dds_qos = to_dds_qos(qos);
  // Samples written in this process arrive intra-process; DDS must not deliver them a second time.
  dds_qset_ignorelocal(dds_qos.get(), DDS_IGNORELOCAL_PARTICIPANT);
  peers_ = std::make_unique<PeerStatus>(topic_fqn);
  std::unique_ptr<dds_listener_t, decltype(&dds_delete_listener)> listener(peers_->make_reader_listener(),
                                                                           &dds_delete_listener);
  reader_ = DdsEntity(dds_check_entity(
      dds_create_reader(context_->participant(), topic_entity_.get(), dds_qos.get(), listener.get()),
      "creating reader for '" + topic_fqn + "'"));
  read_condition_ = DdsEntity(dds_check_entity(dds_create_readcondition(reader_.get(), DDS_ANY_STATE),
                                               "creating read condition for '" + topic_fqn + "'"));
  local_guard_ = DdsEntity(dds_check_entity(dds_create_guardcondition(context_->participant()),
                                            "creating guard condition for '" + topic_fqn + "'"));
}

SubscriptionBase::~SubscriptionBase() {
  if (intra_id_) context_->intra_process().remove_subscription(intra_id_);
  read_condition_.reset();
}

namespace {

// Releases the references dds_takecdr handed out, also when reading one of them throws.
class TakenSerdata {
 public:
  TakenSerdata(ddsi_serdata** samples, dds_return_t count) : samples_(samples), count_(count < 0 ? 0 : count) {}
  TakenSerdata(const TakenSerdata&) = delete;
  TakenSerdata& operator=(const TakenSerdata&) = delete;
  ~TakenSerdata() {
    for (dds_return_t i = 0; i < count_; ++i) ddsi_serdata_unref(samples_[i]);
  }

 private:
  ddsi_serdata** samples_;
  dds_return_t count_;
};

// A contiguous view of one sample's serialized form, held while it is read.
class SerializedView {
 public:
  explicit SerializedView(ddsi_serdata* sample)
      : ref_(ddsi_serdata_to_ser_ref(sample, 0, ddsi_serdata_size(sample), &iov_)) {}
  SerializedView(const SerializedView&) = delete;
  SerializedView& operator=(const SerializedView&) = delete;
  ~SerializedView() { ddsi_serdata_to_ser_unref(ref_, &iov_); }
  const void* data() const { return iov_.iov_base; }
  size_t size() const { return iov_.iov_len; }

 private:
  ddsrt_iovec_t iov_{};
  ddsi_serdata* ref_;
};

}  // namespace

void SubscriptionBase::take_serialized(const SerializedReader& read) {
  ddsi_serdata* samples[kBatch] = {};
  dds_sample_info_t infos[kBatch];
  const dds_return_t n = dds_takecdr(reader_.get(), samples, kBatch, infos, DDS_ANY_STATE);
  TakenSerdata taken(samples, n);
  for (dds_return_t i = 0; i < n; ++i) {
    if (!infos[i].valid_data) continue;  // a dispose or unregister carries only a key
    const SerializedView view(samples[i]);
    try {
      read(view.data(), view.size());
    } catch (const gpipm_interfaces::CdrError& e) {
      if (rejected_++ == 0) std::fprintf(stderr, "[subscription %s] dropping unreadable samples: %s\n", topic_.c_str(), e.what());
    }
  }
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
