// gpipm_calibration::CameraExtrinsics: the calibrated camera extrinsics as transforms.
//  - `chain`: a pan/tilt head chain (write_pan_tilt_head_yaml). For each JointState on `joint_states` that carries
//    the pan and tilt joints it publishes base_frame -> left/right camera frame on /tf, stamped with the joint
//    state's stamp (or now when that is zero) — the cameras' extrinsics updated with the head's motion.
//  - `handeye`: a hand-eye result (write_handeye_yaml). Publishes its transform once on /tf_static (latched):
//    ee -> camera (eye-in-hand) or base -> camera (eye-to-hand); `parent_frame` / `child_frame` rename them.
// Exactly one of the two must be given.
#include <gpipm/component.hpp>
#include <gpipm/node.hpp>
#include <gpipm/transforms.hpp>
#include <sensor_msgs/msg/joint_state.hpp>

#include <chrono>
#include <memory>
#include <stdexcept>
#include <string>

#include "gpipm_calibration/calibration_error.hpp"
#include "gpipm_calibration/handeye_calibration.hpp"
#include "gpipm_calibration/pan_tilt_head.hpp"

namespace gpipm::calibration {

namespace calibration = gpipm::calibration;

class CameraExtrinsics : public gpipm::Node {
 public:
  explicit CameraExtrinsics(const gpipm::NodeOptions& options) : Node("camera_extrinsics", options) {
    const std::string chain = declare_parameter<std::string>(
        "chain", "", "pan/tilt head chain YAML: camera transforms on /tf from joint_states", true);
    const std::string handeye = declare_parameter<std::string>(
        "handeye", "", "hand-eye result YAML: its transform once on /tf_static", true);
    const std::string parent = declare_parameter<std::string>(
        "parent_frame", "", "handeye only: parent frame (default ee or base, by the setup in the file)", true);
    const std::string child = declare_parameter<std::string>(
        "child_frame", "", "handeye only: child frame (default camera)", true);
    if (chain.empty() == handeye.empty())
      throw std::invalid_argument("camera_extrinsics: set exactly one of the parameters 'chain' and 'handeye' (got " +
                                  std::string(chain.empty() ? "neither" : "both") + ")");
    if (!handeye.empty()) {
      publish_handeye(handeye, parent, child);
    } else {
      start_chain(chain);
    }
  }

 private:
  void publish_handeye(const std::string& path, const std::string& parent, const std::string& child) {
    const calibration::HandEyeTransforms result = calibration::read_handeye_result_yaml(path);
    const auto [default_parent, default_child] = calibration::x_frames(result.setup);
    gpipm::StampedTransform t;
    t.parent = parent.empty() ? default_parent : parent;
    t.child = child.empty() ? default_child : child;
    t.stamp = now();
    t.transform = result.X;
    static_tf_ = std::make_unique<gpipm::StaticTransformBroadcaster>(*this);
    static_tf_->send(t);
    get_logger().info("%s: %s -> %s on /tf_static (%s)", path.c_str(), t.parent.c_str(), t.child.c_str(),
                      calibration::to_string(result.setup).c_str());
  }

  void start_chain(const std::string& path) {
    head_ = calibration::read_pan_tilt_head_yaml(path);
    tf_ = std::make_unique<gpipm::TransformBroadcaster>(*this);
    joints_ = create_subscription<sensor_msgs::msg::JointState>("joint_states", gpipm::QoS::reliable(10),
                                                   [this](const sensor_msgs::msg::JointState& m) { on_joint_state(m); });
    get_logger().info("%s: %s -> {%s, %s} from joints %s, %s on %s", path.c_str(), head_.base_frame.c_str(),
                      head_.left_camera_frame.c_str(), head_.right_camera_frame.c_str(), head_.pan.name.c_str(),
                      head_.tilt.name.c_str(), joints_->topic_name().c_str());
  }

  void on_joint_state(const sensor_msgs::msg::JointState& m) {
    std::pair<double, double> q;
    try {
      q = head_.joint_positions(m.name, m.position);
    } catch (const calibration::CalibrationError& e) {
      report_bad_joint_state(e.what());
      return;
    }
    const gpipm::Time stamp = (m.header.stamp.sec == 0 && m.header.stamp.nanosec == 0)
                                  ? now()
                                  : gpipm::Time::from_sec_nanosec(m.header.stamp.sec, m.header.stamp.nanosec);
    std::vector<gpipm::StampedTransform> transforms;
    for (auto camera : {calibration::HeadCamera::left, calibration::HeadCamera::right}) {
      gpipm::StampedTransform t;
      t.parent = head_.base_frame;
      t.child = head_.camera_frame(camera);
      t.stamp = stamp;
      t.transform = head_.camera_pose(camera, q.first, q.second);
      transforms.push_back(std::move(t));
    }
    tf_->send(transforms);
  }

  // Every new kind of error at once, a repeated one at most once a second: a joint state stream runs at 100 Hz.
  void report_bad_joint_state(const std::string& why) {
    const auto t = std::chrono::steady_clock::now();
    ++suppressed_;
    if (why == last_error_ && t - last_report_ < std::chrono::seconds(1)) return;
    get_logger().error("%s: %s; camera transforms not published (%zu such message%s)", joints_->topic_name().c_str(),
                       why.c_str(), suppressed_, suppressed_ == 1 ? "" : "s");
    last_error_ = why;
    last_report_ = t;
    suppressed_ = 0;
  }

  calibration::PanTiltHead head_;
  std::unique_ptr<gpipm::TransformBroadcaster> tf_;
  std::unique_ptr<gpipm::StaticTransformBroadcaster> static_tf_;
  std::shared_ptr<gpipm::Subscription<sensor_msgs::msg::JointState>> joints_;
  std::string last_error_;
  std::chrono::steady_clock::time_point last_report_{};
  size_t suppressed_ = 0;
};

}  // namespace gpipm::calibration

GPIPM_REGISTER_COMPONENT_AS(gpipm_calibration, CameraExtrinsics, gpipm::calibration::CameraExtrinsics)
