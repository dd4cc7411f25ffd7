// The CameraExtrinsics component loaded from its library as the container loads it, talking over DDS: camera
// transforms on /tf from joint states, a hand-eye transform on /tf_static, and the errors it reports.
#include <gtest/gtest.h>

#include <gpipm/component_loader.hpp>
#include <gpipm/executor.hpp>
#include <gpipm/node.hpp>
#include <gpipm/transforms.hpp>
#include <sensor_msgs/msg/joint_state.hpp>
#include <rcl_interfaces/msg/log.hpp>

#include <fstream>
#include <mutex>
#include <unistd.h>

#include "gpipm_calibration/pan_tilt_head.hpp"
#include "gpipm_calibration/pose_conversions.hpp"

using namespace std::chrono_literals;
namespace calibration = gpipm::calibration;

namespace {

std::string temp_path(const std::string& name) {
  return "/tmp/test_camera_extrinsics_" + std::to_string(::getpid()) + "_" + name;
}

gpipm::NodeOptions quiet() {
  gpipm::NodeOptions o;
  o.publish_logs = false;
  return o;
}

calibration::PanTiltHead example_head() {
  calibration::PanTiltHead head;
  head.base_frame = "torso";
  head.base_T_pan = calibration::pose_from_theta_u({0.05, 0, 0.4}, {0, 0, 0.02});
  head.pan_T_tilt = calibration::pose_from_theta_u({0.03, 0.004, 0.08}, {0.01, -0.015, 0.02});
  head.tilt_T_left = calibration::pose_from_theta_u({0.06, 0.06, 0.05}, {-1.2092, 1.2092, -1.2092});
  head.tilt_T_right = calibration::pose_from_theta_u({0.06, -0.06, 0.05}, {-1.2, 1.21, -1.2});
  head.tilt.offset = 0.01;
  return head;
}

class CameraExtrinsicsTest : public ::testing::Test {
 protected:
  std::unique_ptr<gpipm::Node> load(const gpipm::NodeOptions& options) {
    return library_.create("gpipm_calibration::CameraExtrinsics", options);
  }
  gpipm::ComponentLibrary library_{GPIPM_CAMERA_EXTRINSICS_LIBRARY};
};

}  // namespace

TEST_F(CameraExtrinsicsTest, PublishesTheCameraTransformsOfEachJointState) {
  const calibration::PanTiltHead head = example_head();
  const std::string path = temp_path("chain.yaml");
  calibration::write_pan_tilt_head_yaml(path, head);
  gpipm::NodeOptions options;
  options.parameter("chain", path);
  auto component = load(options);
  std::remove(path.c_str());

  gpipm::Node probe("extrinsics_probe", "/", quiet());
  gpipm::TransformBuffer buffer;
  gpipm::TransformListener listener(probe, buffer);
  auto joints = probe.create_publisher<sensor_msgs::msg::JointState>("joint_states", gpipm::QoS::reliable(10));
  std::mutex mutex;
  std::vector<std::string> errors;
  auto logs = probe.create_subscription<rcl_interfaces::msg::Log>("/rosout", gpipm::QoS::reliable(100), [&](const rcl_interfaces::msg::Log& m) {
    std::lock_guard<std::mutex> lock(mutex);
    if (m.level == rcl_interfaces::msg::Log::ERROR) errors.push_back(m.msg);
  });
  gpipm::SingleThreadedExecutor executor;
  executor.add_node(*component);
  executor.add_node(probe);

  sensor_msgs::msg::JointState state;
  state.header.stamp.sec = 5;
  state.name = {"arm_joint", "head_tilt", "head_pan"};
  state.position = {1.0, -0.2, 0.3};
  const gpipm::Time stamp = gpipm::Time::from_sec_nanosec(5, 0);
  // Publish until the subscription has matched (no latching on /tf or joint_states).
  const bool arrived = executor.spin_until(
      [&] {
        if (buffer.can_transform("torso", "right_camera", stamp)) return true;
        joints->publish(state);
        return false;
      },
      10s);
  ASSERT_TRUE(arrived) << "no camera transforms on /tf";
  for (auto camera : {calibration::HeadCamera::left, calibration::HeadCamera::right}) {
    const gpipm::StampedTransform t = buffer.lookup("torso", head.camera_frame(camera), stamp);
    const Eigen::Isometry3d expected = head.camera_pose(camera, 0.3, -0.2);
    EXPECT_LT(calibration::translation_difference(t.transform, expected), 1e-9) << to_string(camera);
    EXPECT_LT(calibration::rotation_difference_deg(t.transform, expected), 1e-6) << to_string(camera);
  }

  sensor_msgs::msg::JointState partial;
  partial.name = {"head_pan"};
  partial.position = {0.1};
  const bool reported = executor.spin_until(
      [&] {
        std::lock_guard<std::mutex> lock(mutex);
        if (!errors.empty()) return true;
        joints->publish(partial);
        return false;
      },
      10s);
  ASSERT_TRUE(reported) << "no error logged for a joint state without head_tilt";
  EXPECT_NE(errors.front().find("joint 'head_tilt' missing (have: head_pan)"), std::string::npos) << errors.front();
  component->stop_callbacks();
}

