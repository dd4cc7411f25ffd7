#include "gpipm/qos.hpp"

namespace gpipm {

QoS QoS::sensor_data() {
  QoS q;
  q.reliability = Reliability::BestEffort;
  q.depth = 5;
  return q;
}

QoS QoS::reliable(int32_t depth) {
  QoS q;
  q.depth = depth;
  return q;
}

QoS QoS::latched(int32_t depth) {
  QoS q;
  q.durability = Durability::TransientLocal;
  q.depth = depth;
  return q;
}

QoS QoS::keep_all() {
  QoS q;
  q.history = History::KeepAll;
  return q;
}

std::string QoS::to_string() const {
  std::string s = is_reliable() ? "reliable" : "best_effort";
  s += is_latched() ? ", transient_local" : ", volatile";
  s += history == History::KeepAll ? ", keep_all" : ", keep_last(" + std::to_string(depth) + ")";
  return s;
}

DdsQosPtr to_dds_qos(const QoS& q) {
  DdsQosPtr qos(dds_create_qos());
  dds_qset_reliability(qos.get(), q.is_reliable() ? DDS_RELIABILITY_RELIABLE : DDS_RELIABILITY_BEST_EFFORT,
                       DDS_SECS(1));
  const bool keep_all = q.history == QoS::History::KeepAll;
  dds_qset_history(qos.get(), keep_all ? DDS_HISTORY_KEEP_ALL : DDS_HISTORY_KEEP_LAST, keep_all ? 1 : q.depth);
  dds_qset_durability(qos.get(), q.is_latched() ? DDS_DURABILITY_TRANSIENT_LOCAL : DDS_DURABILITY_VOLATILE);
  if (q.is_latched()) {
    dds_qset_durability_service(qos.get(), 0, keep_all ? DDS_HISTORY_KEEP_ALL : DDS_HISTORY_KEEP_LAST,
                                keep_all ? 1 : q.depth, DDS_LENGTH_UNLIMITED, DDS_LENGTH_UNLIMITED,
                                DDS_LENGTH_UNLIMITED);
  }
  if (q.liveliness_lease_ns > 0) dds_qset_liveliness(qos.get(), DDS_LIVELINESS_AUTOMATIC, q.liveliness_lease_ns);
  return qos;
}

}  // namespace gpipm
