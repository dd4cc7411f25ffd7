// A stand-in for a ROS 2 process on rmw_cyclonedds, to test gpipm against without ROS 2 installed: nothing of
// gpipm is used. Its types come from IDL in rmw's DDS names (idl/), compiled by idlc's C generator without type
// information (-t), so its endpoints announce none, as rmw_cyclonedds's do, and Cyclone's own serializer writes
// and reads the samples. Its participant carries "enclave=/;" and announces its node on ros_discovery_info.
//
//   ros2_peer echo IN OUT SECONDS       republish what arrives on IN/<Type> on OUT/<Type>, for every standard type
//   ros2_peer call-list CONTAINER       composition_interfaces ListNodes; prints "node ID NAME" per component
//   ros2_peer call-load CONTAINER PKG PLUGIN NAME [FROM:=TO ...]   LoadNode; prints "loaded ID NAME" or "failed: ..."
//   ros2_peer serve-params SECONDS      rcl_interfaces GetParameters of node /ros2_peer ("rate" is 0.25)
//   ros2_peer nodes SECONDS             the nodes other participants announce, one "node /ns/name" per line
// Prints "ready" once its endpoints exist. Domain: GPIPM_DOMAIN_ID, else ROS_DOMAIN_ID, else 0.
#include <dds/dds.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "geometry_msgs.h"
#include "misc_msgs.h"
#include "sensor_msgs.h"
#include "services.h"
#include "std_msgs.h"

