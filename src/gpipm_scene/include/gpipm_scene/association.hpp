#pragma once
// Matching this view's segmented objects with the tracks: costs for the pairs that pass a gate, then a greedy
// one-to-one assignment, cheapest pair first. Two costs: by place (voxel overlap and centroid distance, for
// objects where they were) and by appearance (size and class belief, for re-finding an object that left its
// place somewhere else on the table).
#include <Eigen/Core>

#include <cstddef>
#include <optional>
#include <utility>
#include <vector>

#include "gpipm_scene/class_belief.hpp"
#include "gpipm_scene/observation.hpp"
#include "gpipm_scene/voxel_set.hpp"

namespace gpipm::scene {

struct AssociationCandidate {
  std::size_t object = 0;  // index into the view's objects
  std::size_t track = 0;   // index into the caller's track list
  double cost = 0;
};

// Pairs (object, track), each object and each track at most once, taken cheapest first; ties by index.
std::vector<std::pair<std::size_t, std::size_t>> assign_greedy(std::vector<AssociationCandidate> candidates);

// Common voxels as a share of the smaller set (0 when either is empty).
double overlap_share(const VoxelSet& a, const VoxelSet& b);

// (1 - overlap) + distance / gate_distance, or nothing when the overlap is below min_overlap and the centroids are
// further apart than gate_distance.
std::optional<double> placement_cost(const VoxelSet& object_voxels, const Eigen::Vector3d& object_centroid,
                                     const VoxelSet& track_voxels, const Eigen::Vector3d& track_position,
                                     double gate_distance, double min_overlap);

// Mean relative difference of the sorted box sizes (0 = same size, 1 = nothing alike) plus the Hellinger-style
// belief distance 1 - sum_k sqrt(p_k q_k) (0 = same belief, 1 = disjoint), or nothing above max_cost.
std::optional<double> appearance_cost(const Eigen::Vector3d& object_size, const std::vector<double>& object_probabilities,
                                      const Eigen::Vector3d& track_size, const ClassBelief& track_belief,
                                      double max_cost);

}  // namespace gpipm::scene
