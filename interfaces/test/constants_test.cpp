// IDL constants, defaults, type names and the traits machinery.

#include <gtest/gtest.h>

#include <string>

#include "gpipm_interfaces/type_names.hpp"

#include "geometry_msgs/msg/quaternion.hpp"
#include "gpipm_interfaces/msg/cycle_report.hpp"

#include "sensor_msgs/msg/camera_info.hpp"
#include "rosgraph_msgs/msg/clock.hpp"
#include "rcl_interfaces/msg/log.hpp"
#include "gpipm_interfaces/msg/object_track.hpp"
#include "rcl_interfaces/msg/parameter_type.hpp"
#include "rcl_interfaces/msg/parameter_value.hpp"
#include "sensor_msgs/msg/point_cloud2.hpp"
#include "gpipm_interfaces/msg/sorting_action.hpp"
#include "std_msgs/msg/string.hpp"

namespace gpipm_interfaces {
namespace {

static_assert(gpipm::is_message_v<sensor_msgs::msg::PointCloud2>);
static_assert(gpipm::is_message_v<std_msgs::msg::String>);
static_assert(!gpipm::is_message_v<int>);
static_assert(!gpipm::is_message_v<std::string>);

TEST(Constants, MatchTheRosValues) {
  EXPECT_EQ(sensor_msgs::msg::PointField::INT8, 1);
  EXPECT_EQ(sensor_msgs::msg::PointField::UINT32, 6);
  EXPECT_EQ(sensor_msgs::msg::PointField::FLOAT32, 7);
  EXPECT_EQ(sensor_msgs::msg::PointField::FLOAT64, 8);
  EXPECT_EQ(rcl_interfaces::msg::Log::DEBUG, 10);
  EXPECT_EQ(rcl_interfaces::msg::Log::INFO, 20);
  EXPECT_EQ(rcl_interfaces::msg::Log::WARN, 30);
  EXPECT_EQ(rcl_interfaces::msg::Log::ERROR, 40);
  EXPECT_EQ(rcl_interfaces::msg::Log::FATAL, 50);
  EXPECT_EQ(rcl_interfaces::msg::ParameterType::PARAMETER_NOT_SET, 0);
  EXPECT_EQ(rcl_interfaces::msg::ParameterType::PARAMETER_DOUBLE, 3);
  EXPECT_EQ(rcl_interfaces::msg::ParameterType::PARAMETER_STRING, 4);
  EXPECT_EQ(rcl_interfaces::msg::ParameterType::PARAMETER_STRING_ARRAY, 9);
  EXPECT_EQ(msg::ObjectTrack::STATUS_PRESENT, 0);
  EXPECT_EQ(msg::ObjectTrack::STATUS_VANISHED, 4);
  EXPECT_EQ(msg::SortingAction::LOOK_AGAIN, 2);
  EXPECT_EQ(msg::SortingAction::NONE, 3);
  EXPECT_STREQ(sensor_msgs::msg::CameraInfo::PLUMB_BOB, "plumb_bob");
  EXPECT_STREQ(sensor_msgs::msg::CameraInfo::RATIONAL_POLYNOMIAL, "rational_polynomial");
}

TEST(Defaults, AreZeroAndEmpty) {
  const sensor_msgs::msg::CameraInfo info;
  EXPECT_EQ(info.width, 0u);
  EXPECT_TRUE(info.distortion_model.empty());
  EXPECT_TRUE(info.d.empty());
  for (double v : info.k) {
    EXPECT_EQ(v, 0.0);
  }
  EXPECT_FALSE(info.roi.do_rectify);
  const rosgraph_msgs::msg::Clock clock;
  EXPECT_EQ(clock.clock.sec, 0);
  EXPECT_EQ(clock.clock.nanosec, 0u);
}

TEST(Defaults, FollowTheIdlDefaultAnnotation) {
  const geometry_msgs::msg::Quaternion q;  // ROS 2: float64 w 1.0
  EXPECT_EQ(q.x, 0.0);
  EXPECT_EQ(q.w, 1.0);
}

TEST(TypeNames, DdsAndRosSpellings) {
  EXPECT_EQ(dds_type_name("sensor_msgs/msg/PointCloud2"), "sensor_msgs::msg::dds_::PointCloud2_");
  EXPECT_EQ(dds_type_name("composition_interfaces/srv/LoadNode_Request"),
            "composition_interfaces::srv::dds_::LoadNode_Request_");
  EXPECT_EQ(dds_type_name("gpipm_interfaces::msg::CycleReport"), "gpipm_interfaces::msg::CycleReport");
  EXPECT_EQ(dds_type_name("NoSlash"), "NoSlash");
  EXPECT_EQ(ros_type_name("sensor_msgs::msg::dds_::PointCloud2_"), "sensor_msgs/msg/PointCloud2");
  EXPECT_EQ(ros_type_name("gpipm_interfaces::msg::PointCloud2"), "gpipm_interfaces::msg::PointCloud2");
  EXPECT_EQ(ros_type_name("Unrelated"), "Unrelated");
}

TEST(Traits, TypeNamesAreRos2s) {
  using Traits = gpipm::MessageTraits<sensor_msgs::msg::PointCloud2>;
  EXPECT_STREQ(Traits::type_name, "sensor_msgs::msg::dds_::PointCloud2_");
  EXPECT_STREQ(Traits::ros_type_name, "sensor_msgs/msg/PointCloud2");
  EXPECT_STREQ(gpipm::MessageTraits<std_msgs::msg::String>::type_name, "std_msgs::msg::dds_::String_");
  EXPECT_STREQ(gpipm::MessageTraits<msg::CycleReport>::type_name, "gpipm_interfaces::msg::dds_::CycleReport_");
  EXPECT_STREQ(gpipm::MessageTraits<rcl_interfaces::msg::Log>::ros_type_name, "rcl_interfaces/msg/Log");
}

}  // namespace
}  // namespace gpipm_interfaces
