#include "gpipm_scene/track_status_machine.hpp"

namespace gpipm::scene {

const char* to_string(PlaceEvidence evidence) {
  switch (evidence) {
    case PlaceEvidence::unobserved: return "unobserved";
    case PlaceEvidence::occupied: return "occupied";
    case PlaceEvidence::empty: return "empty";
  }
  return "unknown";
}

PlaceEvidence judge_place(const VoxelSet& voxels, const ViewEvidence& view, double min_observed_fraction,
                          double free_fraction, double min_free_share) {
  std::size_t free = 0, object = 0, background = 0;
  for (const octomap::OcTreeKey& key : voxels) {
    const CellEvidence e = view.at(key);
    if (e == CellEvidence::free) {
      ++free;
    } else if (e == CellEvidence::occupied) {
      ++(view.segmented(key) ? object : background);
    }
  }
  const double observed = static_cast<double>(free + object + background);
  if (voxels.empty() || observed < min_observed_fraction * static_cast<double>(voxels.size()))
    return PlaceEvidence::unobserved;
  const bool empty = static_cast<double>(free) >= free_fraction * static_cast<double>(free + object) &&
                     static_cast<double>(free) >= min_free_share * observed;
  return empty ? PlaceEvidence::empty : PlaceEvidence::occupied;
}

Transition next_status(const Track& track, PlaceEvidence place, Sighting sighting) {
  Transition t;
  t.status = track.status;
  t.expectation = track.expectation;
  if (!is_active(track.status)) return t;
  const auto change = [&t](TrackStatus status, Expectation expectation, bool unexpected, std::string note) {
    t.status = status;
    t.expectation = expectation;
    t.changed = true;
    t.unexpected = unexpected;
    t.note = std::move(note);
  };
  switch (track.expectation) {
    case Expectation::removal:
      if (place == PlaceEvidence::empty && sighting != Sighting::at_place) change(TrackStatus::removed, Expectation::none, false, "removed as announced: its voxels were seen free");
      break;
    case Expectation::move:
      if (sighting == Sighting::elsewhere) {
        change(TrackStatus::present, Expectation::none, false, "moved as announced: seen at its new place");
      }
      break;
    case Expectation::none:
      if (place == PlaceEvidence::empty && sighting == Sighting::elsewhere) {
        change(TrackStatus::moved, Expectation::none, true, "moved without an action: its voxels were seen free and it was found elsewhere");
      } else if (place == PlaceEvidence::empty && sighting == Sighting::none) {
        change(TrackStatus::vanished, Expectation::none, true, "vanished without an action: its voxels were seen free and it was not found");
      }
      break;
  }
  return t;
}

}  // namespace gpipm::scene
