#pragma once
// How a track's status moves from one observation to the next, from two facts about the view: what it saw at
// the track's place, and whether (and where) the track's object was seen.
#include <string>

#include "gpipm_scene/track.hpp"
#include "gpipm_scene/view_evidence.hpp"

namespace gpipm::scene {

// What this view saw of the track's voxels: too few of them (occluded or out of view), still there (hit by a
// segmented object, or by background the segmentation did not claim), or empty (mostly ray-cast through).
enum class PlaceEvidence { unobserved, occupied, empty };
const char* to_string(PlaceEvidence evidence);

// The thresholds as in SceneParameters. Voxels outside the view's grid count as unobserved.
PlaceEvidence judge_place(const VoxelSet& voxels, const ViewEvidence& view, double min_observed_fraction,
                          double free_fraction, double min_free_share);

// Whether the view has the track's object: not at all, where it was (matched by voxel overlap or centroid
// distance), or somewhere else (re-found by appearance; or, after an announced move, matched more than
// move_distance from where it was).
enum class Sighting { none, at_place, elsewhere };

struct Transition {
  TrackStatus status = TrackStatus::present;
  Expectation expectation = Expectation::none;
  bool changed = false;     // status or expectation differ from the track's
  bool unexpected = false;  // a change the robot did not announce (moved or vanished)
  std::string note;         // for the history, empty when nothing changed
};

// The transition table (status, expectation, place, sighting -> status):
//   expectation removal: place empty and the object not matched there -> removed; otherwise unchanged (waiting).
//   expectation move:    seen elsewhere -> present (expectation met, belief kept); place empty, not seen ->
//                        still investigating; otherwise unchanged.
//   no expectation:      place empty and seen elsewhere -> moved (unexpected); place empty and not seen ->
//                        vanished (unexpected); otherwise unchanged (occluded objects stay present; an object
//                        matched at its place by shared voxels stays, however much of the place was seen free).
// Final statuses (removed, vanished) never change.
Transition next_status(const Track& track, PlaceEvidence place, Sighting sighting);

}  // namespace gpipm::scene
