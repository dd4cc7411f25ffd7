#pragma once
// Transforms over DDS, as tf2_ros does it: a broadcaster for /tf, a static broadcaster for /tf_static (latched,
// republishing the whole set so a late joiner gets every static frame), and a listener feeding a TransformBuffer.
#include <gpipm_interfaces/msg/tf_message.hpp>
#include <gpipm_interfaces/msg/transform_stamped.hpp>

#include <memory>
#include <vector>

#include "gpipm/node.hpp"
#include "gpipm/transform_buffer.hpp"

namespace gpipm {

gpipm_interfaces::msg::TransformStamped to_msg(const StampedTransform& t);
// Normalises the quaternion; throws std::invalid_argument for a zero or non-finite one.
StampedTransform from_msg(const gpipm_interfaces::msg::TransformStamped& m);

class TransformBroadcaster {
 public:
  explicit TransformBroadcaster(Node& node);
  void send(const std::vector<StampedTransform>& transforms);
  void send(const StampedTransform& t) { send(std::vector<StampedTransform>{t}); }

 private:
  std::shared_ptr<Publisher<gpipm_interfaces::msg::TFMessage>> pub_;
};

class StaticTransformBroadcaster {
 public:
  explicit StaticTransformBroadcaster(Node& node);
  // Adds or replaces (by child frame) and republishes the full set.
  void send(const std::vector<StampedTransform>& transforms);
  void send(const StampedTransform& t) { send(std::vector<StampedTransform>{t}); }

 private:
  std::shared_ptr<Publisher<gpipm_interfaces::msg::TFMessage>> pub_;
  gpipm_interfaces::msg::TFMessage all_;
};

class TransformListener {
 public:
  TransformListener(Node& node, TransformBuffer& buffer);

 private:
  void ingest(const gpipm_interfaces::msg::TFMessage& m, bool is_static);
  Node& node_;
  TransformBuffer& buffer_;
  std::shared_ptr<Subscription<gpipm_interfaces::msg::TFMessage>> dynamic_, static_;
};

}  // namespace gpipm
