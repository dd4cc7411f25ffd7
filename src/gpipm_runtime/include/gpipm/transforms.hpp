#pragma once
// Transforms over DDS, as tf2_ros does it: a broadcaster for /tf, a static broadcaster for /tf_static (latched,
// republishing the whole set so a late joiner gets every static frame), and a listener feeding a TransformBuffer.
#include <tf2_msgs/msg/tf_message.hpp>
#include <geometry_msgs/msg/transform_stamped.hpp>

#include <memory>
#include <vector>

#include "gpipm/node.hpp"
#include "gpipm/transform_buffer.hpp"

namespace gpipm {

geometry_msgs::msg::TransformStamped to_msg(const StampedTransform& t);
// Normalises the quaternion; throws std::invalid_argument for a zero or non-finite one.
StampedTransform from_msg(const geometry_msgs::msg::TransformStamped& m);

class TransformBroadcaster {
 public:
  explicit TransformBroadcaster(Node& node);
  void send(const std::vector<StampedTransform>& transforms);
  void send(const StampedTransform& t) { send(std::vector<StampedTransform>{t}); }

 private:
  std::shared_ptr<Publisher<tf2_msgs::msg::TFMessage>> pub_;
};

class StaticTransformBroadcaster {
 public:
  explicit StaticTransformBroadcaster(Node& node);
  // Adds or replaces (by child frame) and republishes the full set.
  void send(const std::vector<StampedTransform>& transforms);
  void send(const StampedTransform& t) { send(std::vector<StampedTransform>{t}); }

 private:
  std::shared_ptr<Publisher<tf2_msgs::msg::TFMessage>> pub_;
  tf2_msgs::msg::TFMessage all_;
};

class TransformListener {
 public:
  TransformListener(Node& node, TransformBuffer& buffer);

 private:
  void ingest(const tf2_msgs::msg::TFMessage& m, bool is_static);
  Node& node_;
  TransformBuffer& buffer_;
  std::shared_ptr<Subscription<tf2_msgs::msg::TFMessage>> dynamic_, static_;
};

}  // namespace gpipm
