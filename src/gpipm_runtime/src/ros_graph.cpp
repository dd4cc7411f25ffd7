#include "gpipm/ros_graph.hpp"

#include <dds/ddsi/ddsi_serdata.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include <gpipm_interfaces/cdr_reader.hpp>
#include <gpipm_interfaces/cdr_writer.hpp>

#include "gpipm/dds_error.hpp"
#include "gpipm/raw_cdr_type.hpp"

namespace gpipm {
namespace {

constexpr const char* kTopic = "ros_discovery_info";
constexpr const char* kType = "rmw_dds_common::msg::dds_::ParticipantEntitiesInfo_";

Gid gid_of(dds_entity_t entity) {
  dds_guid_t guid{};
  Gid g{};
  if (dds_get_guid(entity, &guid) == DDS_RETCODE_OK) std::memcpy(g.data(), guid.v, g.size());
  return g;
}

// The same statements measure (CdrSizer) and write (CdrWriter).
template <class Out>
void write_entities(Out& out, const ParticipantEntities& info, std::size_t gid_size) {
  const auto gid = [&](const Gid& g) {
    for (std::size_t i = 0; i < gid_size; ++i) out.primitive(i < g.size() ? g[i] : uint8_t{0}, "gid");
  };
  gid(info.participant);
  out.sequence_length(info.nodes.size(), "node_entities_info_seq");
  for (const RosNodeEntities& n : info.nodes) {
    out.string(n.node_namespace, "node_namespace");
    out.string(n.node_name, "node_name");
    out.sequence_length(n.readers.size(), "reader_gid_seq");
    for (const Gid& g : n.readers) gid(g);
    out.sequence_length(n.writers.size(), "writer_gid_seq");
    for (const Gid& g : n.writers) gid(g);
  }
}

std::optional<ParticipantEntities> parse_with(const uint8_t* data, std::size_t size, std::size_t gid_size) {
  try {
    gpipm_interfaces::CdrReader in(data, size, kType);
    ParticipantEntities info;
    const auto gid = [&](Gid& g) {
      for (std::size_t i = 0; i < gid_size; ++i) {
        uint8_t b = 0;
        in.primitive(b, "gid");
        if (i < g.size()) g[i] = b;
      }
    };
    gid(info.participant);
    const uint32_t nodes = in.struct_sequence_length("node_entities_info_seq");
    for (uint32_t k = 0; k < nodes; ++k) {
      RosNodeEntities n;
      in.string(n.node_namespace, "node_namespace");
      in.string(n.node_name, "node_name");
      for (auto* list : {&n.readers, &n.writers}) {
        const uint32_t count = in.struct_sequence_length("gid_seq");
        list->resize(count);
        for (Gid& g : *list) gid(g);
      }
      info.nodes.push_back(std::move(n));
    }
    if (in.remaining() > 3) return std::nullopt;  // more than the end padding: not this layout
    return info;
  } catch (const gpipm_interfaces::CdrError&) {
    return std::nullopt;
  }
}

}  // namespace

std::size_t ros_gid_size() {
  const char* distro = std::getenv("GPIPM_ROS_DISTRO");
  if (distro == nullptr || *distro == '\0') distro = std::getenv("ROS_DISTRO");
  if (distro == nullptr) return 16;
  const std::string d = distro;
  return d == "humble" || d == "galactic" || d == "foxy" || d == "eloquent" || d == "dashing" ? 24 : 16;
}

std::vector<uint8_t> serialize_participant_entities(const ParticipantEntities& info, std::size_t gid_size) {
  gpipm_interfaces::CdrSizer sizer;
  write_entities(sizer, info, gid_size);
  std::vector<uint8_t> bytes(4 + sizer.size());
  const uint16_t probe = 1;
  uint8_t first = 0;
  std::memcpy(&first, &probe, 1);
  bytes[1] = first;  // XCDR1 in this machine's byte order: 0x0001 little endian, 0x0000 big
  gpipm_interfaces::CdrWriter writer(bytes.data() + 4, sizer.size());
  write_entities(writer, info, gid_size);
  return bytes;
}

std::optional<ParticipantEntities> parse_participant_entities(const uint8_t* data, std::size_t size) {
  if (auto info = parse_with(data, size, 16)) return info;
  return parse_with(data, size, 24);
}

RosGraph::RosGraph(dds_entity_t participant) : participant_(participant), participant_gid_(gid_of(participant)) {
  ddsi_sertype* st = make_raw_cdr_sertype(kType);
  const dds_entity_t topic = dds_create_topic_sertype(participant, kTopic, &st, nullptr, nullptr, nullptr);
  if (topic < 0) {
    std::fprintf(stderr, "[gpipm] not announcing the ROS 2 graph (%s: %s)\n", kTopic, dds_strretcode(topic));
    return;
  }
  topic_ = DdsEntity(topic);
  sertype_ = st;
  std::unique_ptr<dds_qos_t, decltype(&dds_delete_qos)> qos(dds_create_qos(), &dds_delete_qos);
  dds_qset_reliability(qos.get(), DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  dds_qset_durability(qos.get(), DDS_DURABILITY_TRANSIENT_LOCAL);
  dds_qset_history(qos.get(), DDS_HISTORY_KEEP_LAST, 1);
  const dds_entity_t writer = dds_create_writer(participant, topic, qos.get(), nullptr);
  if (writer < 0) {
    std::fprintf(stderr, "[gpipm] not announcing the ROS 2 graph (writer of %s: %s)\n", kTopic, dds_strretcode(writer));
    return;
  }
  writer_ = DdsEntity(writer);
}

uint64_t RosGraph::add_node(const std::string& node_namespace, const std::string& node_name) {
  std::lock_guard<std::mutex> lock(mutex_);
  const uint64_t id = next_node_++;
  nodes_[id] = RosNodeEntities{node_namespace, node_name, {}, {}};
  publish_locked();
  return id;
}

void RosGraph::remove_node(uint64_t node) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (nodes_.erase(node)) publish_locked();
}

void RosGraph::add_endpoint(uint64_t node, dds_entity_t entity, bool is_reader) {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = nodes_.find(node);
  if (it == nodes_.end()) return;
  (is_reader ? it->second.readers : it->second.writers).push_back(gid_of(entity));
  publish_locked();
}

void RosGraph::publish_locked() {
  if (!writer_) return;
  ParticipantEntities info;
  info.participant = participant_gid_;
  for (const auto& [id, n] : nodes_) info.nodes.push_back(n);
  const std::vector<uint8_t> bytes = serialize_participant_entities(info, ros_gid_size());
  ddsi_serdata* sample = make_raw_cdr_serdata(sertype_, bytes.data(), bytes.size());
  const dds_return_t rc = dds_writecdr(writer_.get(), sample);
  if (rc < 0) std::fprintf(stderr, "[gpipm] announcing the ROS 2 graph failed: %s\n", dds_strretcode(rc));
}

}  // namespace gpipm
