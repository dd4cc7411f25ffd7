// The schema-driven CDR decoder: the bytes gpipm writes for its generated messages decode to the values that
// went in; hand-made payloads cover the other representations (XCDR2, big endian) and the rest of IDL; malformed
// payloads fail with the member path and the offset.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "cdr_samples.hpp"
#include "gpipm_bag/cdr_decoder.hpp"
#include "gpipm_bag/message_schema.hpp"

#if GPIPM_BAG_HAVE_INTERFACES
#include "sensor_msgs/msg/camera_info.hpp"
#include "sensor_msgs/msg/image.hpp"
#include "sensor_msgs/msg/joint_state.hpp"
#include "rcl_interfaces/msg/parameter_type.hpp"
#include "rcl_interfaces/msg/parameter_value.hpp"
#include "sensor_msgs/msg/point_cloud2.hpp"
#include "gpipm_interfaces/msg/segmented_objects.hpp"
#include "tf2_msgs/msg/tf_message.hpp"
#include "gpipm_interfaces/type_support.hpp"
#endif

using namespace gpipm::bag;
using gpipm::bag::test::CdrBuilder;

namespace {

const DecodedValue& at(const DecodedValue& v, const char* name) {
  const DecodedValue* f = v.field(name);
  if (f == nullptr) throw std::runtime_error(std::string("no field ") + name);
  return *f;
}

std::string text(const DecodedValue& v) { return std::string(v.text); }

CdrDecodeError decode_error(const StructDef& root, const std::vector<std::uint8_t>& bytes) {
  try {
    decode_cdr(root, bytes.data(), bytes.size());
  } catch (const CdrDecodeError& e) {
    return e;
  }
  ADD_FAILURE() << "payload decoded but should not have";
  return CdrDecodeError("", "", 0);
}

const char* const kSmallSchema = R"idl(
module t {
  struct Field { string name; uint32 offset; };
  enum Mode { OFF, ON };
  struct Small {
    int32 a;
    double b;
    sequence<Field> fields;
    sequence<octet> data;
    float f[2][2];
    Mode mode;
    boolean flag;
    sequence<string> names;
  };
  @appendable struct Versioned { int32 x; };
  struct Holder { Versioned v; int32 after; };
  @mutable struct Mutable { int32 x; };
};
)idl";

}  // namespace

class HandMade : public ::testing::TestWithParam<std::tuple<bool, bool>> {};

TEST_P(HandMade, DecodesEveryKindOfMember) {
  const auto [big, xcdr2] = GetParam();
  const MessageSchema schema = MessageSchema::from_omgidl(kSmallSchema);
  const StructDef& small = schema.root("t::Small");
  CdrBuilder b(big, xcdr2);
  b.i32(-7).f64(2.5);
  if (xcdr2) b.u32(28);
  b.u32(2).str("x").u32(0).str("yz").u32(4);
  b.u32(3).u8(1).u8(2).u8(3);
  b.f32(1.0f).f32(2.0f).f32(3.0f).f32(4.0f);
  b.u32(1).u8(1);
  if (xcdr2) b.u32(4 + 4 + 2);  // count, length of "a", "a\0"
  b.u32(1).str("a");
  const std::vector<std::uint8_t>& bytes = b.bytes();
  const DecodedValue v = decode_cdr(small, bytes.data(), bytes.size());
  EXPECT_EQ(at(v, "a").signed_integer, -7);
  EXPECT_EQ(at(v, "b").real, 2.5);
  const DecodedValue& fields = at(v, "fields");
  ASSERT_EQ(fields.items.size(), 2u);
  EXPECT_EQ(text(at(fields.items[1], "name")), "yz");
  EXPECT_EQ(at(fields.items[1], "offset").unsigned_integer, 4u);
  const DecodedValue& data = at(v, "data");
  EXPECT_EQ(data.kind, DecodedValue::Kind::bytes);
  ASSERT_EQ(data.count, 3u);
  EXPECT_EQ(data.data[2], 3);
  const DecodedValue& f = at(v, "f");
  ASSERT_EQ(f.items.size(), 2u);
  EXPECT_EQ(f.items[1].count, 2u);
  EXPECT_EQ(f.items[1].number_as_double(0), 3.0);
  EXPECT_EQ(f.items[1].number_as_double(1), 4.0);
  EXPECT_EQ(text(at(v, "mode")), "ON");
  EXPECT_TRUE(at(v, "flag").boolean);
  ASSERT_EQ(at(v, "names").items.size(), 1u);
  EXPECT_EQ(text(at(v, "names").items[0]), "a");
}

