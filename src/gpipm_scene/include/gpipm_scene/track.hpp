#pragma once
// One physical object as the scene model knows it over time.
#include <Eigen/Core>

#include <cstdint>
#include <string>
#include <vector>

#include "gpipm_scene/class_belief.hpp"
#include "gpipm_scene/observation.hpp"
#include "gpipm_scene/voxel_set.hpp"

namespace gpipm::scene {

// present: on the table where last seen. investigating: an isolate (move) action was announced and the object has
// not been seen at its new place yet. moved: it left its place without an announced action and was found
// elsewhere (an unexpected change; still on the table, still tracked). removed: its voxels were seen free after
// an announced sort action. vanished: its voxels were seen free without an action and it was not found anywhere.
// removed and vanished are final; the others are active (matched to new segments).
enum class TrackStatus { present, investigating, removed, moved, vanished };
const char* to_string(TrackStatus status);
bool is_active(TrackStatus status);

// The change the robot announced for this track and has not yet seen happen.
enum class Expectation { none, removal, move };
const char* to_string(Expectation expectation);

struct TrackEvent {
  uint64_t cycle = 0;  // 0: announced between observations, before the first one
  TrackStatus status = TrackStatus::present;  // status after the event
  std::string note;
};

struct Track {
  int id = 0;  // >= 1, never reused
  TrackStatus status = TrackStatus::present;
  Expectation expectation = Expectation::none;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // mean of the voxel centres (world frame)
  OrientedBox box;        // axis-aligned box around the voxels
  VoxelSet voxels;        // voxels the object has been seen to occupy at its current place, over all its views
  ClassBelief belief;     // fused over every view that saw it
  double last_confidence = 0;  // the classifier's confidence in the last view
  uint64_t first_seen_cycle = 0, last_seen_cycle = 0;
  int placements = 0;     // times it was seen at a new place (moved): a view after a move is new evidence
  bool restart_belief = false;  // the announced move's first view at the new place replaces the belief
  uint64_t move_announced_cycle = 0;  // the last observation before the robot's last announced move (0: none)
  std::vector<TrackEvent> history;

  int views() const { return belief.views(); }
};

}  // namespace gpipm::scene
