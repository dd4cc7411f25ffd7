#include "gpipm_sorting/track_evidence.hpp"

#include <algorithm>

#include "gpipm_scene/voxel_set.hpp"
#include "gpipm_sorting/category_sizes.hpp"

namespace gpipm::sorting {

namespace {

bool seen_in(const scene::Track& t, std::uint64_t cycle) {
  return scene::is_active(t.status) && t.last_seen_cycle == cycle && !t.voxels.empty();
}

}  // namespace

void EvidenceLog::add_view(const Recognition& recognition, const std::vector<int>& track_of,
                           const std::vector<scene::Track>& tracks, std::uint64_t cycle, double overlap) {
  std::map<int, int> segments_of;
  for (std::size_t k = 0; k < recognition.objects.size() && k < track_of.size(); ++k) {
    if (track_of[k] <= 0) continue;
    TrackEvidence& e = by_track_[track_of[k]];
    e.extents = sorted_extents(recognition.objects[k].extents.cast<double>());
    e.novelty = recognition.objects[k].novelty;
    e.merged = e.split = false;
    segments_of[track_of[k]]++;
  }
  for (const auto& [track, segments] : segments_of)
    if (segments > 1) by_track_[track].split = true, by_track_[track].splits++;
  for (std::size_t a = 0; a < tracks.size(); ++a) {
    if (!seen_in(tracks[a], cycle)) continue;
    for (std::size_t b = a + 1; b < tracks.size(); ++b) {
      if (!seen_in(tracks[b], cycle)) continue;
      const double smaller = static_cast<double>(std::min(tracks[a].voxels.size(), tracks[b].voxels.size()));
      if (static_cast<double>(scene::count_common(tracks[a].voxels, tracks[b].voxels)) <= overlap * smaller) continue;
      for (const int id : {tracks[a].id, tracks[b].id}) {
        TrackEvidence& e = by_track_[id];
        if (!e.merged) e.merges++;
        e.merged = true;
      }
    }
  }
}

const TrackEvidence* EvidenceLog::find(int track_id) const {
  const auto it = by_track_.find(track_id);
  return it == by_track_.end() ? nullptr : &it->second;
}

void EvidenceLog::fill(TrackView& view) const {
  const TrackEvidence* e = find(static_cast<int>(view.track_id));
  if (!e) return;
  view.extents = e->extents;
  view.novelty = e->novelty;
  view.merges = e->merged ? e->merges : 0;  // a doubt of an earlier view that this one did not repeat is gone
  view.splits = e->split ? e->splits : 0;
}

}  // namespace gpipm::sorting