INSTANTIATE_TEST_SUITE_P(ByteOrderAndVersion, HandMade,
                         ::testing::Combine(::testing::Bool(), ::testing::Bool()),
                         [](const auto& info) {
                           return std::string(std::get<0>(info.param) ? "big" : "little") +
                                  (std::get<1>(info.param) ? "_xcdr2" : "_xcdr1");
                         });

TEST(CdrDecoder, AppendableStructsInXcdr2SkipMembersTheSchemaDoesNotKnow) {
  const MessageSchema schema = MessageSchema::from_omgidl(kSmallSchema);
  CdrBuilder b(false, true);
  b.u32(8).i32(11).i32(99);  // DHEADER says 8 bytes: x and a member a newer version added
  b.i32(42);
  const DecodedValue v = decode_cdr(schema.root("t::Holder"), b.bytes().data(), b.bytes().size());
  EXPECT_EQ(at(at(v, "v"), "x").signed_integer, 11);
  EXPECT_EQ(at(v, "after").signed_integer, 42);
}

TEST(CdrDecoder, MutableTypesAndUnknownEncapsulationsAreRefused) {
  const MessageSchema schema = MessageSchema::from_omgidl(kSmallSchema);
  CdrBuilder b(false, true);
  b.i32(1);
  EXPECT_NE(std::string(decode_error(schema.root("t::Mutable"), b.bytes()).what()).find("@mutable"), std::string::npos);
  std::vector<std::uint8_t> pl = {0x00, 0x03, 0, 0, 1, 0, 0, 0};
  EXPECT_NE(std::string(decode_error(schema.root("t::Holder"), pl).what()).find("0x0003"), std::string::npos);
  std::vector<std::uint8_t> odd = {0x12, 0x34, 0, 0};
  EXPECT_NE(std::string(decode_error(schema.root("t::Holder"), odd).what()).find("0x1234"), std::string::npos);
  std::vector<std::uint8_t> tiny = {0x00};
  EXPECT_NE(std::string(decode_error(schema.root("t::Holder"), tiny).what()).find("encapsulation"), std::string::npos);
}

TEST(CdrDecoder, StringLengthPastTheEndNamesPathAndOffset) {
  const MessageSchema schema = MessageSchema::from_omgidl(kSmallSchema);
  CdrBuilder b(false, false);
  b.i32(1).f64(0).u32(3).str("a").u32(0).str("b").u32(1).u32(0xFFFFFFFFu);
  const CdrDecodeError e = decode_error(schema.root("t::Small"), b.bytes());
  EXPECT_EQ(e.path(), "fields[2].name");
  EXPECT_EQ(e.offset(), b.bytes().size() - 4);
  const std::string expected = "fields[2].name: string length 4294967295 at offset " +
                               std::to_string(b.bytes().size() - 4) + " runs past the end (" +
                               std::to_string(b.bytes().size()) + " bytes)";
  EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
}