namespace {

using Clock = std::chrono::steady_clock;

dds_entity_t g_participant = 0;
std::vector<dds_entity_t> g_readers, g_writers;  // this node's endpoints, announced on ros_discovery_info

[[noreturn]] void die(const std::string& what, dds_return_t rc) {
  std::fprintf(stderr, "ros2_peer: %s: %s\n", what.c_str(), dds_strretcode(rc));
  std::exit(2);
}

dds_entity_t check(dds_entity_t e, const std::string& what) {
  if (e < 0) die(what, e);
  return e;
}

dds_domainid_t domain() {
  for (const char* v : {"GPIPM_DOMAIN_ID", "ROS_DOMAIN_ID"})
    if (const char* s = std::getenv(v); s && *s) return static_cast<dds_domainid_t>(std::atoi(s));
  return 0;
}

dds_qos_t* reliable_qos(int depth) {
  dds_qos_t* q = dds_create_qos();
  dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  dds_qset_history(q, DDS_HISTORY_KEEP_LAST, depth);
  return q;
}

dds_entity_t reader_of(const dds_topic_descriptor_t* desc, const std::string& topic, dds_qos_t* qos) {
  const dds_entity_t t = check(dds_create_topic(g_participant, desc, topic.c_str(), nullptr, nullptr), topic);
  const dds_entity_t r = check(dds_create_reader(g_participant, t, qos, nullptr), "reader " + topic);
  g_readers.push_back(r);
  return r;
}

dds_entity_t writer_of(const dds_topic_descriptor_t* desc, const std::string& topic, dds_qos_t* qos) {
  const dds_entity_t t = check(dds_create_topic(g_participant, desc, topic.c_str(), nullptr, nullptr), topic);
  const dds_entity_t w = check(dds_create_writer(g_participant, t, qos, nullptr), "writer " + topic);
  g_writers.push_back(w);
  return w;
}

void copy_gid(dds_entity_t e, rmw_dds_common_msg_dds__Gid_& gid) {
  dds_guid_t guid{};
  if (dds_get_guid(e, &guid) == DDS_RETCODE_OK) std::memcpy(gid.data_, guid.v, 16);
}

// Node /ros2_peer with its endpoints, as rmw_cyclonedds announces a node.
void announce_node(dds_entity_t graph_writer) {
  rmw_dds_common_msg_dds__NodeEntitiesInfo_ node{};
  std::snprintf(node.node_namespace_, sizeof node.node_namespace_, "/");
  std::snprintf(node.node_name_, sizeof node.node_name_, "ros2_peer");
  std::vector<rmw_dds_common_msg_dds__Gid_> readers(g_readers.size()), writers(g_writers.size());
  for (std::size_t i = 0; i < g_readers.size(); ++i) copy_gid(g_readers[i], readers[i]);
  for (std::size_t i = 0; i < g_writers.size(); ++i) copy_gid(g_writers[i], writers[i]);
  node.reader_gid_seq_._buffer = readers.data();
  node.reader_gid_seq_._length = node.reader_gid_seq_._maximum = static_cast<uint32_t>(readers.size());
  node.writer_gid_seq_._buffer = writers.data();
  node.writer_gid_seq_._length = node.writer_gid_seq_._maximum = static_cast<uint32_t>(writers.size());
  rmw_dds_common_msg_dds__ParticipantEntitiesInfo_ info{};
  copy_gid(g_participant, info.gid_);
  info.node_entities_info_seq_._buffer = &node;
  info.node_entities_info_seq_._length = info.node_entities_info_seq_._maximum = 1;
  if (const dds_return_t rc = dds_write(graph_writer, &info); rc < 0) die("announcing the node", rc);
}

dds_entity_t graph_writer() {
  dds_qos_t* q = reliable_qos(1);
  dds_qset_durability(q, DDS_DURABILITY_TRANSIENT_LOCAL);
  const dds_entity_t t = check(dds_create_topic(g_participant, &rmw_dds_common_msg_dds__ParticipantEntitiesInfo__desc,
                                                "ros_discovery_info", nullptr, nullptr),
                               "ros_discovery_info");
  const dds_entity_t w = check(dds_create_writer(g_participant, t, q, nullptr), "ros_discovery_info writer");
  dds_delete_qos(q);
  return w;
}

void ready(dds_entity_t graph) {
  announce_node(graph);
  std::printf("ready\n");
  std::fflush(stdout);
}

struct EchoType {
  const char* name;
  const dds_topic_descriptor_t* desc;
};

const EchoType kEchoTypes[] = {
    {"Time", &builtin_interfaces_msg_dds__Time__desc},
    {"Duration", &builtin_interfaces_msg_dds__Duration__desc},
    {"Header", &std_msgs_msg_dds__Header__desc},
    {"String", &std_msgs_msg_dds__String__desc},
    {"PointField", &sensor_msgs_msg_dds__PointField__desc},
    {"PointCloud2", &sensor_msgs_msg_dds__PointCloud2__desc},
    {"Image", &sensor_msgs_msg_dds__Image__desc},
    {"RegionOfInterest", &sensor_msgs_msg_dds__RegionOfInterest__desc},
    {"CameraInfo", &sensor_msgs_msg_dds__CameraInfo__desc},
    {"JointState", &sensor_msgs_msg_dds__JointState__desc},
    {"Vector3", &geometry_msgs_msg_dds__Vector3__desc},
    {"Point", &geometry_msgs_msg_dds__Point__desc},
    {"Quaternion", &geometry_msgs_msg_dds__Quaternion__desc},
    {"Pose", &geometry_msgs_msg_dds__Pose__desc},
    {"Transform", &geometry_msgs_msg_dds__Transform__desc},
    {"TransformStamped", &geometry_msgs_msg_dds__TransformStamped__desc},
    {"TFMessage", &tf2_msgs_msg_dds__TFMessage__desc},
    {"Clock", &rosgraph_msgs_msg_dds__Clock__desc},
    {"Log", &rcl_interfaces_msg_dds__Log__desc},
};

int echo(const std::string& in, const std::string& out, double seconds) {
  const dds_entity_t graph = graph_writer();
  dds_qos_t* q = reliable_qos(10);
  std::vector<std::pair<dds_entity_t, dds_entity_t>> pairs;
  for (const EchoType& t : kEchoTypes)
    pairs.emplace_back(reader_of(t.desc, "rt" + in + "/" + t.name, q), writer_of(t.desc, "rt" + out + "/" + t.name, q));
  dds_delete_qos(q);
  ready(graph);
  long echoed = 0;
  const auto end = Clock::now() + std::chrono::duration<double>(seconds);
  while (Clock::now() < end) {
    bool any = false;
    for (auto [r, w] : pairs) {
      void* samples[4] = {nullptr};
      dds_sample_info_t infos[4];
      const dds_return_t n = dds_take(r, samples, infos, 4, 4);
      for (dds_return_t i = 0; i < n; ++i)
        if (infos[i].valid_data && dds_write(w, samples[i]) == DDS_RETCODE_OK) ++echoed;
      if (n > 0) {
        any = true;
        dds_return_loan(r, samples, n);
      }
    }
    if (!any) std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  std::printf("echoed %ld\n", echoed);
  return 0;
}

// A client as rmw_cyclonedds's: the request writer's instance handle names it, replies carrying another are not
// ours. Waits for both endpoints to match, as a reply written before that is lost.
template <class Req, class Rep>
bool call(const std::string& service, const dds_topic_descriptor_t* req_desc, const dds_topic_descriptor_t* rep_desc,
          Req& request, const std::function<void(Rep&)>& on_reply) {
  dds_qos_t* q = reliable_qos(10);
  const dds_entity_t w = writer_of(req_desc, "rq" + service + "Request", q);
  const dds_entity_t r = reader_of(rep_desc, "rr" + service + "Reply", q);
  dds_delete_qos(q);
  const auto end = Clock::now() + std::chrono::seconds(20);
  for (;;) {
    dds_publication_matched_status_t pm{};
    dds_subscription_matched_status_t sm{};
    dds_get_publication_matched_status(w, &pm);
    dds_get_subscription_matched_status(r, &sm);
    if (pm.current_count > 0 && sm.current_count > 0) break;
    if (Clock::now() > end) {
      std::printf("failed: service %s not found\n", service.c_str());
      return false;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  dds_instance_handle_t self = 0;
  dds_get_instance_handle(w, &self);
  request.rmw_writer_id_ = self;
  request.rmw_sequence_number_ = 1;
  if (const dds_return_t rc = dds_write(w, &request); rc < 0) die("sending the request", rc);
  while (Clock::now() < end) {
    void* samples[1] = {nullptr};
    dds_sample_info_t info;
    if (dds_take(r, samples, &info, 1, 1) == 1) {
      auto* rep = static_cast<Rep*>(samples[0]);
      const bool mine = info.valid_data && rep->rmw_writer_id_ == self && rep->rmw_sequence_number_ == 1;
      if (mine) on_reply(*rep);
      dds_return_loan(r, samples, 1);
      if (mine) return true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  std::printf("failed: no reply from %s\n", service.c_str());
  return false;
}

int call_list(const std::string& container) {
  composition_interfaces_srv_dds__ListNodes_Request_ rq{};
  using Rep = composition_interfaces_srv_dds__ListNodes_Response_;
  const bool ok = call<decltype(rq), Rep>(
      container + "/_container/list_nodes", &composition_interfaces_srv_dds__ListNodes_Request__desc,
      &composition_interfaces_srv_dds__ListNodes_Response__desc, rq, [](Rep& r) {
        for (uint32_t i = 0; i < r.full_node_names_._length && i < r.unique_ids_._length; ++i)
          std::printf("node %llu %s\n", static_cast<unsigned long long>(r.unique_ids_._buffer[i]),
                      r.full_node_names_._buffer[i]);
      });
  return ok ? 0 : 1;
}

int call_load(const std::string& container, std::vector<std::string> args) {
  composition_interfaces_srv_dds__LoadNode_Request_ rq{};
  rq.package_name_ = args[0].data();
  rq.plugin_name_ = args[1].data();
  rq.node_name_ = args[2].data();
  rq.node_namespace_ = const_cast<char*>("");
  std::vector<char*> remaps;
  for (std::size_t i = 3; i < args.size(); ++i) remaps.push_back(args[i].data());
  rq.remap_rules_._buffer = remaps.data();
  rq.remap_rules_._length = rq.remap_rules_._maximum = static_cast<uint32_t>(remaps.size());
  // What `ros2 component load -e use_intra_process_comms:=true` sends.
  rcl_interfaces_msg_dds__Parameter_ intra{};
  intra.name_ = const_cast<char*>("use_intra_process_comms");
  intra.value_.type_ = 1;  // PARAMETER_BOOL
  intra.value_.bool_value_ = true;
  rq.extra_arguments_._buffer = &intra;
  rq.extra_arguments_._length = rq.extra_arguments_._maximum = 1;
  using Rep = composition_interfaces_srv_dds__LoadNode_Response_;
  bool success = false;
  const bool ok = call<decltype(rq), Rep>(
      container + "/_container/load_node", &composition_interfaces_srv_dds__LoadNode_Request__desc,
      &composition_interfaces_srv_dds__LoadNode_Response__desc, rq, [&](Rep& r) {
        success = r.success_;
        if (r.success_) std::printf("loaded %llu %s\n", static_cast<unsigned long long>(r.unique_id_), r.full_node_name_);
        else std::printf("failed: %s\n", r.error_message_);
      });
  return ok && success ? 0 : 1;
}

// A service as rmw_cyclonedds's: the reply repeats the request's id.
int serve_params(double seconds) {
  const dds_entity_t graph = graph_writer();
  dds_qos_t* q = reliable_qos(10);
  const dds_entity_t r = reader_of(&rcl_interfaces_srv_dds__GetParameters_Request__desc,
                                   "rq/ros2_peer/get_parametersRequest", q);
  const dds_entity_t w = writer_of(&rcl_interfaces_srv_dds__GetParameters_Response__desc,
                                   "rr/ros2_peer/get_parametersReply", q);
  dds_delete_qos(q);
  ready(graph);
  long answered = 0;
  const auto end = Clock::now() + std::chrono::duration<double>(seconds);
  while (Clock::now() < end) {
    void* samples[1] = {nullptr};
    dds_sample_info_t info;
    if (dds_take(r, samples, &info, 1, 1) == 1) {
      const auto* rq = static_cast<const rcl_interfaces_srv_dds__GetParameters_Request_*>(samples[0]);
      if (info.valid_data) {
        rcl_interfaces_srv_dds__GetParameters_Response_ rp{};
        rp.rmw_writer_id_ = rq->rmw_writer_id_;
        rp.rmw_sequence_number_ = rq->rmw_sequence_number_;
        std::vector<rcl_interfaces_msg_dds__ParameterValue_> values(rq->names_._length);
        for (uint32_t i = 0; i < rq->names_._length; ++i) {
          values[i] = rcl_interfaces_msg_dds__ParameterValue_{};
          values[i].string_value_ = const_cast<char*>("");
          if (std::strcmp(rq->names_._buffer[i], "rate") == 0) {
            values[i].type_ = 3;  // PARAMETER_DOUBLE
            values[i].double_value_ = 0.25;
          }
        }
        rp.values_._buffer = values.data();
        rp.values_._length = rp.values_._maximum = static_cast<uint32_t>(values.size());
        if (dds_write(w, &rp) == DDS_RETCODE_OK) ++answered;
      }
      dds_return_loan(r, samples, 1);
    } else {
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
  }
  std::printf("answered %ld\n", answered);
  return 0;
}

int nodes(double seconds) {
  const dds_entity_t graph = graph_writer();
  dds_qos_t* q = reliable_qos(1);
  dds_qset_durability(q, DDS_DURABILITY_TRANSIENT_LOCAL);
  dds_qset_history(q, DDS_HISTORY_KEEP_ALL, 0);
  const dds_entity_t r = check(
      dds_create_reader(g_participant,
                        check(dds_create_topic(g_participant, &rmw_dds_common_msg_dds__ParticipantEntitiesInfo__desc,
                                               "ros_discovery_info", nullptr, nullptr),
                              "ros_discovery_info"),
                        q, nullptr),
      "ros_discovery_info reader");
  dds_delete_qos(q);
  ready(graph);
  std::set<std::string> seen;
  const auto end = Clock::now() + std::chrono::duration<double>(seconds);
  while (Clock::now() < end) {
    void* samples[8] = {nullptr};
    dds_sample_info_t infos[8];
    const dds_return_t n = dds_take(r, samples, infos, 8, 8);
    for (dds_return_t i = 0; i < n; ++i) {
      if (!infos[i].valid_data) continue;
      const auto* info = static_cast<const rmw_dds_common_msg_dds__ParticipantEntitiesInfo_*>(samples[i]);
      for (uint32_t k = 0; k < info->node_entities_info_seq_._length; ++k) {
        const auto& node = info->node_entities_info_seq_._buffer[k];
        const std::string ns = node.node_namespace_;
        const std::string name = (ns == "/" ? "" : ns) + "/" + node.node_name_;
        if (name != "/ros2_peer" && seen.insert(name).second)
          std::printf("node %s (%u readers, %u writers)\n", name.c_str(), node.reader_gid_seq_._length,
                      node.writer_gid_seq_._length);
      }
    }
    if (n > 0) dds_return_loan(r, samples, n);
    std::fflush(stdout);
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> a(argv + 1, argv + argc);
  if (a.empty()) {
    std::fprintf(stderr, "usage: ros2_peer echo IN OUT SECONDS | call-list C | call-load C PKG PLUGIN NAME [R...] | "
                         "serve-params SECONDS | nodes SECONDS\n");
    return 2;
  }
  dds_qos_t* pq = dds_create_qos();
  const char enclave[] = "enclave=/;";  // rmw_cyclonedds's participant user data, without a NUL
  dds_qset_userdata(pq, enclave, sizeof enclave - 1);
  g_participant = check(dds_create_participant(domain(), pq, nullptr), "creating the participant");
  dds_delete_qos(pq);
  int rc = 2;
  if (a[0] == "echo" && a.size() == 4) rc = echo(a[1], a[2], std::atof(a[3].c_str()));
  else if (a[0] == "call-list" && a.size() == 2) rc = call_list(a[1]);
  else if (a[0] == "call-load" && a.size() >= 5) rc = call_load(a[1], std::vector<std::string>(a.begin() + 2, a.end()));
  else if (a[0] == "serve-params" && a.size() == 2) rc = serve_params(std::atof(a[1].c_str()));
  else if (a[0] == "nodes" && a.size() == 2) rc = nodes(std::atof(a[1].c_str()));
  else std::fprintf(stderr, "ros2_peer: unknown command or arguments\n");
  std::fflush(stdout);
  dds_delete(g_participant);
  return rc;
}
