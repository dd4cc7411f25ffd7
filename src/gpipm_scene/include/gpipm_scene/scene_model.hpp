#pragma once
// The scene model: an occupancy map of the workspace and, on top of it, the registry of object tracks, updated
// once per observation. The robot announces its actions (expect_removal, expect_move) so that the model can tell
// the changes it caused from those it did not (unexpected_changes).
#include <cstdint>
#include <string>
#include <vector>

#include "gpipm_scene/observation.hpp"
#include "gpipm_scene/occupancy_map.hpp"
#include "gpipm_scene/scene_change.hpp"
#include "gpipm_scene/scene_parameters.hpp"
#include "gpipm_scene/track.hpp"

namespace gpipm::scene {

struct IntegrationResult {
  uint64_t cycle = 0;                   // 1 for the first observation
  std::vector<int> track_of_object;     // per segmented object: its track id, or 0 when it had no voxel in the
                                        // workspace and was ignored
  std::vector<int> created;             // ids of the tracks this observation created
  std::size_t free_cells = 0, occupied_cells = 0;  // this view's evidence
  double milliseconds = 0;              // the whole integrate()
  double map_milliseconds = 0;          // of which the octree insert
};

class SceneModel {
 public:
  // Throws std::invalid_argument for bad parameters, naming the field.
  explicit SceneModel(SceneParameters parameters = {});

  // Inserts the view into the map, then matches its objects with the tracks and updates their beliefs and
  // statuses. Throws std::invalid_argument for bad input (see validate_observation), leaving the model unchanged.
  IntegrationResult integrate(const Observation& observation);

  // Announce an action on a track before executing it. Throw std::invalid_argument for an unknown id or a track
  // that is no longer on the table (naming the id and its status).
  void expect_removal(int track_id);  // a sort action: the object will leave the table
  // An isolate action: the object will be somewhere else; status investigating. `restart_belief`: the views so far
  // were not of this object alone (its segment held a neighbour too), so its belief starts again from the first
  // view at the new place instead of carrying the merged views' evidence there.
  void expect_move(int track_id, bool restart_belief = false);
  void clear_expectation(int track_id);  // the action was refused or not executed

  const std::vector<UnexpectedChange>& unexpected_changes() const { return changes_; }  // of the last integrate
  const std::vector<Track>& tracks() const { return tracks_; }  // every track ever created, by id
  const Track* find(int track_id) const;
  const Track& track(int track_id) const;  // throws std::invalid_argument naming the id
  uint64_t cycle() const { return cycle_; }
  int class_count() const { return class_count_; }

  const OccupancyMap& map() const { return map_; }
  const SceneParameters& parameters() const { return parameters_; }
  // Writes the octree as .bt (octomap binary); throws std::runtime_error naming the path on failure.
  void save(const std::string& path) const { map_.save(path); }

 private:
  Track* find_track(int track_id);
  Track& active_track(int track_id, const char* action);
  VoxelSet voxels_of(const Observation& observation, const SegmentedObject& object) const;
  void place_voxels(Track& track, VoxelSet voxels);

  // The stages of integrate, in order, over one view's objects and their matches (ViewMatch, scene_model.cpp).
  struct ViewMatch;
  void observe(const Observation& observation, ViewMatch& view, IntegrationResult& result);
  void match_at_place(const Observation& observation, ViewMatch& view) const;
  void refind_elsewhere(const Observation& observation, ViewMatch& view) const;
  void update_tracks(const Observation& observation, ViewMatch& view, IntegrationResult& result);
  void update_sighted_track(Track& track, const SegmentedObject& object, const VoxelSet& voxels, bool elsewhere,
                            const ViewMatch& view);
  void fuse_view(Track& track, const SegmentedObject& object, const Eigen::Vector3d& sensor_origin) const;
  void explain_vanished_beside_actions(ViewMatch& view);
  void create_tracks(const Observation& observation, ViewMatch& view, IntegrationResult& result);

  SceneParameters parameters_;
  OccupancyMap map_;
  std::vector<Track> tracks_;
  std::vector<UnexpectedChange> changes_;
  uint64_t cycle_ = 0;
  int class_count_ = 0;
  int next_id_ = 1;
};

}  // namespace gpipm::scene
