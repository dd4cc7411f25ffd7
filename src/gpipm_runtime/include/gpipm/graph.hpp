#pragma once
// What the DDS network currently holds: every publication and subscription any participant announced
// (built-in topics DCPSPublication / DCPSSubscription), mapped back to ROS-style names.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "gpipm/context.hpp"
#include "gpipm/dds_entity.hpp"
#include "gpipm/names.hpp"

namespace gpipm {

struct GraphEndpoint {
  std::string dds_topic;      // "rt/sensor/points"
  std::string name;           // "/sensor/points" (empty when not one of ours)
  NameKind kind = NameKind::Topic;
  std::string type_name;      // "sensor_msgs::msg::PointCloud2"
  bool is_publication = false;
  bool reliable = false;
  bool transient_local = false;
  std::string participant;    // participant GUID as hex
  bool local = false;         // in this process's participant
};

class GraphView {
 public:
  explicit GraphView(std::shared_ptr<Context> context = Context::default_context());
  // Reads what discovery has delivered so far (call repeatedly; discovery takes a moment after start).
  std::vector<GraphEndpoint> endpoints();
  // Waits up to `settle` for discovery, returning once nothing new arrived for a short while.
  std::vector<GraphEndpoint> endpoints_after(std::chrono::milliseconds settle);
  // Fully qualified topic name -> type name (ROS topics only, services excluded).
  std::map<std::string, std::string> topics();
  // Service names that end with `suffix`, e.g. "/_container/load_node".
  std::vector<std::string> services_with_suffix(const std::string& suffix);

 private:
  void poll(dds_entity_t reader, bool publications);
  std::shared_ptr<Context> context_;
  DdsEntity pub_reader_, sub_reader_;
  std::map<std::string, GraphEndpoint> by_key_;
};

}  // namespace gpipm
