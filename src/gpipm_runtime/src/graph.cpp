#include "gpipm/graph.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <thread>

#include "gpipm/dds_error.hpp"

namespace gpipm {

namespace {
std::string hex(const dds_guid_t& g, size_t bytes = 16) {
  std::string s;
  char b[3];
  for (size_t i = 0; i < bytes; ++i) {
    std::snprintf(b, sizeof b, "%02x", g.v[i]);
    s += b;
  }
  return s;
}
}  // namespace

GraphView::GraphView(std::shared_ptr<Context> context) : context_(std::move(context)) {
  pub_reader_ = DdsEntity(dds_check_entity(
      dds_create_reader(context_->participant(), DDS_BUILTIN_TOPIC_DCPSPUBLICATION, nullptr, nullptr),
      "creating DCPSPublication reader"));
  sub_reader_ = DdsEntity(dds_check_entity(
      dds_create_reader(context_->participant(), DDS_BUILTIN_TOPIC_DCPSSUBSCRIPTION, nullptr, nullptr),
      "creating DCPSSubscription reader"));
}

void GraphView::poll(dds_entity_t reader, bool publications) {
  dds_guid_t self{};
  (void)dds_get_guid(context_->participant(), &self);
  for (;;) {
    void* samples[32] = {nullptr};
    dds_sample_info_t infos[32];
    const dds_return_t n = dds_take(reader, samples, infos, 32, 32);
    if (n <= 0) return;
    for (dds_return_t i = 0; i < n; ++i) {
      const auto* e = static_cast<const dds_builtintopic_endpoint_t*>(samples[i]);
      const std::string key = hex(e->key);
      if (infos[i].instance_state != DDS_IST_ALIVE) {
        by_key_.erase(key);
        continue;
      }
      if (!infos[i].valid_data) continue;
      GraphEndpoint ep;
      ep.dds_topic = e->topic_name ? e->topic_name : "";
      ep.type_name = e->type_name ? e->type_name : "";
      ep.is_publication = publications;
      ep.participant = hex(e->participant_key, 12);
      ep.local = std::equal(self.v, self.v + 12, e->participant_key.v);
      if (auto mapped = from_dds_topic_name(ep.dds_topic)) {
        ep.name = mapped->first;
        ep.kind = mapped->second;
      }
      dds_reliability_kind_t rel;
      dds_duration_t blocking;
      ep.reliable = e->qos && dds_qget_reliability(e->qos, &rel, &blocking) && rel == DDS_RELIABILITY_RELIABLE;
      dds_durability_kind_t dur;
      ep.transient_local =
          e->qos && dds_qget_durability(e->qos, &dur) && dur == DDS_DURABILITY_TRANSIENT_LOCAL;
      by_key_[key] = std::move(ep);
    }
    (void)dds_return_loan(reader, samples, n);
    if (n < 32) return;
  }
}

std::vector<GraphEndpoint> GraphView::endpoints() {
  poll(pub_reader_.get(), true);
  poll(sub_reader_.get(), false);
  std::vector<GraphEndpoint> out;
  for (auto& [k, e] : by_key_) out.push_back(e);
  return out;
}

std::vector<GraphEndpoint> GraphView::endpoints_after(std::chrono::milliseconds settle) {
  const auto end = std::chrono::steady_clock::now() + settle;
  size_t last = SIZE_MAX;
  auto quiet_since = std::chrono::steady_clock::now();
  while (std::chrono::steady_clock::now() < end) {
    const size_t n = endpoints().size();
    if (n != last) {
      last = n;
      quiet_since = std::chrono::steady_clock::now();
    } else if (n > 0 && std::chrono::steady_clock::now() - quiet_since > std::chrono::milliseconds(300)) {
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return endpoints();
}

std::map<std::string, std::string> GraphView::topics() {
  std::map<std::string, std::string> out;
  for (auto& e : endpoints())
    if (!e.name.empty() && e.kind == NameKind::Topic) out[e.name] = e.type_name;
  return out;
}

std::vector<std::string> GraphView::services_with_suffix(const std::string& suffix) {
  std::vector<std::string> out;
  for (auto& e : endpoints()) {
    if (e.kind != NameKind::Request || e.name.size() < suffix.size()) continue;
    if (e.name.compare(e.name.size() - suffix.size(), suffix.size(), suffix) != 0) continue;
    if (std::find(out.begin(), out.end(), e.name) == out.end()) out.push_back(e.name);
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace gpipm
