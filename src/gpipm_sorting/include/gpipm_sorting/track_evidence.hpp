#pragma once
// What the segments of each track said beyond their class, view after view: the box of the latest segment, how
// unlike the training views it looked to the GP, and whether the scene model's tracks ran into each other (one
// segment taking another track's voxels: two objects merged) or one track came as several segments (split). The
// session collects it from the recognised objects and the scene model; the policy reads it through TrackView.
#include <cstdint>
#include <map>
#include <vector>

#include <Eigen/Core>

#include "gpipm_scene/track.hpp"
#include "gpipm_sorting/policy.hpp"
#include "gpipm_sorting/recogniser.hpp"

namespace gpipm::sorting {

struct TrackEvidence {
  Eigen::Vector3d extents = Eigen::Vector3d::Zero();  // latest segment's box edges, largest first
  double novelty = 0;
  // In the latest view that saw it: it overlapped another track seen in that view / came as two or more segments.
  bool merged = false, split = false;
  int merges = 0, splits = 0;  // views in which that was so
};

class EvidenceLog {
 public:
  // A view's recognised objects, the track each became (0: none; tracks_of_recognised) and the model's tracks
  // after the view (`cycle`: the view's, IntegrationResult::cycle). Two active tracks both seen in this view whose
  // voxels overlap by more than `overlap` of the smaller count a merge for both: the objects' segments ran into
  // each other.
  void add_view(const Recognition& recognition, const std::vector<int>& track_of,
                const std::vector<scene::Track>& tracks, std::uint64_t cycle, double overlap = 0.25);
  // Copies the evidence of view.track_id into the view (nothing when the track has none).
  void fill(TrackView& view) const;
  const TrackEvidence* find(int track_id) const;

 private:
  std::map<int, TrackEvidence> by_track_;
};

}  // namespace gpipm::sorting