TEST(CdrDecoder, SequenceLengthPastTheEndIsRefusedBeforeAllocating) {
  const MessageSchema schema = MessageSchema::from_omgidl(kSmallSchema);
  CdrBuilder b(true, false);
  b.i32(1).f64(0).u32(0).u32(2000000000u).u8(1);
  const CdrDecodeError e = decode_error(schema.root("t::Small"), b.bytes());
  EXPECT_EQ(e.path(), "data");
  EXPECT_NE(std::string(e.what()).find("sequence length 2000000000"), std::string::npos) << e.what();
  CdrBuilder s(false, false);
  s.i32(1).f64(0).u32(0xFFFFFFF0u);
  EXPECT_EQ(decode_error(schema.root("t::Small"), s.bytes()).path(), "fields");
}

TEST(CdrDecoder, BadBooleanAndNonTerminatedString) {
  const MessageSchema schema = MessageSchema::from_omgidl(
      "struct B { boolean b; }; struct S { string s; };");
  CdrBuilder b(false, false);
  b.u8(2);
  EXPECT_NE(std::string(decode_error(schema.root("B"), b.bytes()).what()).find("holds 2"), std::string::npos);
  CdrBuilder s(false, false);
  s.u32(2).u8('a').u8('b');
  EXPECT_NE(std::string(decode_error(schema.root("S"), s.bytes()).what()).find("not NUL-terminated"), std::string::npos);
}

TEST(CdrDecoder, EveryTruncationOfAPayloadFailsCleanly) {
  const MessageSchema schema = MessageSchema::from_omgidl(kSmallSchema);
  CdrBuilder b(false, false);
  b.i32(-7).f64(2.5).u32(2).str("x").u32(0).str("yz").u32(4).u32(3).u8(1).u8(2).u8(3);
  b.f32(1).f32(2).f32(3).f32(4).u32(1).u8(1).u32(1).str("a");
  const std::vector<std::uint8_t>& full = b.bytes();
  ASSERT_NO_THROW(decode_cdr(schema.root("t::Small"), full.data(), full.size()));
  for (std::size_t n = 0; n < full.size(); ++n) {
    const std::vector<std::uint8_t> cut(full.begin(), full.begin() + static_cast<std::ptrdiff_t>(n));
    EXPECT_THROW(decode_cdr(schema.root("t::Small"), cut.data(), cut.size()), CdrDecodeError) << n << " bytes";
  }
}

#if GPIPM_BAG_HAVE_INTERFACES

namespace msg = gpipm_interfaces::msg;
using gpipm::bag::test::cdr_of;

namespace {

// What gpipm writes (plain CDR, little endian) decoded with the type's installed schema; the other
// representations (XCDR2, big endian) are covered by the hand-built payloads above.
template <class T>
DecodedValue decode_as_gpipm_writes(const T& m, const MessageSchema& schema, std::vector<std::uint8_t>& bytes) {
  bytes = cdr_of(m);
  return decode_cdr(schema.root(gpipm::MessageTraits<T>::type_name), bytes.data(), bytes.size());
}

MessageSchema schema_of(const char* type) { return MessageSchema::from_omgidl(gpipm_interfaces::find_type(type)->omgidl_schema); }

std_msgs::msg::Header header(int sec, const std::string& frame) {
  std_msgs::msg::Header h;
  h.stamp.sec = sec;
  h.stamp.nanosec = 123456789u;
  h.frame_id = frame;
  return h;
}

void expect_header(const DecodedValue& v, const std_msgs::msg::Header& h) {
  EXPECT_EQ(at(at(v, "stamp"), "sec").signed_integer, h.stamp.sec);
  EXPECT_EQ(at(at(v, "stamp"), "nanosec").unsigned_integer, h.stamp.nanosec);
  EXPECT_EQ(text(at(v, "frame_id")), h.frame_id);
}

sensor_msgs::msg::PointCloud2 make_cloud(std::size_t points) {
  sensor_msgs::msg::PointCloud2 c;
  c.header = header(17, "camera");
  c.height = 1;
  c.width = static_cast<std::uint32_t>(points);
  c.fields = gpipm::bag::test::xyzi_float_fields();
  c.point_step = 16;
  c.row_step = c.point_step * c.width;
  c.data.resize(c.row_step);
  for (std::size_t i = 0; i < c.data.size(); ++i) c.data[i] = static_cast<std::uint8_t>(i * 7 + 3);
  c.is_dense = true;
  return c;
}

void expect_cloud(const DecodedValue& v, const sensor_msgs::msg::PointCloud2& c) {
  expect_header(at(v, "header"), c.header);
  EXPECT_EQ(at(v, "width").unsigned_integer, c.width);
  ASSERT_EQ(at(v, "fields").items.size(), c.fields.size());
  for (std::size_t i = 0; i < c.fields.size(); ++i) {
    const DecodedValue& f = at(v, "fields").items[i];
    EXPECT_EQ(text(at(f, "name")), c.fields[i].name);
    EXPECT_EQ(at(f, "offset").unsigned_integer, c.fields[i].offset);
    EXPECT_EQ(at(f, "datatype").unsigned_integer, c.fields[i].datatype);
    EXPECT_EQ(at(f, "count").unsigned_integer, c.fields[i].count);
  }
  EXPECT_EQ(at(v, "point_step").unsigned_integer, c.point_step);
  EXPECT_EQ(at(v, "row_step").unsigned_integer, c.row_step);
  const DecodedValue& data = at(v, "data");
  ASSERT_EQ(data.kind, DecodedValue::Kind::bytes);
  ASSERT_EQ(data.count, c.data.size());
  EXPECT_TRUE(std::equal(c.data.begin(), c.data.end(), data.data));
  EXPECT_EQ(at(v, "is_dense").boolean, c.is_dense);
}

}  // namespace

