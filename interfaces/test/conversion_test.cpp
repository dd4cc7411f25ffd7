// to_c / from_c: round trips, zero-copy borrowing, and the errors for what C cannot carry.

#include <gtest/gtest.h>

#include <cstring>
#include <stdexcept>
#include <string>

#include "gpipm_interfaces/msg/camera_info.hpp"
#include "gpipm_interfaces/msg/load_node_request.hpp"
#include "gpipm_interfaces/msg/point_cloud2.hpp"
#include "gpipm_interfaces/msg/tf_message.hpp"
#include "test_messages.hpp"

namespace gpipm_interfaces {
namespace {

template <class T>
T round_trip(const T& msg) {
  using Traits = gpipm::MessageTraits<T>;
  gpipm::CArena arena;
  typename Traits::CType c{};
  Traits::to_c(msg, c, arena);
  T back;
  Traits::from_c(c, back);
  return back;
}

TEST(Conversion, PointCloud2WithFiveMegabytesRoundTrips) {
  const msg::PointCloud2 cloud = test::make_cloud(5 * 1024 * 1024);
  ASSERT_EQ(cloud.data.size(), 5u * 1024 * 1024);
  const msg::PointCloud2 back = round_trip(cloud);
  EXPECT_TRUE(back == cloud);
  EXPECT_NE(back.data.data(), cloud.data.data());  // from_c copies
}

TEST(Conversion, PointCloud2DataIsBorrowedNotCopied) {
  const msg::PointCloud2 cloud = test::make_cloud(5 * 1024 * 1024);
  gpipm::CArena arena;
  gpipm_interfaces_msg_PointCloud2 c{};
  gpipm::MessageTraits<msg::PointCloud2>::to_c(cloud, c, arena);
  EXPECT_EQ(c.data._buffer, cloud.data.data());
  EXPECT_EQ(c.data._length, cloud.data.size());
  EXPECT_EQ(c.data._maximum, cloud.data.size());
  EXPECT_FALSE(c.data._release);
  EXPECT_EQ(c.header.frame_id, cloud.header.frame_id.c_str());
  // Only the array of C PointFields had to be built.
  EXPECT_EQ(arena.block_count(), 1u);
  ASSERT_EQ(c.fields._length, 4u);
  EXPECT_STREQ(c.fields._buffer[3].name, "rgb");
  EXPECT_EQ(c.fields._buffer[3].offset, 12u);
  EXPECT_EQ(c.width, cloud.width);
  EXPECT_EQ(c.row_step, cloud.row_step);
}

TEST(Conversion, EqualityNoticesOneChangedByte) {
  const msg::PointCloud2 cloud = test::make_cloud(4096);
  msg::PointCloud2 changed = cloud;
  changed.data[4000] ^= 1;
  EXPECT_TRUE(changed != cloud);
  changed = cloud;
  changed.fields[2].name = "w";
  EXPECT_FALSE(changed == cloud);
}

TEST(Conversion, TfMessageWithNestedSequencesRoundTrips) {
  const msg::TFMessage tf = test::make_tf_message();
  gpipm::CArena arena;
  gpipm_interfaces_msg_TFMessage c{};
  gpipm::MessageTraits<msg::TFMessage>::to_c(tf, c, arena);
  ASSERT_EQ(c.transforms._length, 3u);
  EXPECT_STREQ(c.transforms._buffer[2].child_frame_id, "link2");
  EXPECT_STREQ(c.transforms._buffer[2].header.frame_id, "link1");
  EXPECT_DOUBLE_EQ(c.transforms._buffer[1].transform.translation.y, -0.25);
  msg::TFMessage back;
  gpipm::MessageTraits<msg::TFMessage>::from_c(c, back);
  EXPECT_EQ(back, tf);
}

TEST(Conversion, LoadNodeRequestWithStringsAndParametersRoundTrips) {
  const msg::LoadNodeRequest request = test::make_load_node_request();
  gpipm::CArena arena;
  gpipm_interfaces_msg_LoadNodeRequest c{};
  gpipm::MessageTraits<msg::LoadNodeRequest>::to_c(request, c, arena);
  // sequence<string> elements point at the C++ strings
  ASSERT_EQ(c.remap_rules._length, 2u);
  EXPECT_EQ(c.remap_rules._buffer[1], request.remap_rules[1].c_str());
  ASSERT_EQ(c.parameters._length, 2u);
  EXPECT_EQ(c.parameters._buffer[1].value.integer_array_value._buffer,
            request.parameters[1].value.integer_array_value.data());
  ASSERT_EQ(c.parameters._buffer[1].value.bool_array_value._length, 3u);
  EXPECT_FALSE(c.parameters._buffer[1].value.bool_array_value._buffer[1]);
  EXPECT_EQ(c.parameter_sources._length, 2u);
  msg::LoadNodeRequest back;
  gpipm::MessageTraits<msg::LoadNodeRequest>::from_c(c, back);
  EXPECT_EQ(back, request);
  EXPECT_EQ(back.parameters[1].value.string_array_value[3], "ünïcødé");
}

TEST(Conversion, CameraInfoWithFixedArraysRoundTrips) {
  const msg::CameraInfo info = test::make_camera_info();
  gpipm::CArena arena;
  gpipm_interfaces_msg_CameraInfo c{};
  gpipm::MessageTraits<msg::CameraInfo>::to_c(info, c, arena);
  EXPECT_DOUBLE_EQ(c.k[2], 319.5);
  EXPECT_DOUBLE_EQ(c.p[3], -26.25);
  EXPECT_TRUE(c.roi.do_rectify);
  EXPECT_EQ(arena.block_count(), 0u);
  msg::CameraInfo back;
  gpipm::MessageTraits<msg::CameraInfo>::from_c(c, back);
  EXPECT_EQ(back, info);
}

TEST(Conversion, FromCReplacesEverythingInTheTarget) {
  const msg::TFMessage small = test::make_tf_message();
  msg::TFMessage target = small;
  target.transforms.resize(7);
  target.transforms[0].child_frame_id = "stale";
  gpipm::CArena arena;
  gpipm_interfaces_msg_TFMessage c{};
  gpipm::MessageTraits<msg::TFMessage>::to_c(small, c, arena);
  gpipm::MessageTraits<msg::TFMessage>::from_c(c, target);
  EXPECT_EQ(target, small);
}

TEST(Conversion, EmptyMessageGivesEmptyCSequences) {
  const msg::PointCloud2 empty;
  gpipm::CArena arena;
  gpipm_interfaces_msg_PointCloud2 c{};
  gpipm::MessageTraits<msg::PointCloud2>::to_c(empty, c, arena);
  EXPECT_EQ(c.data._length, 0u);
  EXPECT_EQ(c.fields._length, 0u);
  EXPECT_STREQ(c.header.frame_id, "");
  EXPECT_EQ(arena.block_count(), 0u);
  EXPECT_EQ(round_trip(empty), empty);
}

TEST(Conversion, StringWithNulIsRejectedNamingTheMember) {
  msg::LoadNodeRequest request = test::make_load_node_request();
  request.node_name = std::string("seg\0menter", 10);
  gpipm::CArena arena;
  gpipm_interfaces_msg_LoadNodeRequest c{};
  try {
    gpipm::MessageTraits<msg::LoadNodeRequest>::to_c(request, c, arena);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("gpipm_interfaces::msg::LoadNodeRequest.node_name"),
              std::string::npos)
        << error.what();
    EXPECT_NE(std::string(error.what()).find("offset 3"), std::string::npos) << error.what();
  }
}

TEST(Conversion, CSequenceWithoutBufferIsRejectedNamingTheMember) {
  gpipm_interfaces_msg_PointCloud2 c{};
  c.data._length = 3;
  c.data._buffer = nullptr;
  msg::PointCloud2 out;
  try {
    gpipm::MessageTraits<msg::PointCloud2>::from_c(c, out);
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("gpipm_interfaces::msg::PointCloud2.data"), std::string::npos)
        << error.what();
  }
}

TEST(Conversion, NullCStringReadsAsEmpty) {
  gpipm_interfaces_msg_Header c{};
  c.frame_id = nullptr;
  msg::Header out;
  out.frame_id = "old";
  gpipm::MessageTraits<msg::Header>::from_c(c, out);
  EXPECT_EQ(out.frame_id, "");
}

}  // namespace
}  // namespace gpipm_interfaces
