// IDL constants, defaults, type names and the traits machinery.

#include <gtest/gtest.h>

#include <string>

#include "gpipm_interfaces/msg/camera_info.hpp"
#include "gpipm_interfaces/msg/clock.hpp"
#include "gpipm_interfaces/msg/log.hpp"
#include "gpipm_interfaces/msg/object_track.hpp"
#include "gpipm_interfaces/msg/parameter_value.hpp"
#include "gpipm_interfaces/msg/point_cloud2.hpp"
#include "gpipm_interfaces/msg/sorting_action.hpp"
#include "gpipm_interfaces/msg/string.hpp"

namespace gpipm_interfaces {
namespace {

static_assert(gpipm::is_message_v<msg::PointCloud2>);
static_assert(gpipm::is_message_v<msg::String>);
static_assert(!gpipm::is_message_v<int>);
static_assert(!gpipm::is_message_v<std::string>);

TEST(Constants, MatchTheRosValues) {
  EXPECT_EQ(msg::PointField::INT8, 1);
  EXPECT_EQ(msg::PointField::UINT32, 6);
  EXPECT_EQ(msg::PointField::FLOAT32, 7);
  EXPECT_EQ(msg::PointField::FLOAT64, 8);
  EXPECT_EQ(msg::Log::DEBUG, 10);
  EXPECT_EQ(msg::Log::INFO, 20);
  EXPECT_EQ(msg::Log::WARN, 30);
  EXPECT_EQ(msg::Log::ERROR, 40);
  EXPECT_EQ(msg::Log::FATAL, 50);
  EXPECT_EQ(msg::ParameterValue::NOT_SET, 0);
  EXPECT_EQ(msg::ParameterValue::DOUBLE, 3);
  EXPECT_EQ(msg::ParameterValue::STRING, 4);
  EXPECT_EQ(msg::ParameterValue::STRING_ARRAY, 9);
  EXPECT_EQ(msg::ObjectTrack::STATUS_PRESENT, 0);
  EXPECT_EQ(msg::ObjectTrack::STATUS_VANISHED, 4);
  EXPECT_EQ(msg::SortingAction::LOOK_AGAIN, 2);
  EXPECT_EQ(msg::SortingAction::NONE, 3);
  EXPECT_STREQ(msg::CameraInfo::PLUMB_BOB, "plumb_bob");
  EXPECT_STREQ(msg::CameraInfo::RATIONAL_POLYNOMIAL, "rational_polynomial");
}

TEST(Constants, AgreeWithTheIdlcMacros) {
  EXPECT_EQ(msg::Log::INFO, gpipm_interfaces_msg_Log_Constants_INFO);
  EXPECT_EQ(msg::PointField::FLOAT64, gpipm_interfaces_msg_PointField_Constants_FLOAT64);
  EXPECT_EQ(msg::ParameterValue::BYTE_ARRAY, gpipm_interfaces_msg_ParameterValue_Constants_BYTE_ARRAY);
}

TEST(Defaults, AreZeroAndEmpty) {
  const msg::CameraInfo info;
  EXPECT_EQ(info.width, 0u);
  EXPECT_TRUE(info.distortion_model.empty());
  EXPECT_TRUE(info.d.empty());
  for (double v : info.k) {
    EXPECT_EQ(v, 0.0);
  }
  EXPECT_FALSE(info.roi.do_rectify);
  const msg::Clock clock;
  EXPECT_EQ(clock.clock.sec, 0);
  EXPECT_EQ(clock.clock.nanosec, 0u);
}

TEST(Traits, TypeNameIsTheDdsTypeName) {
  using Traits = gpipm::MessageTraits<msg::PointCloud2>;
  EXPECT_STREQ(Traits::type_name, "gpipm_interfaces::msg::PointCloud2");
  EXPECT_STREQ(Traits::descriptor()->m_typename, Traits::type_name);
  EXPECT_STREQ(Traits::idl_path, "gpipm_interfaces/msg/PointCloud2.idl");
  EXPECT_STREQ(gpipm::MessageTraits<msg::String>::descriptor()->m_typename, "gpipm_interfaces::msg::String");
}

TEST(CArena, HandsOutZeroedArraysAndNothingForZero) {
  gpipm::CArena arena;
  EXPECT_EQ(arena.alloc_array<double>(0), nullptr);
  EXPECT_EQ(arena.block_count(), 0u);
  double* values = arena.alloc_array<double>(1000);
  ASSERT_NE(values, nullptr);
  for (int i = 0; i < 1000; ++i) {
    EXPECT_EQ(values[i], 0.0);
  }
  gpipm_interfaces_msg_PointField* fields = arena.alloc_array<gpipm_interfaces_msg_PointField>(3);
  EXPECT_EQ(fields[2].name, nullptr);
  EXPECT_EQ(arena.block_count(), 2u);
  gpipm::CArena moved = std::move(arena);
  EXPECT_EQ(moved.block_count(), 2u);
  moved.clear();
  EXPECT_EQ(moved.block_count(), 0u);
}

}  // namespace
}  // namespace gpipm_interfaces