TEST(CdrDecoderOfGpipmMessages, Image) {
  const MessageSchema schema = schema_of("sensor_msgs::msg::dds_::Image_");
  sensor_msgs::msg::Image m;
  m.header = header(5, "cam0");
  m.height = 2;
  m.width = 3;
  m.encoding = "rgb8";
  m.is_bigendian = 0;
  m.step = 9;
  for (int i = 0; i < 18; ++i) m.data.push_back(static_cast<std::uint8_t>(i * 13));
  {
    std::vector<std::uint8_t> bytes;
    const DecodedValue v = decode_as_gpipm_writes(m, schema, bytes);
    expect_header(at(v, "header"), m.header);
    EXPECT_EQ(at(v, "height").unsigned_integer, 2u);
    EXPECT_EQ(text(at(v, "encoding")), "rgb8");
    EXPECT_EQ(at(v, "step").unsigned_integer, 9u);
    ASSERT_EQ(at(v, "data").count, 18u);
    EXPECT_TRUE(std::equal(m.data.begin(), m.data.end(), at(v, "data").data));
  }
}

TEST(CdrDecoderOfGpipmMessages, PointCloud2) {
  const MessageSchema schema = schema_of("sensor_msgs::msg::dds_::PointCloud2_");
  const sensor_msgs::msg::PointCloud2 m = make_cloud(50);
  {
    std::vector<std::uint8_t> bytes;
    expect_cloud(decode_as_gpipm_writes(m, schema, bytes), m);
  }
}

