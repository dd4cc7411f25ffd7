#include "gpipm_scene/track.hpp"
#include "gpipm_scene/scene_change.hpp"

namespace gpipm::scene {

const char* to_string(TrackStatus status) {
  switch (status) {
    case TrackStatus::present: return "present";
    case TrackStatus::investigating: return "investigating";
    case TrackStatus::removed: return "removed";
    case TrackStatus::moved: return "moved";
    case TrackStatus::vanished: return "vanished";
  }
  return "unknown";
}

bool is_active(TrackStatus status) {
  return status == TrackStatus::present || status == TrackStatus::investigating || status == TrackStatus::moved;
}

const char* to_string(Expectation expectation) {
  switch (expectation) {
    case Expectation::none: return "none";
    case Expectation::removal: return "removal";
    case Expectation::move: return "move";
  }
  return "unknown";
}

const char* to_string(ChangeKind kind) {
  switch (kind) {
    case ChangeKind::moved: return "moved";
    case ChangeKind::vanished: return "vanished";
    case ChangeKind::appeared: return "appeared";
  }
  return "?";
}

}  // namespace gpipm::scene
