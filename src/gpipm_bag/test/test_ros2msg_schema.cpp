// The ros2msg front end: rosbag2's concatenated .msg definitions become the same model the decoder reads; our
// registry's texts decode our own CDR; hand-written texts with comments, constants, defaults, bounds and every
// name form parse; what cannot be decoded is refused with the line.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "cdr_samples.hpp"
#include "gpipm_bag/cdr_decoder.hpp"
#include "gpipm_bag/message_schema.hpp"
#include "gpipm_bag/rosbag2_conventions.hpp"

#if GPIPM_BAG_HAVE_INTERFACES
#include "gpipm_interfaces/type_support.hpp"
#include "sensor_msgs/msg/camera_info.hpp"
#include "tf2_msgs/msg/tf_message.hpp"
#endif

using namespace gpipm::bag;

namespace {

const std::string kSep = "\n" + std::string(80, '=') + "\n";

const DecodedValue& at(const DecodedValue& v, const char* name) {
  const DecodedValue* f = v.field(name);
  if (f == nullptr) throw std::runtime_error(std::string("no field ") + name);
  return *f;
}

std::string member_names(const StructDef& s) {
  std::string out;
  for (const MemberDef& m : s.members) out += (out.empty() ? "" : " ") + m.name + ":" + m.type->spelling();
  return out;
}

TEST(Ros2MsgSchema, ParsesCommentsConstantsDefaultsBoundsAndNameForms) {
  const std::string text =
      "# a comment line\n"
      "uint8 RED=1  # constants are not on the wire\n"
      "string GREETING=\"hi # not a comment\"\n"
      "Header header\n"                      // ROS 1's implicit std_msgs/Header
      "Inner inner   # same package\n"
      "geometry_msgs/Point[2] corners\n"
      "int32[<=5] small\n"
      "string<=10 name \"default\"\n"
      "float64 w 1.0\n"
      "byte[] raw\n"
      "char c\n" +
      kSep + "MSG: std_msgs/Header\nbuiltin_interfaces/Time stamp\nstring frame_id\n" + kSep +
      "MSG: pkg/msg/Inner\n\n  bool flag\n" + kSep + "MSG: geometry_msgs/Point\nfloat64 x\nfloat64 y\nfloat64 z\n";
  const MessageSchema schema = MessageSchema::from_ros2msg(text, "pkg/msg/Outer");
  const StructDef& root = schema.root("pkg/msg/Outer");
  EXPECT_EQ(member_names(root),
            "header:std_msgs::msg::Header inner:pkg::msg::Inner corners:geometry_msgs::msg::Point[2] "
            "small:sequence<int32, 5> name:string<10> w:double raw:sequence<octet> c:uint8");
  EXPECT_EQ(member_names(schema.root("pkg/msg/Inner")), "flag:boolean");
  // A repeated definition (talker.mcap's converter repeats some) counts once, the first.
  const MessageSchema twice = MessageSchema::from_ros2msg(
      "pkg/Inner a\n" + kSep + "MSG: pkg/Inner\nint32 x\n" + kSep + "MSG: pkg/Inner\nint32 x\n", "pkg/msg/Outer");
  EXPECT_EQ(member_names(twice.root("pkg/msg/Inner")), "x:int32");
  // Time is predefined when a file leaves it out.
  EXPECT_EQ(member_names(schema.root("builtin_interfaces/msg/Time")), "sec:int32 nanosec:uint32");
}

TEST(Ros2MsgSchema, RefusesWhatItCannotDecodeNamingTheLine) {
  auto error = [](const std::string& text) {
    try {
      MessageSchema::from_ros2msg(text, "pkg/msg/T");
    } catch (const SchemaError& e) {
      return std::to_string(e.line()) + ": " + e.what();
    }
    return std::string("accepted");
  };
  EXPECT_NE(error("int32 a\nNope b\n").find("2: pkg::msg::T uses type Nope, which the schema does not define"),
            std::string::npos)
      << error("int32 a\nNope b\n");
  EXPECT_NE(error("int32 a\n" + kSep + "IDL: pkg/msg/X\nmodule pkg {};\n").find("ros2idl"), std::string::npos);
  EXPECT_NE(error("int32[x] a\n").find("no valid bound"), std::string::npos);
  EXPECT_THROW(MessageSchema::from_ros2msg("int32 a\n", "NoSlash"), SchemaError);
}

// rmw_cyclonedds writes a wstring in plain CDR as a count of UTF-16 code units, each widened to a 4-byte wchar_t,
// and in XCDR2 as a byte count and the 2-byte units; export shows it as UTF-8.
TEST(Ros2MsgSchema, WideStringsDecodeToUtf8) {
  const MessageSchema schema = MessageSchema::from_ros2msg("wstring w\nwstring<=3 b\n", "pkg/msg/W");
  EXPECT_EQ(member_names(schema.root("pkg/msg/W")), "w:wstring b:wstring<3>");
  // "h", "ü" (U+00FC), and U+1F600 as a surrogate pair: 4 code units; then "ab".
  const std::vector<std::uint8_t> xcdr1 = {0x00, 0x01, 0, 0, 4, 0, 0, 0, 0x68, 0, 0, 0, 0xFC, 0, 0, 0, 0x3D, 0xD8, 0, 0,
                                           0x00, 0xDE, 0, 0, 2, 0, 0, 0, 'a', 0, 0, 0, 'b', 0, 0, 0};
  const std::vector<std::uint8_t> xcdr2 = {0x00, 0x07, 0, 0, 8, 0, 0, 0, 0x68, 0, 0xFC, 0, 0x3D, 0xD8, 0x00, 0xDE,
                                           4, 0, 0, 0, 'a', 0, 'b', 0};
  for (const auto* bytes : {&xcdr1, &xcdr2}) {
    const DecodedValue v = decode_cdr(schema.root("pkg/msg/W"), bytes->data(), bytes->size());
    EXPECT_EQ(std::string(at(v, "w").text), "h\xC3\xBC\xF0\x9F\x98\x80");
    EXPECT_EQ(std::string(at(v, "b").text), "ab");
    const DecodedValue copy = v;  // the text lives as long as any copy
    EXPECT_EQ(std::string(at(copy, "b").text), "ab");
  }
  std::vector<std::uint8_t> long_b = xcdr1;
  long_b[24] = 4;  // 4 code units where 3 at most are allowed
  long_b.insert(long_b.end(), {'c', 0, 0, 0, 'd', 0, 0, 0});
  EXPECT_THROW(decode_cdr(schema.root("pkg/msg/W"), long_b.data(), long_b.size()), CdrDecodeError);
  std::vector<std::uint8_t> cut(xcdr1.begin(), xcdr1.begin() + 14);
  EXPECT_THROW(decode_cdr(schema.root("pkg/msg/W"), cut.data(), cut.size()), CdrDecodeError);
}

TEST(Rosbag2Conventions, QosProfiles) {
  const std::string yaml = offered_qos_profiles_yaml({{true, true, 1}, {false, false, -1}});
  EXPECT_EQ(yaml.rfind("- history: 1\n  depth: 1\n  reliability: 1\n  durability: 1\n  deadline:\n", 0), 0u) << yaml;
  const auto back = parse_offered_qos_profiles(yaml);
  ASSERT_EQ(back.size(), 2u);
  EXPECT_TRUE(back[0].reliable);
  EXPECT_TRUE(back[0].transient_local);
  EXPECT_EQ(back[0].depth, 1);
  EXPECT_FALSE(back[1].reliable);
  EXPECT_EQ(back[1].depth, -1);
  // Jazzy writes names; a discovered writer's unknown history with depth 0 plays as keep-last 10.
  const auto jazzy = parse_offered_qos_profiles(
      "- history: unknown\n  depth: 0\n  reliability: best_effort\n  durability: volatile\n");
  ASSERT_EQ(jazzy.size(), 1u);
  EXPECT_FALSE(jazzy[0].reliable);
  EXPECT_EQ(jazzy[0].depth, 10);
  EXPECT_THROW(parse_offered_qos_profiles("- reliability: sometimes\n"), QosProfileError);
  EXPECT_THROW(parse_offered_qos_profiles("{a: 1}"), QosProfileError);
  EXPECT_TRUE(parse_offered_qos_profiles("").empty());
}

#if GPIPM_BAG_HAVE_INTERFACES
// Every registered type's rosbag2 schema parses, and our CDR of a message decodes with it.
TEST(Ros2MsgSchema, EveryRegisteredSchemaParses) {
  for (const gpipm_interfaces::TypeSupport* t : gpipm_interfaces::all_types()) {
    SCOPED_TRACE(t->ros_type_name);
    const MessageSchema schema = MessageSchema::from_ros2msg(t->ros2msg_schema, t->ros_type_name);
    EXPECT_NO_THROW(schema.root(t->ros_type_name));
  }
}

TEST(Ros2MsgSchema, DecodesOurCdr) {
  sensor_msgs::msg::CameraInfo info;
  info.header.frame_id = "cam";
  info.height = 480;
  info.distortion_model = "plumb_bob";
  info.d = {0.1, -0.2};
  info.k[0] = 525.0;
  info.roi.do_rectify = true;
  const auto* t = gpipm_interfaces::find_type("sensor_msgs/msg/CameraInfo");
  const MessageSchema schema = MessageSchema::from_ros2msg(t->ros2msg_schema, t->ros_type_name);
  const std::vector<std::uint8_t> bytes = gpipm::bag::test::cdr_of(info);
  const DecodedValue v = decode_cdr(schema.root("sensor_msgs/msg/CameraInfo"), bytes.data(), bytes.size());
  EXPECT_EQ(std::string(at(at(v, "header"), "frame_id").text), "cam");
  EXPECT_EQ(at(v, "height").unsigned_integer, 480u);
  EXPECT_EQ(std::string(at(v, "distortion_model").text), "plumb_bob");
  EXPECT_EQ(at(v, "d").count, 2u);
  EXPECT_EQ(at(v, "k").count, 9u);
  EXPECT_TRUE(at(at(v, "roi"), "do_rectify").boolean);
}
#endif

}  // namespace