TEST(CdrDecoderOfGpipmMessages, CameraInfoFixedArrays) {
  const MessageSchema schema = schema_of("sensor_msgs::msg::dds_::CameraInfo_");
  sensor_msgs::msg::CameraInfo m;
  m.header = header(9, "optical");
  m.height = 480;
  m.width = 640;
  m.distortion_model = "plumb_bob";
  m.d = {0.1, -0.2, 0.001, 0.002, 0.0};
  for (int i = 0; i < 9; ++i) m.k[i] = 100.0 + i, m.r[i] = i == 0 || i == 4 || i == 8 ? 1.0 : 0.0;
  for (int i = 0; i < 12; ++i) m.p[i] = -1.5 * i;
  m.binning_x = 2;
  m.binning_y = 3;
  m.roi.x_offset = 10;
  m.roi.width = 20;
  m.roi.do_rectify = true;
  {
    std::vector<std::uint8_t> bytes;
    const DecodedValue v = decode_as_gpipm_writes(m, schema, bytes);
    expect_header(at(v, "header"), m.header);
    EXPECT_EQ(text(at(v, "distortion_model")), "plumb_bob");
    ASSERT_EQ(at(v, "d").count, 5u);
    for (std::size_t i = 0; i < 5; ++i) EXPECT_EQ(at(v, "d").number_as_double(i), m.d[i]);
    ASSERT_EQ(at(v, "k").count, 9u);
    ASSERT_EQ(at(v, "p").count, 12u);
    for (std::size_t i = 0; i < 9; ++i) EXPECT_EQ(at(v, "k").number_as_double(i), m.k[i]);
    for (std::size_t i = 0; i < 9; ++i) EXPECT_EQ(at(v, "r").number_as_double(i), m.r[i]);
    for (std::size_t i = 0; i < 12; ++i) EXPECT_EQ(at(v, "p").number_as_double(i), m.p[i]);
    EXPECT_EQ(at(v, "binning_x").unsigned_integer, 2u);
    EXPECT_EQ(at(v, "binning_y").unsigned_integer, 3u);
    EXPECT_EQ(at(at(v, "roi"), "x_offset").unsigned_integer, 10u);
    EXPECT_EQ(at(at(v, "roi"), "width").unsigned_integer, 20u);
    EXPECT_TRUE(at(at(v, "roi"), "do_rectify").boolean);
  }
}

TEST(CdrDecoderOfGpipmMessages, JointStateSequencesOfStringsAndDoubles) {
  const MessageSchema schema = schema_of("sensor_msgs::msg::dds_::JointState_");
  sensor_msgs::msg::JointState m;
  m.header = header(3, "base");
  m.name = {"shoulder", "elbow", "", "wrist_with_a_long_name"};
  m.position = {0.5, -1.25, 3.0, 1e-9};
  m.velocity = {};
  m.effort = {7.0};
  {
    std::vector<std::uint8_t> bytes;
    const DecodedValue v = decode_as_gpipm_writes(m, schema, bytes);
    expect_header(at(v, "header"), m.header);
    ASSERT_EQ(at(v, "name").items.size(), m.name.size());
    for (std::size_t i = 0; i < m.name.size(); ++i) EXPECT_EQ(text(at(v, "name").items[i]), m.name[i]);
    ASSERT_EQ(at(v, "position").count, 4u);
    for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(at(v, "position").number_as_double(i), m.position[i]);
    EXPECT_EQ(at(v, "velocity").count, 0u);
    ASSERT_EQ(at(v, "effort").count, 1u);
    EXPECT_EQ(at(v, "effort").number_as_double(0), 7.0);
  }
}

TEST(CdrDecoderOfGpipmMessages, TFMessage) {
  const MessageSchema schema = schema_of("tf2_msgs::msg::dds_::TFMessage_");
  tf2_msgs::msg::TFMessage m;
  for (int i = 0; i < 3; ++i) {
    geometry_msgs::msg::TransformStamped t;
    t.header = header(i, "world");
    t.child_frame_id = "link" + std::to_string(i);
    t.transform.translation.x = i + 0.5;
    t.transform.translation.z = -i;
    t.transform.rotation.w = 1.0;
    t.transform.rotation.y = 0.25 * i;
    m.transforms.push_back(t);
  }
  {
    std::vector<std::uint8_t> bytes;
    const DecodedValue v = decode_as_gpipm_writes(m, schema, bytes);
    const DecodedValue& transforms = at(v, "transforms");
    ASSERT_EQ(transforms.items.size(), 3u);
    for (std::size_t i = 0; i < 3; ++i) {
      const DecodedValue& t = transforms.items[i];
      expect_header(at(t, "header"), m.transforms[i].header);
      EXPECT_EQ(text(at(t, "child_frame_id")), m.transforms[i].child_frame_id);
      EXPECT_EQ(at(at(at(t, "transform"), "translation"), "x").real, m.transforms[i].transform.translation.x);
      EXPECT_EQ(at(at(at(t, "transform"), "translation"), "z").real, m.transforms[i].transform.translation.z);
      EXPECT_EQ(at(at(at(t, "transform"), "rotation"), "y").real, m.transforms[i].transform.rotation.y);
      EXPECT_EQ(at(at(at(t, "transform"), "rotation"), "w").real, 1.0);
    }
  }
}

