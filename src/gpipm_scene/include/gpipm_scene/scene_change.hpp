#pragma once
// A change the robot did not cause, found by one observation: an object moved or vanished without an action, or
// one appeared where the map had seen free space (something was put there, or an unseen object was moved there).
#include <Eigen/Core>

#include <cstdint>
#include <optional>
#include <string>

#include "gpipm_scene/track.hpp"

namespace gpipm::scene {

enum class ChangeKind { moved, vanished, appeared };
const char* to_string(ChangeKind kind);

struct UnexpectedChange {
  int track_id = 0;
  ChangeKind kind = ChangeKind::moved;
  uint64_t cycle = 0;
  Eigen::Vector3d from = Eigen::Vector3d::Zero();  // where the object was (appeared: where it is)
  std::optional<Eigen::Vector3d> to;               // where it is now (moved only)
  std::string description;  // one sentence: "track 3 moved without an action from (x, y, z) to (x, y, z)"
};

}  // namespace gpipm::scene
