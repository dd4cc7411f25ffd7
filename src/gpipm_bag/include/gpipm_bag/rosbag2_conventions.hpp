#pragma once
// What rosbag2 puts in an MCAP file besides the messages, so that our recordings play in `ros2 bag` and theirs in
// gpipm: each channel's `offered_qos_profiles`, the QoS of the writers that were recorded. (Schemas are named by
// the ROS 2 type, gpipm_interfaces/type_names.hpp.)
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace gpipm::bag {

// The QoS of one recorded writer, as far as playing it back needs.
struct OfferedQos {
  bool reliable = true;
  bool transient_local = false;
  std::int32_t depth = 10;  // keep-last depth; -1 for keep-all
};

class QosProfileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The `offered_qos_profiles` channel metadata: a YAML sequence with every key rosbag2 reads, enums as numbers
// (Humble reads only numbers; Jazzy reads numbers and names).
std::string offered_qos_profiles_yaml(const std::vector<OfferedQos>& profiles);

// Reads `offered_qos_profiles` as Humble (numbers) or Jazzy (names) wrote it. Throws QosProfileError naming the key.
std::vector<OfferedQos> parse_offered_qos_profiles(const std::string& yaml);

}  // namespace gpipm::bag