TEST(CdrDecoderOfGpipmMessages, SegmentedObjectsNestedSequencesOfStructs) {
  const MessageSchema schema = schema_of("gpipm_interfaces::msg::dds_::SegmentedObjects_");
  msg::SegmentedObjects m;
  m.header = header(44, "table");
  m.table_plane.a = 0.1;
  m.table_plane.d = -0.75;
  for (int i = 0; i < 4; ++i) {
    geometry_msgs::msg::Point p;
    p.x = i;
    p.y = -i * 0.5;
    m.table_hull.push_back(p);
  }
  for (std::uint32_t i = 0; i < 2; ++i) {
    msg::SegmentedObject o;
    o.id = 100 + i;
    o.indices = {i, i + 10, i + 20};
    o.points = make_cloud(3 + i);
    o.centroid.z = 0.3 * (i + 1);
    o.bbox.size.x = 0.05;
    o.bbox.center.orientation.w = 1.0;
    o.height_above_table = 0.125f * static_cast<float>(i + 1);
    m.objects.push_back(o);
  }
  msg::StageTiming t;
  t.stage = "cluster";
  t.milliseconds = 3.5;
  m.timings.push_back(t);
  {
    std::vector<std::uint8_t> bytes;
    const DecodedValue v = decode_as_gpipm_writes(m, schema, bytes);
    expect_header(at(v, "header"), m.header);
    EXPECT_EQ(at(at(v, "table_plane"), "d").real, -0.75);
    ASSERT_EQ(at(v, "table_hull").items.size(), 4u);
    EXPECT_EQ(at(at(v, "table_hull").items[3], "y").real, -1.5);
    const DecodedValue& objects = at(v, "objects");
    ASSERT_EQ(objects.items.size(), 2u);
    for (std::size_t i = 0; i < 2; ++i) {
      const DecodedValue& o = objects.items[i];
      EXPECT_EQ(at(o, "id").unsigned_integer, m.objects[i].id);
      ASSERT_EQ(at(o, "indices").count, 3u);
      for (std::size_t k = 0; k < 3; ++k) EXPECT_EQ(at(o, "indices").number_as_uint64(k), m.objects[i].indices[k]);
      expect_cloud(at(o, "points"), m.objects[i].points);
      EXPECT_EQ(at(at(o, "centroid"), "z").real, m.objects[i].centroid.z);
      EXPECT_EQ(at(at(o, "bbox"), "size").field("x")->real, 0.05);
      EXPECT_EQ(at(o, "height_above_table").real, static_cast<double>(m.objects[i].height_above_table));
    }
    ASSERT_EQ(at(v, "timings").items.size(), 1u);
    EXPECT_EQ(text(at(at(v, "timings").items[0], "stage")), "cluster");
    EXPECT_EQ(at(at(v, "timings").items[0], "milliseconds").real, 3.5);
  }
}

