#pragma once
// Every tunable of the scene model in one place. The defaults fit gpipm_sim's default world: a 1.2 x 0.8 m table
// with its top at z = 0.75 m, seen by the default 640x480 camera about 0.9 m away.
#include <Eigen/Geometry>

namespace gpipm::scene {

struct SceneParameters {
  // --- occupancy map ---
  double resolution = 0.01;  // voxel edge (metres)
  // The region the map covers (world frame). Points outside it are not inserted and rays are clipped to it, so
  // free space is carved only where objects can be; it bounds the cost of one view. Default: the default table
  // (plus 5 cm around it) from just under its top to 40 cm above it.
  Eigen::AlignedBox3d workspace{Eigen::Vector3d(-0.65, -0.45, 0.73), Eigen::Vector3d(0.65, 0.45, 1.15)};
  double max_range = 2.5;    // metres from the sensor origin: further points are ignored, as by octomap's maxrange
  double probability_hit = 0.7;   // octomap sensor model (its defaults)
  double probability_miss = 0.4;
  double clamping_min = 0.1192;
  double clamping_max = 0.971;

  // --- class beliefs ---
  int class_count = 0;            // K; 0 = taken from the first segmented object, then fixed
  double probability_floor = 1e-3;  // per-view probabilities below this count as this (one bad view cannot veto)
  double probability_sum_tolerance = 1e-3;
  // A view of an object that has not moved, taken from within this distance (metres, on a grid of it) of an earlier
  // view of it, replaces that view's evidence instead of adding to it: the same image again is not new evidence,
  // and fusing it as such makes the belief certain of whatever the first view said. 0: every view is independent
  // evidence (the plain product over all views).
  double viewpoint_resolution = 0.05;

  // --- association of segmented objects with tracks ---
  double gate_distance = 0.08;  // metres between centroids; further pairs are never matched unless voxels overlap
  double min_overlap = 0.1;     // share of the smaller voxel set that two sets must have in common to count

  // --- change detection on a track's voxels (this view's evidence only) ---
  // A track's old place counts as observed in a view when at least this share of its voxels were observed
  // (ray-cast through or hit); fewer = occluded or out of view, and nothing is concluded.
  double min_observed_fraction = 0.3;
  // ... and as empty when at least this share of those voxels that were ray-cast through or hit by a segmented
  // object were ray-cast through, and at least min_free_share of all observed ones were. Voxels hit only by
  // background points (the table under a flat object that is gone) say neither "here" nor "gone".
  double free_fraction = 0.6;
  double min_free_share = 0.2;
  // A matched track whose centroid shifted by more than this after an announced move counts as moved.
  double move_distance = 0.03;
  // Re-finding a track that left its place among the objects no other track claimed: the largest accepted
  // appearance distance (see association.hpp: relative size difference + belief distance).
  double refind_max_cost = 1.0;
  // ... and for a track the robot announced it would move (isolate): the robot knows it went somewhere, so the
  // most similar object nobody claimed is taken for it up to this cost (2 = any: the distance's largest value).
  // An isolated object can look very different from where it stood: turned, or no longer merged with a neighbour
  // it was segmented together with. Not re-found, it would stay behind as a track of nothing.
  double refind_max_cost_after_move = 2.0;
  // A new object after the first view is reported as appeared when at least this share of its voxels were known
  // free in the map before the view (it was not hidden there), it has at least appear_min_voxels voxels (not
  // segmentation noise), and no object the robot moved is still missing (that one would be it).
  double appear_free_share = 0.5;
  int appear_min_voxels = 20;

  // Throws std::invalid_argument naming the first bad field and its value.
  void validate() const;
};

}  // namespace gpipm::scene
