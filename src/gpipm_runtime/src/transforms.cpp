#include "gpipm/transforms.hpp"

#include <cmath>

namespace gpipm {


geometry_msgs::msg::TransformStamped to_msg(const StampedTransform& t) {
  geometry_msgs::msg::TransformStamped m;
  const auto [sec, nsec] = t.stamp.to_sec_nanosec();
  m.header.stamp.sec = sec;
  m.header.stamp.nanosec = nsec;
  m.header.frame_id = t.parent;
  m.child_frame_id = t.child;
  const Eigen::Vector3d p = t.transform.translation();
  const Eigen::Quaterniond q(t.transform.rotation());
  m.transform.translation.x = p.x();
  m.transform.translation.y = p.y();
  m.transform.translation.z = p.z();
  m.transform.rotation.x = q.x();
  m.transform.rotation.y = q.y();
  m.transform.rotation.z = q.z();
  m.transform.rotation.w = q.w();
  return m;
}

StampedTransform from_msg(const geometry_msgs::msg::TransformStamped& m) {
  const auto& r = m.transform.rotation;
  Eigen::Quaterniond q(r.w, r.x, r.y, r.z);
  const double n = q.norm();
  if (!std::isfinite(n) || n < 1e-9)
    throw std::invalid_argument("transform " + m.header.frame_id + " -> " + m.child_frame_id +
                                " has an invalid rotation quaternion");
  q.normalize();
  StampedTransform t;
  t.parent = m.header.frame_id;
  t.child = m.child_frame_id;
  t.stamp = Time::from_sec_nanosec(m.header.stamp.sec, m.header.stamp.nanosec);
  t.transform = Eigen::Isometry3d::Identity();
  t.transform.linear() = q.toRotationMatrix();
  t.transform.translation() = Eigen::Vector3d(m.transform.translation.x, m.transform.translation.y,
                                              m.transform.translation.z);
  return t;
}

TransformBroadcaster::TransformBroadcaster(Node& node)
    : pub_(node.create_publisher<tf2_msgs::msg::TFMessage>("/tf", QoS::reliable(100))) {}

void TransformBroadcaster::send(const std::vector<StampedTransform>& transforms) {
  tf2_msgs::msg::TFMessage m;
  for (const auto& t : transforms) m.transforms.push_back(to_msg(t));
  pub_->publish(std::move(m));
}

StaticTransformBroadcaster::StaticTransformBroadcaster(Node& node)
    : pub_(node.create_publisher<tf2_msgs::msg::TFMessage>("/tf_static", QoS::latched(1))) {}

void StaticTransformBroadcaster::send(const std::vector<StampedTransform>& transforms) {
  for (const auto& t : transforms) {
    auto m = to_msg(t);
    bool replaced = false;
    for (auto& existing : all_.transforms)
      if (existing.child_frame_id == m.child_frame_id) {
        existing = m;
        replaced = true;
      }
    if (!replaced) all_.transforms.push_back(std::move(m));
  }
  pub_->publish(all_);
}

TransformListener::TransformListener(Node& node, TransformBuffer& buffer) : node_(node), buffer_(buffer) {
  dynamic_ = node.create_subscription<tf2_msgs::msg::TFMessage>("/tf", QoS::reliable(100),
                                                      [this](const tf2_msgs::msg::TFMessage& m) { ingest(m, false); });
  // Several static broadcasters each latch their own set: keep enough history for all of them.
  static_ = node.create_subscription<tf2_msgs::msg::TFMessage>("/tf_static", QoS::latched(100),
                                                     [this](const tf2_msgs::msg::TFMessage& m) { ingest(m, true); });
}

void TransformListener::ingest(const tf2_msgs::msg::TFMessage& m, bool is_static) {
  for (const auto& t : m.transforms) {
    try {
      buffer_.set_transform(from_msg(t), is_static ? "/tf_static" : "/tf", is_static);
    } catch (const std::exception& e) {
      node_.get_logger().warn("ignoring transform %s -> %s: %s", t.header.frame_id.c_str(),
                              t.child_frame_id.c_str(), e.what());
    }
  }
}

}  // namespace gpipm
