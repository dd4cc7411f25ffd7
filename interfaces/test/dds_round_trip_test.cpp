// Real DDS in one process: write through to_c, take, from_c, and compare.

#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <thread>

#include "dds/dds.h"
#include "gpipm_interfaces/type_support.hpp"
#include "test_messages.hpp"

namespace gpipm_interfaces {
namespace {

// Deletes a DDS entity (and its children) when the test scope ends.
class EntityGuard {
 public:
  explicit EntityGuard(dds_entity_t entity) : entity_(entity) {}
  EntityGuard(const EntityGuard&) = delete;
  EntityGuard& operator=(const EntityGuard&) = delete;
  ~EntityGuard() {
    if (entity_ > 0) {
      dds_delete(entity_);
    }
  }
  dds_entity_t get() const { return entity_; }

 private:
  dds_entity_t entity_;
};

// The domain from GPIPM_DOMAIN_ID; 0 (everyone's default) is refused so tests stay isolated.
dds_domainid_t test_domain() {
  const char* text = std::getenv("GPIPM_DOMAIN_ID");
  if (text == nullptr || *text == '\0') {
    throw std::runtime_error("GPIPM_DOMAIN_ID is not set (ctest sets it; run the binary with GPIPM_DOMAIN_ID=201)");
  }
  char* end = nullptr;
  const long value = std::strtol(text, &end, 10);
  if (*end != '\0' || value <= 0 || value > 232) {
    throw std::runtime_error(std::string("GPIPM_DOMAIN_ID must be an integer in 1..232, got '") + text + "'");
  }
  return static_cast<dds_domainid_t>(value);
}

template <class T>
void dds_round_trip(const T& msg, T& received, std::string& yaml) {
  using Traits = gpipm::MessageTraits<T>;
  EntityGuard participant(dds_create_participant(test_domain(), nullptr, nullptr));
  ASSERT_GT(participant.get(), 0) << dds_strretcode(participant.get());

  // Unique per process and type, so concurrent runs in the same domain cannot mix.
  std::string topic_name = std::string("gpipm_interfaces_test_") + std::to_string(getpid()) + "_" +
                           Traits::type_name;
  for (char& c : topic_name) {
    c = c == ':' ? '_' : c;
  }
  const dds_entity_t topic = dds_create_topic(participant.get(), Traits::descriptor(), topic_name.c_str(),
                                              nullptr, nullptr);
  ASSERT_GT(topic, 0) << dds_strretcode(topic);

  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_SECS(5));
  dds_qset_durability(qos, DDS_DURABILITY_TRANSIENT_LOCAL);
  dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 1);
  const dds_entity_t reader = dds_create_reader(participant.get(), topic, qos, nullptr);
  const dds_entity_t writer = dds_create_writer(participant.get(), topic, qos, nullptr);
  dds_delete_qos(qos);
  ASSERT_GT(reader, 0) << dds_strretcode(reader);
  ASSERT_GT(writer, 0) << dds_strretcode(writer);

  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  dds_publication_matched_status_t matched{};
  while (true) {
    ASSERT_EQ(dds_get_publication_matched_status(writer, &matched), DDS_RETCODE_OK);
    if (matched.current_count > 0) {
      break;
    }
    ASSERT_LT(std::chrono::steady_clock::now(), deadline) << "reader never matched the writer";
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }

  {
    gpipm::CArena arena;
    typename Traits::CType sample{};
    Traits::to_c(msg, sample, arena);
    const dds_return_t written = dds_write(writer, &sample);
    ASSERT_EQ(written, DDS_RETCODE_OK) << dds_strretcode(written);
  }  // dds_write copied: the borrowed sample may go now

  const dds_entity_t waitset = dds_create_waitset(participant.get());
  const dds_entity_t condition = dds_create_readcondition(reader, DDS_ANY_STATE);
  ASSERT_EQ(dds_waitset_attach(waitset, condition, 0), DDS_RETCODE_OK);
  const dds_return_t triggered = dds_waitset_wait(waitset, nullptr, 0, DDS_SECS(10));
  ASSERT_GT(triggered, 0) << "no sample within 10 s";

  void* samples[1] = {nullptr};
  dds_sample_info_t infos[1];
  const dds_return_t taken = dds_take(reader, samples, infos, 1, 1);
  ASSERT_EQ(taken, 1) << dds_strretcode(taken);
  ASSERT_TRUE(infos[0].valid_data);
  Traits::from_c(*static_cast<const typename Traits::CType*>(samples[0]), received);
  const TypeSupport* support = find_type(Traits::type_name);
  ASSERT_NE(support, nullptr);
  yaml = support->c_sample_to_yaml(samples[0], YamlOptions{});
  dds_return_loan(reader, samples, taken);
}

TEST(DdsRoundTrip, PointCloud2WithFiveMegabytes) {
  const msg::PointCloud2 cloud = test::make_cloud(5 * 1024 * 1024);
  msg::PointCloud2 received;
  std::string yaml;
  dds_round_trip(cloud, received, yaml);
  EXPECT_TRUE(received == cloud);
  EXPECT_NE(yaml.find("frame_id: camera_depth_optical_frame\n"), std::string::npos) << yaml.substr(0, 400);
  EXPECT_NE(yaml.find("more)]"), std::string::npos);
}

TEST(DdsRoundTrip, TfMessage) {
  const msg::TFMessage tf = test::make_tf_message();
  msg::TFMessage received;
  std::string yaml;
  dds_round_trip(tf, received, yaml);
  EXPECT_EQ(received, tf);
  EXPECT_NE(yaml.find("child_frame_id: link2"), std::string::npos) << yaml;
}

TEST(DdsRoundTrip, LoadNodeRequest) {
  const msg::LoadNodeRequest request = test::make_load_node_request();
  msg::LoadNodeRequest received;
  std::string yaml;
  dds_round_trip(request, received, yaml);
  EXPECT_EQ(received, request);
  EXPECT_NE(yaml.find("plugin_name: \"gpipm_perception::TableSegmenter\""), std::string::npos) << yaml;
}

TEST(DdsRoundTrip, CameraInfo) {
  const msg::CameraInfo info = test::make_camera_info();
  msg::CameraInfo received;
  std::string yaml;
  dds_round_trip(info, received, yaml);
  EXPECT_EQ(received, info);
}

}  // namespace
}  // namespace gpipm_interfaces
