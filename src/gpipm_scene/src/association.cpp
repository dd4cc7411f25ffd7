#include "gpipm_scene/association.hpp"

#include <algorithm>
#include <cmath>

namespace gpipm::scene {

std::vector<std::pair<std::size_t, std::size_t>> assign_greedy(std::vector<AssociationCandidate> candidates) {
  std::sort(candidates.begin(), candidates.end(), [](const AssociationCandidate& a, const AssociationCandidate& b) {
    if (a.cost != b.cost) return a.cost < b.cost;
    return a.object != b.object ? a.object < b.object : a.track < b.track;
  });
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  std::vector<std::size_t> objects_taken, tracks_taken;
  const auto taken = [](const std::vector<std::size_t>& v, std::size_t i) {
    return std::find(v.begin(), v.end(), i) != v.end();
  };
  for (const AssociationCandidate& c : candidates) {
    if (taken(objects_taken, c.object) || taken(tracks_taken, c.track)) continue;
    pairs.emplace_back(c.object, c.track);
    objects_taken.push_back(c.object);
    tracks_taken.push_back(c.track);
  }
  return pairs;
}

double overlap_share(const VoxelSet& a, const VoxelSet& b) {
  if (a.empty() || b.empty()) return 0;
  return static_cast<double>(count_common(a, b)) / static_cast<double>(std::min(a.size(), b.size()));
}

std::optional<double> placement_cost(const VoxelSet& object_voxels, const Eigen::Vector3d& object_centroid,
                                     const VoxelSet& track_voxels, const Eigen::Vector3d& track_position,
                                     double gate_distance, double min_overlap) {
  const double overlap = overlap_share(object_voxels, track_voxels);
  const double distance = (object_centroid - track_position).norm();
  if (overlap < min_overlap && distance > gate_distance) return std::nullopt;
  return (1 - overlap) + distance / gate_distance;
}

std::optional<double> appearance_cost(const Eigen::Vector3d& object_size, const std::vector<double>& object_probabilities,
                                      const Eigen::Vector3d& track_size, const ClassBelief& track_belief,
                                      double max_cost) {
  std::array<double, 3> a{object_size.x(), object_size.y(), object_size.z()};
  std::array<double, 3> b{track_size.x(), track_size.y(), track_size.z()};
  std::sort(a.begin(), a.end());
  std::sort(b.begin(), b.end());
  double size_difference = 0;
  for (int i = 0; i < 3; ++i) {
    const double larger = std::max(a[i], b[i]);
    if (larger > 0) size_difference += std::abs(a[i] - b[i]) / larger;
  }
  size_difference /= 3;
  double belief_distance = 0;
  const std::vector<double>& q = track_belief.probabilities();
  if (q.size() == object_probabilities.size()) {
    double affinity = 0;
    for (std::size_t k = 0; k < q.size(); ++k) affinity += std::sqrt(q[k] * object_probabilities[k]);
    belief_distance = std::max(0.0, 1 - affinity);
  }
  const double cost = size_difference + belief_distance;
  if (cost > max_cost) return std::nullopt;
  return cost;
}

}  // namespace gpipm::scene
