// The CDR reader against Cyclone's own serializer: samples written by a real DDS writer in plain CDR and in
// XCDR2, taken as serialized bytes (dds_takecdr) and read with from_cdr, must equal what was written; bad
// buffers must be refused with the type and member named.

#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <string>
#include <thread>
#include <vector>

#include "dds/dds.h"
#include "dds/ddsi/ddsi_serdata.h"
#include "gpipm_interfaces/cdr_reader.hpp"
#include "gpipm_interfaces/msg/parameter_value.hpp"
#include "gpipm_interfaces/msg/scene_state.hpp"
#include "test_messages.hpp"

namespace gpipm_interfaces {
namespace {

dds_domainid_t test_domain() {
  const char* text = std::getenv("GPIPM_DOMAIN_ID");
  return text != nullptr && *text != '\0' ? static_cast<dds_domainid_t>(std::atoi(text)) : 201;
}

// The bytes of `msg` as a Cyclone writer with data representation `representation` puts them on the wire.
template <class T>
std::vector<unsigned char> serialized_by_cyclone(const T& msg, dds_data_representation_id_t representation) {
  using Traits = gpipm::MessageTraits<T>;
  const dds_entity_t participant = dds_create_participant(test_domain(), nullptr, nullptr);
  EXPECT_GT(participant, 0) << dds_strretcode(participant);
  std::string topic_name = "cdr_reader_test_" + std::to_string(getpid()) + "_" + std::to_string(representation) +
                           "_" + Traits::type_name;
  for (char& c : topic_name) c = c == ':' ? '_' : c;
  const dds_entity_t topic = dds_create_topic(participant, Traits::descriptor(), topic_name.c_str(), nullptr, nullptr);
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_SECS(5));
  dds_qset_history(qos, DDS_HISTORY_KEEP_ALL, 0);
  dds_qset_data_representation(qos, 1, &representation);
  const dds_entity_t writer = dds_create_writer(participant, topic, qos, nullptr);
  const dds_entity_t reader = dds_create_reader(participant, topic, qos, nullptr);
  dds_delete_qos(qos);
  EXPECT_GT(writer, 0) << dds_strretcode(writer);
  EXPECT_GT(reader, 0) << dds_strretcode(reader);

  std::vector<unsigned char> bytes;
  {
    gpipm::CArena arena;
    typename Traits::CType sample{};
    Traits::to_c(msg, sample, arena);
    EXPECT_EQ(dds_write(writer, &sample), DDS_RETCODE_OK);
  }
  ddsi_serdata* serdata = nullptr;
  dds_sample_info_t info;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (dds_takecdr(reader, &serdata, 1, &info, DDS_ANY_STATE) != 1) {
    if (std::chrono::steady_clock::now() > deadline) {
      ADD_FAILURE() << "no sample within 10 s";
      dds_delete(participant);
      return bytes;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  bytes.resize(ddsi_serdata_size(serdata));
  ddsi_serdata_to_ser(serdata, 0, bytes.size(), bytes.data());
  ddsi_serdata_unref(serdata);
  dds_delete(participant);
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

msg::ParameterValue make_parameter_value() {
  msg::ParameterValue v;
  v.type = msg::ParameterValue::STRING_ARRAY;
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

class CdrReaderRepresentation : public ::testing::TestWithParam<dds_data_representation_id_t> {};

TEST_P(CdrReaderRepresentation, ReadsWhatCycloneWrote) {
  const auto representation = GetParam();
  {
    const msg::ParameterValue v = make_parameter_value();
    const auto bytes = serialized_by_cyclone(v, representation);
    ASSERT_GE(bytes.size(), 4u);
    EXPECT_EQ(CdrReader(bytes.data(), bytes.size(), "ParameterValue").xcdr2(),
              representation == DDS_DATA_REPRESENTATION_XCDR2);
    EXPECT_EQ(read_back<msg::ParameterValue>(bytes), v);
  }
  {
    const msg::SceneState s = make_scene_state();
    EXPECT_EQ(read_back<msg::SceneState>(serialized_by_cyclone(s, representation)), s);
  }
  {
    const msg::TFMessage tf = test::make_tf_message();
    EXPECT_EQ(read_back<msg::TFMessage>(serialized_by_cyclone(tf, representation)), tf);
  }
  {
    const msg::CameraInfo info = test::make_camera_info();
    EXPECT_EQ(read_back<msg::CameraInfo>(serialized_by_cyclone(info, representation)), info);
  }
  {
    const msg::PointCloud2 cloud = test::make_cloud(640 * 480 * 16);
    EXPECT_TRUE(read_back<msg::PointCloud2>(serialized_by_cyclone(cloud, representation)) == cloud);
  }
}

INSTANTIATE_TEST_SUITE_P(Representations, CdrReaderRepresentation,
                         ::testing::Values(DDS_DATA_REPRESENTATION_XCDR1, DDS_DATA_REPRESENTATION_XCDR2),
                         [](const auto& info) { return info.param == DDS_DATA_REPRESENTATION_XCDR1 ? "Xcdr1" : "Xcdr2"; });

std::string error_of(const std::vector<unsigned char>& bytes) {
  try {
    read_back<msg::ParameterValue>(bytes);
  } catch (const CdrError& e) {
    return e.what();
  }
  return "";
}

TEST(CdrReader, TruncatedSampleNamesTypeAndMember) {
  auto bytes = serialized_by_cyclone(make_parameter_value(), DDS_DATA_REPRESENTATION_XCDR1);
  bool saw_member = false;
  // Every strict prefix must be refused, never read past the end.
  for (std::size_t n = 0; n + 1 < bytes.size(); ++n) {
    const std::vector<unsigned char> prefix(bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(n));
    const std::string error = error_of(prefix);
    ASSERT_FALSE(error.empty()) << "prefix of " << n << " bytes was accepted";
    EXPECT_NE(error.find("gpipm_interfaces::msg::ParameterValue"), std::string::npos) << error;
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
