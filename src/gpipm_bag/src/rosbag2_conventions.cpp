#include "gpipm_bag/rosbag2_conventions.hpp"

#include <yaml-cpp/yaml.h>

#include <sstream>

namespace gpipm::bag {
namespace {

// rmw's enum values (rmw/types.h), as Humble writes them.
constexpr int kKeepLast = 1, kKeepAll = 2;
constexpr int kReliable = 1, kBestEffort = 2;
constexpr int kTransientLocal = 1, kVolatile = 2;
constexpr int kAutomatic = 1;

int policy(const YAML::Node& profile, const char* key, const std::vector<std::pair<std::string, int>>& names) {
  const YAML::Node v = profile[key];
  if (!v) return 0;  // system default
  const std::string text = v.as<std::string>();
  for (const auto& [name, value] : names)
    if (text == name) return value;
  try {
    return v.as<int>();
  } catch (const YAML::Exception&) {
    throw QosProfileError(std::string("offered_qos_profiles: ") + key + " '" + text + "' is neither a number nor a name");
  }
}

}  // namespace

std::string offered_qos_profiles_yaml(const std::vector<OfferedQos>& profiles) {
  std::ostringstream out;
  bool first = true;
  for (const OfferedQos& q : profiles) {
    if (!first) out << "\n";
    first = false;
    out << "- history: " << (q.depth < 0 ? kKeepAll : kKeepLast) << "\n"
        << "  depth: " << (q.depth < 0 ? 0 : q.depth) << "\n"
        << "  reliability: " << (q.reliable ? kReliable : kBestEffort) << "\n"
        << "  durability: " << (q.transient_local ? kTransientLocal : kVolatile) << "\n"
        << "  deadline:\n    sec: 0\n    nsec: 0\n"
        << "  lifespan:\n    sec: 0\n    nsec: 0\n"
        << "  liveliness: " << kAutomatic << "\n"
        << "  liveliness_lease_duration:\n    sec: 0\n    nsec: 0\n"
        << "  avoid_ros_namespace_conventions: false";
  }
  return first ? "[]" : out.str();
}

std::vector<OfferedQos> parse_offered_qos_profiles(const std::string& yaml) {
  std::vector<OfferedQos> out;
  if (yaml.empty()) return out;
  YAML::Node root;
  try {
    root = YAML::Load(yaml);
  } catch (const YAML::Exception& e) {
    throw QosProfileError(std::string("offered_qos_profiles is not YAML: ") + e.what());
  }
  if (!root.IsSequence()) throw QosProfileError("offered_qos_profiles is not a YAML sequence");
  for (const YAML::Node& p : root) {
    if (!p.IsMap()) throw QosProfileError("offered_qos_profiles: an entry is not a mapping");
    OfferedQos q;
    const int history = policy(p, "history", {{"system_default", 0}, {"keep_last", kKeepLast}, {"keep_all", kKeepAll},
                                              {"unknown", 3}});
    const int reliability = policy(p, "reliability", {{"system_default", 0}, {"reliable", kReliable},
                                                      {"best_effort", kBestEffort}, {"unknown", 3},
                                                      {"best_available", 4}});
    const int durability = policy(p, "durability", {{"system_default", 0}, {"transient_local", kTransientLocal},
                                                    {"volatile", kVolatile}, {"unknown", 3}, {"best_available", 4}});
    int depth = 0;
    try {
      depth = p["depth"] ? p["depth"].as<int>() : 0;
    } catch (const YAML::Exception&) {
      throw QosProfileError("offered_qos_profiles: depth '" + p["depth"].as<std::string>() + "' is not a number");
    }
    q.reliable = reliability != kBestEffort;
    q.transient_local = durability == kTransientLocal;
    // A discovered writer often reports history "unknown" with depth 0; rosbag2 plays that as keep-last 10.
    q.depth = history == kKeepAll ? -1 : depth > 0 ? depth : 10;
    out.push_back(q);
  }
  return out;
}

}  // namespace gpipm::bag