TEST_F(CameraExtrinsicsTest, PublishesAHandEyeResultOnTfStatic) {
  const std::string path = temp_path("handeye.yaml");
  {
    std::ofstream out(path);
    out << "setup: eye_to_hand\ntranslation: [0.4, -0.1, 1.2]\nquaternion: [0.1, 0.2, 0.3, 0.9]\n"
           "target:\n  translation: [0.01, 0.02, 0.05]\n  quaternion: [0, 0, 0, 1]\n";
  }
  gpipm::NodeOptions options;
  options.parameter("handeye", path).parameter("child_frame", "scene_camera");
  auto component = load(options);  // publishes at once, latched: the listener comes later
  std::remove(path.c_str());

  gpipm::Node probe("extrinsics_static_probe", "/", quiet());
  gpipm::TransformBuffer buffer;
  gpipm::TransformListener listener(probe, buffer);
  gpipm::SingleThreadedExecutor executor;
  executor.add_node(probe);
  ASSERT_TRUE(executor.spin_until([&] { return buffer.can_transform("base", "scene_camera", gpipm::Time{}); }, 10s));
  const auto t = buffer.lookup("base", "scene_camera", gpipm::Time{});
  EXPECT_TRUE(t.transform.translation().isApprox(Eigen::Vector3d(0.4, -0.1, 1.2), 1e-9));
  const Eigen::Quaterniond q = Eigen::Quaterniond(0.9, 0.1, 0.2, 0.3).normalized();
  EXPECT_LT(Eigen::AngleAxisd(Eigen::Quaterniond(t.transform.linear()) * q.inverse()).angle(), 1e-9);
  component->stop_callbacks();
}

TEST_F(CameraExtrinsicsTest, RefusesMissingOrConflictingParameters) {
  const auto error_of = [&](const gpipm::NodeOptions& options) -> std::string {
    try {
      load(options);
    } catch (const std::exception& e) {
      return e.what();
    }
    return "(no error)";
  };
  EXPECT_NE(error_of({}).find("set exactly one of the parameters 'chain' and 'handeye' (got neither)"),
            std::string::npos);
  gpipm::NodeOptions both;
  both.parameter("chain", "a.yaml").parameter("handeye", "b.yaml");
  EXPECT_NE(error_of(both).find("(got both)"), std::string::npos);
  gpipm::NodeOptions missing;
  missing.parameter("chain", "/nonexistent/head.yaml");
  EXPECT_NE(error_of(missing).find("/nonexistent/head.yaml: cannot open"), std::string::npos);
}
