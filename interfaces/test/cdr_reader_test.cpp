// The CDR writer and reader: messages written by CdrSizer/CdrWriter read back equal with CdrReader, the bytes of
// a small message are the plain-CDR layout byte for byte, and bad buffers are refused with the type and member
// named. (Byte equality with independent serializers, and with rmw_cyclonedds on the wire, is tested across
// processes in gpipm_system_tests.)

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "gpipm_interfaces/cdr_reader.hpp"
#include "gpipm_interfaces/cdr_writer.hpp"
#include "rcl_interfaces/msg/parameter_type.hpp"
#include "rcl_interfaces/msg/parameter_value.hpp"
#include "gpipm_interfaces/msg/scene_state.hpp"
#include "std_msgs/msg/header.hpp"
#include "test_messages.hpp"

namespace gpipm_interfaces {
namespace {

// `msg` as DDS carries it: the 4-byte XCDR1 little-endian header, then the body.
template <class T>
std::vector<unsigned char> serialized(const T& msg) {
  CdrSizer sizer;
  gpipm::MessageTraits<T>::cdr_size(msg, sizer);
  std::vector<unsigned char> bytes(4 + sizer.size());
  bytes[1] = 0x01;
  CdrWriter writer(bytes.data() + 4, sizer.size());
  gpipm::MessageTraits<T>::to_cdr(msg, writer);
  EXPECT_EQ(writer.written(), sizer.size());
  return bytes;
}

template <class T>
T read_back(const std::vector<unsigned char>& bytes) {
  T out;
  CdrReader reader(bytes.data(), bytes.size(), gpipm::MessageTraits<T>::type_name);
  gpipm::MessageTraits<T>::from_cdr(reader, out);
  EXPECT_LE(reader.remaining(), 3u) << "bytes left after the last member beyond end padding";
  return out;
}

rcl_interfaces::msg::ParameterValue make_parameter_value() {
  rcl_interfaces::msg::ParameterValue v;
  v.type = rcl_interfaces::msg::ParameterType::PARAMETER_STRING_ARRAY;
  v.bool_value = true;
  v.integer_value = -1234567890123;
  v.double_value = 0.1;
  v.string_value = "odd";  // 3 bytes + NUL: the int64 sequence after it needs padding
  v.byte_array_value = {1, 2, 3};
  v.bool_array_value = {true, false, true};
  v.integer_array_value = {INT64_MIN, 0, INT64_MAX};
  v.double_array_value = {1.5, -2.25};
  v.string_array_value = {"", "a", "bc", "with space"};
  return v;
}

msg::SceneState make_scene_state() {
  msg::SceneState s;
  s.header.frame_id = "table";
  s.header.stamp.sec = 17;
  s.header.stamp.nanosec = 5;
  for (uint32_t id = 1; id <= 3; ++id) {
    msg::ObjectTrack t;
    t.track_id = id;
    t.status = static_cast<uint8_t>(id % 3);
    t.position.x = 0.1 * id;
    t.extent.z = 0.05;
    t.class_names = {"mug", "can"};
    t.belief = {0.75, 0.25};
    t.label = id == 2 ? "" : "mug";
    t.confidence = 0.75;
    t.observations = id;
    s.tracks.push_back(t);
  }
  return s;
}

TEST(CdrRoundTrip, ReadsBackWhatWasWritten) {
  const rcl_interfaces::msg::ParameterValue v = make_parameter_value();
  EXPECT_EQ(read_back<rcl_interfaces::msg::ParameterValue>(serialized(v)), v);
  const msg::SceneState s = make_scene_state();
  EXPECT_EQ(read_back<msg::SceneState>(serialized(s)), s);
  const tf2_msgs::msg::TFMessage tf = test::make_tf_message();
  EXPECT_EQ(read_back<tf2_msgs::msg::TFMessage>(serialized(tf)), tf);
  const sensor_msgs::msg::CameraInfo info = test::make_camera_info();
  EXPECT_EQ(read_back<sensor_msgs::msg::CameraInfo>(serialized(info)), info);
  const sensor_msgs::msg::PointCloud2 cloud = test::make_cloud(640 * 480 * 16);
  EXPECT_TRUE(read_back<sensor_msgs::msg::PointCloud2>(serialized(cloud)) == cloud);
}

TEST(CdrWriter, WritesPlainCdrByteForByte) {
  std_msgs::msg::Header h;
  h.stamp.sec = 1;
  h.stamp.nanosec = 2;
  h.frame_id = "ab";
  const std::vector<unsigned char> expected = {0x00, 0x01, 0, 0,  // XCDR1 little endian
                                               1, 0, 0, 0, 2, 0, 0, 0, 3, 0, 0, 0, 'a', 'b', 0};
  EXPECT_EQ(serialized(h), expected);
  // An int64 after a 3-byte string is aligned to 8 from the start of the body.
  rcl_interfaces::msg::ParameterValue v;
  v.type = 4;
  v.bool_value = true;
  v.integer_value = -2;
  const auto bytes = serialized(v);
  ASSERT_GE(bytes.size(), 4u + 16u);
  EXPECT_EQ(bytes[4], 4);
  EXPECT_EQ(bytes[5], 1);
  for (int i = 6; i < 12; ++i) EXPECT_EQ(bytes[i], 0) << "padding at " << i;
  EXPECT_EQ(bytes[12], 0xfe);
}

std::string error_of(const std::vector<unsigned char>& bytes) {
  try {
    read_back<rcl_interfaces::msg::ParameterValue>(bytes);
  } catch (const CdrError& e) {
    return e.what();
  }
  return "";
}

TEST(CdrReader, TruncatedSampleNamesTypeAndMember) {
  auto bytes = serialized(make_parameter_value());
  bool saw_member = false;
  // Every strict prefix must be refused, never read past the end.
  for (std::size_t n = 0; n + 1 < bytes.size(); ++n) {
    const std::vector<unsigned char> prefix(bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(n));
    const std::string error = error_of(prefix);
    ASSERT_FALSE(error.empty()) << "prefix of " << n << " bytes was accepted";
    EXPECT_NE(error.find("rcl_interfaces::msg::dds_::ParameterValue_"), std::string::npos) << error;
    saw_member = saw_member || error.find("ParameterValue.string_array_value") != std::string::npos;
  }
  EXPECT_TRUE(saw_member);
}

TEST(CdrReader, RefusesUnknownEncapsulationAndHugeLengths) {
  EXPECT_NE(error_of({0x00, 0x0b, 0, 0, 1}).find("unsupported encapsulation 0x000b"), std::string::npos);
  // type, bool, then an int64 at offset 8 and a double, then a string length of 4 GB.
  std::vector<unsigned char> bytes = {0x00, 0x01, 0, 0, 1, 1, 0, 0, 0, 0, 0, 0};
  bytes.resize(4 + 24, 0);
  for (int i = 0; i < 4; ++i) bytes.push_back(0xff);
  const std::string error = error_of(bytes);
  EXPECT_NE(error.find("ParameterValue.string_value claims 4294967295 elements"), std::string::npos) << error;
}

TEST(CdrReader, RefusesBadBooleanAndMissingNul) {
  std::vector<unsigned char> bytes = {0x00, 0x01, 0, 0, 1, 7};
  EXPECT_NE(error_of(bytes).find("ParameterValue.bool_value holds 7"), std::string::npos);
  bytes = {0x00, 0x01, 0, 0, 1, 1, 0, 0, 0, 0, 0, 0};
  bytes.resize(4 + 24, 0);
  bytes.insert(bytes.end(), {2, 0, 0, 0, 0x61, 0x62});  // length 2, "ab" without its NUL
  EXPECT_NE(error_of(bytes).find("not a NUL-terminated string"), std::string::npos) << error_of(bytes);
}

}  // namespace
}  // namespace gpipm_interfaces
