#pragma once
// Hands messages between publishers and subscriptions of the same process as shared_ptr<const T>: no
// serialisation, no copy. DDS readers of this process ignore local writers, so each message arrives once.
// Matching follows DDS rules: a reliable subscription needs a reliable publisher, a transient-local one a
// transient-local publisher; late-joining transient-local subscriptions get the publishers' retained history.
#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <shared_mutex>
#include <string>

#include "gpipm/qos.hpp"

namespace gpipm {

class IntraProcessManager {
 public:
  using Push = std::function<void(const std::shared_ptr<const void>&)>;

  // Throws std::invalid_argument when the topic is already used in this process with another type.
  uint64_t add_publisher(const std::string& topic, const std::string& type_name, const QoS& qos);
  void remove_publisher(uint64_t id);
  uint64_t add_subscription(const std::string& topic, const std::string& type_name, const QoS& qos, Push push);
  void remove_subscription(uint64_t id);

  // Delivers to every matching local subscription; returns how many received it.
  size_t publish(uint64_t publisher_id, const std::shared_ptr<const void>& message);
  size_t subscription_count(const std::string& topic) const;

 private:
  struct Publisher {
    std::string topic;
    QoS qos;
    std::deque<std::shared_ptr<const void>> retained;  // transient-local history
  };
  struct Subscription {
    std::string topic;
    QoS qos;
    Push push;
  };
  static bool matches(const QoS& pub, const QoS& sub) {
    return (pub.is_reliable() || !sub.is_reliable()) && (pub.is_latched() || !sub.is_latched());
  }
  void check_type(const std::string& topic, const std::string& type_name);

  mutable std::shared_mutex mutex_;
  uint64_t next_id_ = 1;
  std::map<std::string, std::pair<std::string, int>> topic_types_;  // topic -> (type, users)
  std::map<uint64_t, Publisher> publishers_;
  std::map<uint64_t, Subscription> subscriptions_;
};

}  // namespace gpipm
