#pragma once
// The ROS 2 graph as rmw_cyclonedds keeps it. DDS knows participants, readers and writers; ROS 2 adds which nodes
// a participant holds and which readers and writers each node owns, published by every participant on the DDS
// topic "ros_discovery_info" (type rmw_dds_common/msg/ParticipantEntitiesInfo; reliable, transient local, keep
// last 1; the whole state again after every change). With it `ros2 node list`, `ros2 topic info -v` and
// `ros2 component load` see gpipm's nodes, and `gpipm node list` sees ROS 2's.
//
// The message's Gid is 24 bytes in Humble (a GUID and 8 zero bytes) and 16 from Iron on; what we write follows
// GPIPM_ROS_DISTRO, else ROS_DISTRO (humble or older: 24), else 16 (Jazzy). Both are read.
#include <dds/dds.h>

#include <array>
#include <cstdint>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "gpipm/dds_entity.hpp"

namespace gpipm {

using Gid = std::array<uint8_t, 16>;  // a DDS GUID

struct RosNodeEntities {
  std::string node_namespace, node_name;
  std::vector<Gid> readers, writers;
};

struct ParticipantEntities {
  Gid participant{};
  std::vector<RosNodeEntities> nodes;
};

// Bytes of a Gid on the wire for this process: 24 or 16 (see above).
std::size_t ros_gid_size();

// The CDR sample (encapsulation header first) of rmw_dds_common/msg/ParticipantEntitiesInfo with `gid_size`-byte
// Gids.
std::vector<uint8_t> serialize_participant_entities(const ParticipantEntities& info, std::size_t gid_size);
// Reads a sample of either layout; nullopt when it is neither.
std::optional<ParticipantEntities> parse_participant_entities(const uint8_t* data, std::size_t size);

// This participant's part of the graph: nodes and their endpoints, republished on every change.
class RosGraph {
 public:
  // Creates the writer; when that fails (DDS Security permissions without the topic) the graph is not announced,
  // which is said once on stderr, and everything else works.
  explicit RosGraph(dds_entity_t participant);
  RosGraph(const RosGraph&) = delete;
  RosGraph& operator=(const RosGraph&) = delete;

  uint64_t add_node(const std::string& node_namespace, const std::string& node_name);
  void remove_node(uint64_t node);
  // `entity` is a reader (`is_reader`) or a writer of the node.
  void add_endpoint(uint64_t node, dds_entity_t entity, bool is_reader);

 private:
  void publish_locked();

  dds_entity_t participant_;
  DdsEntity topic_, writer_;
  const struct ddsi_sertype* sertype_ = nullptr;
  std::mutex mutex_;
  uint64_t next_node_ = 1;
  std::map<uint64_t, RosNodeEntities> nodes_;
  Gid participant_gid_{};
};

// A node's entry in the graph, for as long as the node lives (also when its constructor throws after this).
class RosGraphNode {
 public:
  RosGraphNode(RosGraph& graph, const std::string& node_namespace, const std::string& node_name)
      : graph_(graph), id_(graph.add_node(node_namespace, node_name)) {}
  ~RosGraphNode() { graph_.remove_node(id_); }
  RosGraphNode(const RosGraphNode&) = delete;
  RosGraphNode& operator=(const RosGraphNode&) = delete;
  void add_reader(dds_entity_t reader) { graph_.add_endpoint(id_, reader, true); }
  void add_writer(dds_entity_t writer) { graph_.add_endpoint(id_, writer, false); }

 private:
  RosGraph& graph_;
  uint64_t id_;
};

}  // namespace gpipm
