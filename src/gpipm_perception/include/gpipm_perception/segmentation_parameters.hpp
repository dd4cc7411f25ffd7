#pragma once
// What the table segmenter needs to know about the scene: where to look, how finely, and what counts as an object.
#include <Eigen/Geometry>

#include <cstddef>
#include <optional>

#include "gpipm_perception/surface_edge_segmentation.hpp"

namespace gpipm::perception {

struct SegmentationParameters {
  // Workspace box (metres) in the frame camera_to_workspace maps camera points into; identity = camera frame.
  Eigen::Vector3f workspace_min{-1.0f, -1.0f, 0.2f};
  Eigen::Vector3f workspace_max{1.0f, 1.0f, 2.0f};
  Eigen::Isometry3f camera_to_workspace = Eigen::Isometry3f::Identity();

  float voxel_size = 0.005f;  // 0 = no downsampling
  float plane_distance = 0.01f;  // RANSAC inlier threshold
  int plane_max_iterations = 200;
  // When set, only planes whose normal is within max_plane_angle (radians) of this direction (workspace frame)
  // are accepted: a wall or a box side then cannot be taken for the table.
  std::optional<Eigen::Vector3f> expected_plane_normal;
  float max_plane_angle = 0.26f;  // ~15 degrees
  // The plane must hold at least this share of the workspace points (after the voxel grid): RANSAC finds some
  // plane in any cloud, a random blob included, and that is not a table.
  float min_plane_fraction = 0.2f;

  float min_object_height = 0.005f;  // above the table, metres
  float max_object_height = 0.5f;
  float cluster_tolerance = 0.02f;  // Euclidean clustering distance, metres
  // Object sizes in points of the input cloud (full resolution, not voxels).
  std::size_t min_cluster_points = 300;
  std::size_t max_cluster_points = 500000;

  // Organized clouds (a depth camera's, one point per pixel) are segmented in image space where the surface breaks
  // (surface_edge_segmentation.hpp): faster than clustering and splitting, it separates touching objects, and it
  // splits off the parts the mOSD ground truth labels apart (a cup's inside, a pot's handle). Off, or for an
  // unorganized cloud, the Euclidean clusters and their convexity split below are used.
  bool surface_edges = true;
  SurfaceEdgeParameters edges;

  // Split every Euclidean cluster where its surface turns concave (supervoxels, then PCL's LCCP: locally convex
  // connected patches): stacked and touching objects, which Euclidean clustering merges, come apart. Off = the
  // plain Euclidean clusters. Concave objects (bowls, mugs seen inside) may be split too.
  bool convexity_split = true;
  float supervoxel_resolution = 0.0075f;       // metres
  float supervoxel_seed_resolution = 0.04f;    // metres
  float concavity_tolerance_degrees = 15.0f;   // a joint more concave than this separates two patches
  int min_segment_supervoxels = 10;            // smaller patches are merged into a neighbour
  // A patch with less than this share of its cluster's points (a handle, a carton's gable top) stays with the
  // cluster's largest patch; stacked boxes have 15 % and more of theirs.
  float min_segment_fraction = 0.1f;

  // Throws std::invalid_argument naming the first offending parameter and its value.
  void validate() const;
};

}  // namespace gpipm::perception
