// `gpipm node list`: the nodes of every participant on the network, gpipm's and ROS 2's alike, from what each
// participant announces on ros_discovery_info (ros_graph.hpp), as `ros2 node list` reads them.
#include <dds/ddsi/ddsi_serdata.h>
#include <gpipm/context.hpp>
#include <gpipm/dds_error.hpp>
#include <gpipm/raw_cdr_type.hpp>
#include <gpipm/ros_graph.hpp>

#include <chrono>
#include <iostream>
#include <map>
#include <set>
#include <thread>

#include "cli.hpp"

namespace gpipm::cli {

int node_list(Args& args) {
  const auto timeout = timeout_option(args, 1.5);
  (void)args.positionals();
  auto ctx = Context::default_context();
  ddsi_sertype* st = make_raw_cdr_sertype("rmw_dds_common::msg::dds_::ParticipantEntitiesInfo_");
  DdsEntity topic(dds_check_entity(
      dds_create_topic_sertype(ctx->participant(), "ros_discovery_info", &st, nullptr, nullptr, nullptr),
      "creating topic ros_discovery_info"));
  std::unique_ptr<dds_qos_t, decltype(&dds_delete_qos)> qos(dds_create_qos(), &dds_delete_qos);
  dds_qset_reliability(qos.get(), DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  dds_qset_durability(qos.get(), DDS_DURABILITY_TRANSIENT_LOCAL);
  dds_qset_history(qos.get(), DDS_HISTORY_KEEP_ALL, 0);
  DdsEntity reader(dds_check_entity(dds_create_reader(ctx->participant(), topic.get(), qos.get(), nullptr),
                                    "creating a reader of ros_discovery_info"));
  // The latest announcement of each participant counts (each one is its whole state).
  std::map<Gid, ParticipantEntities> latest;
  std::size_t unreadable = 0;
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < end && ctx->ok()) {
    ddsi_serdata* samples[16] = {};
    dds_sample_info_t infos[16];
    const dds_return_t n = dds_takecdr(reader.get(), samples, 16, infos, DDS_ANY_STATE);
    for (dds_return_t i = 0; i < n; ++i) {
      if (infos[i].valid_data) {
        std::size_t size = 0;
        const unsigned char* bytes = raw_cdr_bytes(samples[i], &size);
        if (auto info = parse_participant_entities(bytes, size)) latest[info->participant] = std::move(*info);
        else ++unreadable;
      }
      ddsi_serdata_unref(samples[i]);
    }
    if (n <= 0) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  std::set<std::string> names;
  for (const auto& [gid, info] : latest)
    for (const RosNodeEntities& node : info.nodes)
      names.insert((node.node_namespace == "/" ? "" : node.node_namespace) + "/" + node.node_name);
  for (const std::string& name : names) std::cout << name << "\n";
  if (unreadable) std::cerr << unreadable << " announcements on ros_discovery_info could not be read\n";
  return 0;
}

}  // namespace gpipm::cli
