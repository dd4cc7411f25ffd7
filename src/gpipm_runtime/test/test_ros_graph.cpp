// The ROS 2 graph message (rmw_dds_common/msg/ParticipantEntitiesInfo) in both layouts, and the choice of layout.
#include <gtest/gtest.h>
#include <stdlib.h>

#include <gpipm/ros_graph.hpp>

using namespace gpipm;

namespace {

ParticipantEntities sample() {
  ParticipantEntities info;
  for (int i = 0; i < 16; ++i) info.participant[static_cast<std::size_t>(i)] = static_cast<uint8_t>(i + 1);
  RosNodeEntities a{"/", "camera_driver", {}, {}};
  Gid r{};
  r[15] = 7;
  a.readers.push_back(r);
  Gid w{};
  w[0] = 9;
  a.writers = {w, r};
  info.nodes.push_back(a);
  info.nodes.push_back(RosNodeEntities{"/perception", "table_segmenter", {}, {}});
  return info;
}

void expect_same(const ParticipantEntities& a, const ParticipantEntities& b) {
  EXPECT_EQ(a.participant, b.participant);
  ASSERT_EQ(a.nodes.size(), b.nodes.size());
  for (std::size_t i = 0; i < a.nodes.size(); ++i) {
    EXPECT_EQ(a.nodes[i].node_namespace, b.nodes[i].node_namespace);
    EXPECT_EQ(a.nodes[i].node_name, b.nodes[i].node_name);
    EXPECT_EQ(a.nodes[i].readers, b.nodes[i].readers);
    EXPECT_EQ(a.nodes[i].writers, b.nodes[i].writers);
  }
}

}  // namespace

TEST(RosGraph, JazzyAndHumbleLayoutsBothReadBack) {
  const ParticipantEntities info = sample();
  const auto jazzy = serialize_participant_entities(info, 16);
  const auto humble = serialize_participant_entities(info, 24);
  // Humble's Gid is 8 bytes longer: once for the participant, once per listed endpoint (3).
  EXPECT_EQ(humble.size(), jazzy.size() + 8 * 4);
  // Jazzy layout: header, then the participant's 16 GUID bytes, then the node count.
  ASSERT_GE(jazzy.size(), 24u);
  EXPECT_EQ(jazzy[1], 0x01);
  EXPECT_EQ(jazzy[4], 1);
  EXPECT_EQ(jazzy[19], 16);
  EXPECT_EQ(jazzy[20], 2);
  for (const auto* bytes : {&jazzy, &humble}) {
    const auto back = parse_participant_entities(bytes->data(), bytes->size());
    ASSERT_TRUE(back.has_value());
    expect_same(info, *back);
  }
  EXPECT_FALSE(parse_participant_entities(jazzy.data(), jazzy.size() - 9).has_value());
}

TEST(RosGraph, LayoutFollowsTheRosDistro) {
  ::unsetenv("GPIPM_ROS_DISTRO");
  ::unsetenv("ROS_DISTRO");
  EXPECT_EQ(ros_gid_size(), 16u);
  ::setenv("ROS_DISTRO", "humble", 1);
  EXPECT_EQ(ros_gid_size(), 24u);
  ::setenv("ROS_DISTRO", "jazzy", 1);
  EXPECT_EQ(ros_gid_size(), 16u);
  ::setenv("GPIPM_ROS_DISTRO", "humble", 1);  // wins over ROS_DISTRO
  EXPECT_EQ(ros_gid_size(), 24u);
  ::unsetenv("GPIPM_ROS_DISTRO");
  ::unsetenv("ROS_DISTRO");
}
