#include "gpipm/intra_process.hpp"

#include <mutex>
#include <stdexcept>
#include <vector>

namespace gpipm {

void IntraProcessManager::check_type(const std::string& topic, const std::string& type_name) {
  auto it = topic_types_.find(topic);
  if (it == topic_types_.end()) {
    topic_types_[topic] = {type_name, 1};
    return;
  }
  if (it->second.first != type_name)
    throw std::invalid_argument("topic '" + topic + "' is already used in this process with type '" +
                                it->second.first + "', cannot use it with type '" + type_name + "'");
  ++it->second.second;
}

uint64_t IntraProcessManager::add_publisher(const std::string& topic, const std::string& type_name,
                                            const QoS& qos) {
  std::unique_lock lock(mutex_);
  check_type(topic, type_name);
  const uint64_t id = next_id_++;
  publishers_[id] = Publisher{topic, qos, {}};
  return id;
}

uint64_t IntraProcessManager::add_subscription(const std::string& topic, const std::string& type_name,
                                               const QoS& qos, Push push) {
  std::vector<std::shared_ptr<const void>> history;
  uint64_t id = 0;
  {
    std::unique_lock lock(mutex_);
    check_type(topic, type_name);
    id = next_id_++;
    subscriptions_[id] = Subscription{topic, qos, push};
    if (qos.is_latched()) {
      for (auto& [pid, pub] : publishers_)
        if (pub.topic == topic && matches(pub.qos, qos))
          history.insert(history.end(), pub.retained.begin(), pub.retained.end());
    }
  }
  for (auto& m : history) push(m);
  return id;
}

namespace {
template <class Map>
void release_topic(Map& topic_types, const std::string& topic) {
  auto it = topic_types.find(topic);
  if (it != topic_types.end() && --it->second.second == 0) topic_types.erase(it);
}
}  // namespace

void IntraProcessManager::remove_publisher(uint64_t id) {
  std::unique_lock lock(mutex_);
  auto it = publishers_.find(id);
  if (it == publishers_.end()) return;
  release_topic(topic_types_, it->second.topic);
  publishers_.erase(it);
}

void IntraProcessManager::remove_subscription(uint64_t id) {
  std::unique_lock lock(mutex_);
  auto it = subscriptions_.find(id);
  if (it == subscriptions_.end()) return;
  release_topic(topic_types_, it->second.topic);
  subscriptions_.erase(it);
}

size_t IntraProcessManager::publish(uint64_t publisher_id, const std::shared_ptr<const void>& message) {
  std::vector<Push> targets;
  {
    std::unique_lock lock(mutex_);
    auto it = publishers_.find(publisher_id);
    if (it == publishers_.end()) return 0;
    Publisher& pub = it->second;
    if (pub.qos.is_latched()) {
      pub.retained.push_back(message);
      const size_t keep = pub.qos.history == QoS::History::KeepAll ? SIZE_MAX : static_cast<size_t>(pub.qos.depth);
      while (pub.retained.size() > keep) pub.retained.pop_front();
    }
    for (auto& [sid, sub] : subscriptions_)
      if (sub.topic == pub.topic && matches(pub.qos, sub.qos)) targets.push_back(sub.push);
  }
  // Pushing only enqueues and wakes an executor; done outside the lock so a subscription may be added meanwhile.
  for (auto& push : targets) push(message);
  return targets.size();
}

size_t IntraProcessManager::subscription_count(const std::string& topic) const {
  std::shared_lock lock(mutex_);
  size_t n = 0;
  for (auto& [sid, sub] : subscriptions_) n += sub.topic == topic ? 1 : 0;
  return n;
}

}  // namespace gpipm
