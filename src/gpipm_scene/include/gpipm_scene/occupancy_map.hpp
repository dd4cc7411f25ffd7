#pragma once
// The OctoMap of the workspace. Each view is inserted with its sensor origin: every point marks its voxel
// occupied and every voxel its ray passes on the way there free, so space an object used to fill becomes free
// once it is gone. Rays are clipped to the workspace box and the points de-duplicated per voxel (one ray per hit
// voxel, cast to its centre, like octomap's discretized insert), which keeps one 640x480 view well under 100 ms.
#include <Eigen/Core>

#include <octomap/OcTree.h>

#include <string>
#include <vector>

#include "gpipm_scene/scene_parameters.hpp"
#include "gpipm_scene/view_evidence.hpp"
#include "gpipm_scene/voxel_set.hpp"

namespace gpipm::scene {

class OccupancyMap {
 public:
  // Throws std::invalid_argument for bad parameters (SceneParameters::validate) or a workspace with more cells
  // than the per-view grid allows.
  explicit OccupancyMap(const SceneParameters& parameters);

  // Inserts one view (points in the world frame, finite; the caller validates) and returns what it saw.
  const ViewEvidence& insert(const std::vector<Eigen::Vector3f>& points, const Eigen::Vector3d& sensor_origin);
  const ViewEvidence& last_view() const { return evidence_; }
  // Flags the last view's cells that these (segmented object) voxels hit.
  void mark_segmented(const VoxelSet& voxels);
  // Share of these voxels the map holds as known free (observed, occupancy below one half); 0 for none.
  double free_share(const VoxelSet& voxels) const;

  // The voxel of a world point; false when it lies outside the workspace.
  bool key_of(const Eigen::Vector3d& point, octomap::OcTreeKey& key) const;
  Eigen::Vector3d centre_of(const octomap::OcTreeKey& key) const;

  const octomap::OcTree& tree() const { return tree_; }
  double resolution() const { return tree_.getResolution(); }

  // Writes the octree as an octomap binary file (.bt). Throws std::runtime_error naming the path and the cause.
  void save(const std::string& path) const;

 private:
  void cast_free(const Eigen::Vector3d& from, const Eigen::Vector3d& to);

  SceneParameters parameters_;
  octomap::OcTree tree_;
  Eigen::Vector3d grid_corner_;   // lower corner of the first workspace cell
  Eigen::AlignedBox3d clip_box_;  // the workspace cells' outer faces, shrunk a hair so clipped ends stay inside
  ViewEvidence evidence_;
  std::vector<std::size_t> hit_cells_;
};

}  // namespace gpipm::scene