TEST(CdrDecoderOfGpipmMessages, ParameterValueBooleanAndStringSequences) {
  const MessageSchema schema = schema_of("rcl_interfaces::msg::dds_::ParameterValue_");
  rcl_interfaces::msg::ParameterValue m;
  m.type = 6;
  m.bool_value = true;
  m.integer_value = -1234567890123;
  m.string_value = "s";
  m.byte_array_value = {9, 8};
  m.bool_array_value = {true, false, true};
  m.integer_array_value = {1, -2};
  m.double_array_value = {0.5};
  m.string_array_value = {"a", "bc"};
  {
    std::vector<std::uint8_t> bytes;
    const DecodedValue v = decode_as_gpipm_writes(m, schema, bytes);
    EXPECT_EQ(at(v, "integer_value").signed_integer, m.integer_value);
    ASSERT_EQ(at(v, "bool_array_value").count, 3u);
    EXPECT_EQ(at(v, "bool_array_value").number_as_uint64(1), 0u);
    EXPECT_EQ(at(v, "bool_array_value").number_as_uint64(2), 1u);
    EXPECT_EQ(at(v, "integer_array_value").number_as_int64(1), -2);
    ASSERT_EQ(at(v, "string_array_value").items.size(), 2u);
    EXPECT_EQ(text(at(v, "string_array_value").items[1]), "bc");
  }
}

TEST(CdrDecoderOfGpipmMessages, TruncatedRealPayloadsFailCleanly) {
  const MessageSchema schema = schema_of("tf2_msgs::msg::dds_::TFMessage_");
  tf2_msgs::msg::TFMessage m;
  geometry_msgs::msg::TransformStamped t;
  t.header = header(1, "w");
  t.child_frame_id = "c";
  m.transforms = {t, t};
  {
    const std::vector<std::uint8_t> full = cdr_of(m);
    for (std::size_t n = 0; n < full.size(); ++n)
      EXPECT_THROW(decode_cdr(schema.root("tf2_msgs::msg::dds_::TFMessage_"), full.data(), n), CdrDecodeError)
          << n << " of " << full.size() << " bytes";
  }
}

TEST(CdrDecoderOfGpipmMessages, FiveMegabyteCloudDecodesAsOneByteSpan) {
  const MessageSchema schema = schema_of("sensor_msgs::msg::dds_::PointCloud2_");
  const sensor_msgs::msg::PointCloud2 m = make_cloud(5 * 1024 * 1024 / 16);
  const std::vector<std::uint8_t> bytes = cdr_of(m);
  const auto start = std::chrono::steady_clock::now();
  DecodedValue v;
  for (int i = 0; i < 10; ++i) v = decode_cdr(schema.root("sensor_msgs::msg::dds_::PointCloud2_"), bytes.data(), bytes.size());
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count() / 10;
  const DecodedValue& data = at(v, "data");
  // A view into the payload, not a copy.
  EXPECT_GE(data.data, bytes.data());
  EXPECT_LE(data.data + data.count, bytes.data() + bytes.size());
  EXPECT_EQ(data.count, m.data.size());
  EXPECT_LT(ms, 5.0) << "decoding a 5 MB cloud took " << ms << " ms";
  std::printf("5 MB cloud decoded in %.4f ms\n", ms);
}

#endif  // GPIPM_BAG_HAVE_INTERFACES

// Recorded reals read as integers saturate instead of a cast that is undefined for NaN and huge values (found by
// bench/fuzz cdr_decoder under UBSan).
TEST(CdrDecoder, RealsReadAsIntegersSaturate) {
  const double values[] = {std::nan(""), 1e300, -1e300, -2.5, 7.9};
  DecodedValue block;
  block.kind = DecodedValue::Kind::numbers;
  block.element = PrimitiveKind::float64;
  block.data = reinterpret_cast<const std::uint8_t*>(values);
  block.count = 5;
  EXPECT_EQ(block.number_as_int64(0), 0);
  EXPECT_EQ(block.number_as_int64(1), std::numeric_limits<std::int64_t>::max());
  EXPECT_EQ(block.number_as_int64(2), std::numeric_limits<std::int64_t>::lowest());
  EXPECT_EQ(block.number_as_int64(3), -2);
  EXPECT_EQ(block.number_as_uint64(2), 0u);
  EXPECT_EQ(block.number_as_uint64(4), 7u);
  DecodedValue real;
  real.kind = DecodedValue::Kind::real;
  real.real = std::nan("");
  EXPECT_EQ(real.as_int64(), 0);
}
