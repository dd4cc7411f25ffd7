#include "gpipm_scene/scene_model.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <stdexcept>
#include <utility>

#include "gpipm_scene/association.hpp"
#include "gpipm_scene/track_status_machine.hpp"

namespace gpipm::scene {

namespace {

using Clock = std::chrono::steady_clock;

double milliseconds_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

std::string format_point(const Eigen::Vector3d& p) {
  char text[96];
  std::snprintf(text, sizeof text, "(%.3f, %.3f, %.3f)", p.x(), p.y(), p.z());
  return text;
}

// Ids are handed out in order and never reused, so the registry is sorted by id. For const and mutable access.
template <class Tracks>
auto find_by_id(Tracks& tracks, int track_id) -> decltype(&tracks.front()) {
  const auto it = std::lower_bound(tracks.begin(), tracks.end(), track_id,
                                   [](const Track& t, int id) { return t.id < id; });
  return it != tracks.end() && it->id == track_id ? &*it : nullptr;
}

}  // namespace

SceneModel::SceneModel(SceneParameters parameters)
    : parameters_(std::move(parameters)), map_(parameters_), class_count_(parameters_.class_count) {}

const Track* SceneModel::find(int track_id) const { return find_by_id(tracks_, track_id); }

Track* SceneModel::find_track(int track_id) { return find_by_id(tracks_, track_id); }

const Track& SceneModel::track(int track_id) const {
  const Track* t = find(track_id);
  if (!t) throw std::invalid_argument("SceneModel: no track with id " + std::to_string(track_id));
  return *t;
}

Track& SceneModel::active_track(int track_id, const char* action) {
  Track* t = find_track(track_id);
  if (!t) throw std::invalid_argument(std::string("SceneModel::") + action + ": no track with id " + std::to_string(track_id));
  if (!is_active(t->status)) {
    throw std::invalid_argument(std::string("SceneModel::") + action + ": track " + std::to_string(track_id) + " is " +
                                to_string(t->status) + ", no longer on the table");
  }
  return *t;
}

void SceneModel::expect_removal(int track_id) {
  Track& t = active_track(track_id, "expect_removal");
  t.expectation = Expectation::removal;
  t.history.push_back({cycle_, t.status, "removal announced"});
}

void SceneModel::expect_move(int track_id, bool restart_belief) {
  Track& t = active_track(track_id, "expect_move");
  t.expectation = Expectation::move;
  t.restart_belief = restart_belief;
  t.status = TrackStatus::investigating;
  t.move_announced_cycle = cycle_;
  t.history.push_back({cycle_, t.status, "move announced (isolate)"});
}

void SceneModel::clear_expectation(int track_id) {
  Track& t = active_track(track_id, "clear_expectation");
  t.expectation = Expectation::none;
  t.restart_belief = false;
  if (t.status == TrackStatus::investigating) t.status = TrackStatus::present;
  t.history.push_back({cycle_, t.status, "announced action withdrawn"});
}

VoxelSet SceneModel::voxels_of(const Observation& observation, const SegmentedObject& object) const {
  std::vector<octomap::OcTreeKey> keys;
  octomap::OcTreeKey key;
  const auto add = [&](const Eigen::Vector3f& p) {
    if (map_.key_of(p.cast<double>(), key)) keys.push_back(key);
  };
  if (!object.point_indices.empty()) {
    keys.reserve(object.point_indices.size());
    for (std::size_t i : object.point_indices) add(observation.points[i]);
  } else {
    keys.reserve(object.points.size());
    for (const Eigen::Vector3f& p : object.points) add(p);
  }
  return make_voxel_set(std::move(keys));
}

void SceneModel::place_voxels(Track& track, VoxelSet voxels) {
  track.voxels = std::move(voxels);
  if (track.voxels.empty()) return;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  Eigen::AlignedBox3d box;
  for (const octomap::OcTreeKey& key : track.voxels) {
    const Eigen::Vector3d c = map_.centre_of(key);
    sum += c;
    box.extend(c);
  }
  track.position = sum / static_cast<double>(track.voxels.size());
  track.box.centre = box.center();
  track.box.orientation = Eigen::Quaterniond::Identity();
  track.box.size = box.sizes().array() + map_.resolution();
}

// One view's objects and how they matched the active tracks, built up by the stages of integrate.
struct SceneModel::ViewMatch {
  std::vector<VoxelSet> object_voxels;     // per object
  std::vector<double> known_free_before;   // per object: share of its voxels the map had seen free
  const ViewEvidence* evidence = nullptr;  // what this view saw, cell by cell
  std::vector<std::size_t> active;         // the active tracks (indices into tracks_)
  std::vector<PlaceEvidence> place;        // per active track: what this view saw where it was
  std::vector<long> object_track;          // per object: index into `active`, or -1
  std::vector<Sighting> sighting;          // per active track
  // Where the robot's own actions of this view took objects from: a sorted track's place, or an isolated one's
  // old place (a piece of that object left behind, segmented apart, vanishes with it).
  std::vector<std::pair<int, Eigen::Vector3d>> acted_from;
  Eigen::Vector3d sensor_origin = Eigen::Vector3d::Zero();  // where this view was taken from
};

namespace {

UnexpectedChange unexpected_change(const Track& t, uint64_t cycle, const Eigen::Vector3d& was_at) {
  UnexpectedChange change;
  change.track_id = t.id;
  change.kind = t.status == TrackStatus::moved ? ChangeKind::moved : ChangeKind::vanished;
  change.cycle = cycle;
  change.from = was_at;
  change.description = "track " + std::to_string(t.id) + " " + to_string(t.status) + " without an action from " +
                       format_point(was_at);
  if (t.status == TrackStatus::moved) {
    change.to = t.position;
    change.description += " to " + format_point(t.position);
  }
  return change;
}

UnexpectedChange appeared_change(const Track& t, uint64_t cycle, double known_free_before) {
  UnexpectedChange change;
  change.track_id = t.id;
  change.kind = ChangeKind::appeared;
  change.cycle = cycle;
  change.from = t.position;
  char share[16];
  std::snprintf(share, sizeof share, "%.0f", 100.0 * known_free_before);
  change.description = "track " + std::to_string(t.id) + " appeared without an action at " +
                       format_point(t.position) + ", where the map had seen " + share + " % of it free";
  return change;
}

// The track the robot acted on nearest to a vanished one (within the gate, in the table plane), or 0.
int acted_on_beside(const UnexpectedChange& c, const std::vector<std::pair<int, Eigen::Vector3d>>& acted_from,
                    double gate_distance) {
  int with = 0;
  double nearest = gate_distance;
  if (c.kind != ChangeKind::vanished) return 0;
  for (const auto& [id, at] : acted_from) {
    const double d = (at - c.from).head<2>().norm();
    if (id != c.track_id && d <= nearest) {
      nearest = d;
      with = id;
    }
  }
  return with;
}

}  // namespace

IntegrationResult SceneModel::integrate(const Observation& observation) {
  const Clock::time_point start = Clock::now();
  validate_observation(observation, class_count_, parameters_.probability_sum_tolerance);
  if (class_count_ == 0 && !observation.objects.empty())
    class_count_ = static_cast<int>(observation.objects.front().class_probabilities.size());
  IntegrationResult result;
  result.cycle = ++cycle_;
  changes_.clear();
  ViewMatch view;
  view.sensor_origin = observation.sensor_origin;
  observe(observation, view, result);
  match_at_place(observation, view);
  refind_elsewhere(observation, view);
  update_tracks(observation, view, result);
  explain_vanished_beside_actions(view);
  create_tracks(observation, view, result);
  result.milliseconds = milliseconds_since(start);
  return result;
}

// The objects' voxels (and how much of them the map had seen free), the view into the map, and the active tracks
// with what this view saw where each of them was.
void SceneModel::observe(const Observation& observation, ViewMatch& view, IntegrationResult& result) {
  const std::size_t n_objects = observation.objects.size();
  view.object_voxels.resize(n_objects);
  view.known_free_before.assign(n_objects, 0.0);
  for (std::size_t o = 0; o < n_objects; ++o) {
    view.object_voxels[o] = voxels_of(observation, observation.objects[o]);
    view.known_free_before[o] = map_.free_share(view.object_voxels[o]);
  }
  const Clock::time_point map_start = Clock::now();
  view.evidence = &map_.insert(observation.points, observation.sensor_origin);
  result.map_milliseconds = milliseconds_since(map_start);
  result.free_cells = view.evidence->free_cells();
  result.occupied_cells = view.evidence->occupied_cells();
  for (std::size_t o = 0; o < n_objects; ++o) map_.mark_segmented(view.object_voxels[o]);
  result.track_of_object.assign(n_objects, 0);
  for (std::size_t i = 0; i < tracks_.size(); ++i) {
    if (!is_active(tracks_[i].status)) continue;
    view.active.push_back(i);
    view.place.push_back(judge_place(tracks_[i].voxels, *view.evidence, parameters_.min_observed_fraction,
                                     parameters_.free_fraction, parameters_.min_free_share));
  }
  view.object_track.assign(n_objects, -1);
  view.sighting.assign(view.active.size(), Sighting::none);
}

// 1. Objects where a track is: by voxel overlap and centroid distance. A place seen (mostly) empty still matches an
// object that shares voxels with it: rays grazing an object's sides carve voxels that another viewpoint saw as its
// surface, and the shared voxels prove it is there. Without overlap, such a track is only re-found by appearance
// (step 2), so that a neighbour cannot take over the track of an object that left.
void SceneModel::match_at_place(const Observation& observation, ViewMatch& view) const {
  std::vector<AssociationCandidate> candidates;
  for (std::size_t o = 0; o < view.object_voxels.size(); ++o) {
    const VoxelSet& voxels = view.object_voxels[o];
    if (voxels.empty()) continue;
    for (std::size_t a = 0; a < view.active.size(); ++a) {
      const Track& t = tracks_[view.active[a]];
      if (view.place[a] == PlaceEvidence::empty && overlap_share(voxels, t.voxels) < parameters_.min_overlap)
        continue;
      const auto cost = placement_cost(voxels, observation.objects[o].centroid, t.voxels, t.position,
                                       parameters_.gate_distance, parameters_.min_overlap);
      if (cost) candidates.push_back({o, a, *cost});
    }
  }
  for (const auto& [o, a] : assign_greedy(std::move(candidates))) {
    view.object_track[o] = static_cast<long>(a);
    const Track& t = tracks_[view.active[a]];
    view.sighting[a] = Sighting::at_place;
    if (t.expectation != Expectation::move) continue;
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    for (const auto& key : view.object_voxels[o]) centre += map_.centre_of(key);
    centre /= static_cast<double>(view.object_voxels[o].size());
    if ((centre - t.position).norm() > parameters_.move_distance) view.sighting[a] = Sighting::elsewhere;
  }
}

// 2. Tracks whose place was seen empty and that nothing matched there (nor were sorted off the table): look for them
// among the objects no track claimed, by size and class belief; more leniently for one the robot moved.
void SceneModel::refind_elsewhere(const Observation& observation, ViewMatch& view) const {
  std::vector<AssociationCandidate> candidates;
  for (std::size_t a = 0; a < view.active.size(); ++a) {
    const Track& t = tracks_[view.active[a]];
    if (view.place[a] != PlaceEvidence::empty || view.sighting[a] != Sighting::none ||
        t.expectation == Expectation::removal)
      continue;
    const double max_cost = t.expectation == Expectation::move ? parameters_.refind_max_cost_after_move
                                                                : parameters_.refind_max_cost;
    for (std::size_t o = 0; o < view.object_voxels.size(); ++o) {
      if (view.object_track[o] >= 0 || view.object_voxels[o].empty()) continue;
      const SegmentedObject& object = observation.objects[o];
      const auto cost = appearance_cost(object.box.size, object.class_probabilities, t.box.size, t.belief, max_cost);
      if (cost) candidates.push_back({o, a, *cost});
    }
  }
  for (const auto& [o, a] : assign_greedy(std::move(candidates))) {
    view.object_track[o] = static_cast<long>(a);
    view.sighting[a] = Sighting::elsewhere;
  }
}

// 3. Update the matched tracks and move every active track through its status machine.
void SceneModel::update_tracks(const Observation& observation, ViewMatch& view, IntegrationResult& result) {
  std::vector<long> object_of_active(view.active.size(), -1);
  for (std::size_t o = 0; o < view.object_track.size(); ++o)
    if (view.object_track[o] >= 0) object_of_active[view.object_track[o]] = static_cast<long>(o);
  for (std::size_t a = 0; a < view.active.size(); ++a) {
    Track& t = tracks_[view.active[a]];
    const Eigen::Vector3d was_at = t.position;
    const Transition transition = next_status(t, view.place[a], view.sighting[a]);
    if (object_of_active[a] >= 0) {
      const std::size_t o = static_cast<std::size_t>(object_of_active[a]);
      update_sighted_track(t, observation.objects[o], view.object_voxels[o], view.sighting[a] == Sighting::elsewhere,
                           view);
      result.track_of_object[o] = t.id;
    }
    if (!transition.changed) continue;
    if (t.expectation == Expectation::move && transition.expectation == Expectation::none && !transition.unexpected)
      view.acted_from.emplace_back(t.id, was_at);  // the announced move was seen done
    t.status = transition.status;
    t.expectation = transition.expectation;
    t.history.push_back({cycle_, t.status, transition.note});
    if (transition.unexpected) changes_.push_back(unexpected_change(t, cycle_, was_at));
  }
}

void SceneModel::update_sighted_track(Track& t, const SegmentedObject& object, const VoxelSet& voxels,
                                      bool elsewhere, const ViewMatch& view) {
  if (elsewhere) {
    place_voxels(t, voxels);  // a new place: the old voxels say nothing about it
    t.placements++;
    if (t.restart_belief) t.belief = ClassBelief();
    t.restart_belief = false;
  } else {
    // Same place: keep what earlier views saw of it, minus what this view saw through.
    VoxelSet kept;
    kept.reserve(t.voxels.size());
    for (const auto& key : t.voxels)
      if (view.evidence->at(key) != CellEvidence::free) kept.push_back(key);
    place_voxels(t, unite(kept, voxels));
  }
  fuse_view(t, object, view.sensor_origin);
  t.last_confidence = object.confidence;
  t.last_seen_cycle = cycle_;
}

// The view's evidence about the track: new unless the track was seen from about the same place before without
// having moved since (SceneParameters::viewpoint_resolution).
void SceneModel::fuse_view(Track& t, const SegmentedObject& object, const Eigen::Vector3d& sensor_origin) const {
  const double r = parameters_.viewpoint_resolution;
  if (r <= 0) return t.belief.fuse(object.class_probabilities, parameters_.probability_floor);
  const auto cell = [&](int axis) {
    return static_cast<std::uint64_t>(static_cast<std::int64_t>(std::floor(sensor_origin(axis) / r)));
  };
  const std::uint64_t key = (cell(0) * 73856093ULL) ^ (cell(1) * 19349663ULL) ^ (cell(2) * 83492791ULL) ^
                            (static_cast<std::uint64_t>(t.placements) * 0x9E3779B97F4A7C15ULL);
  t.belief.fuse_view(object.class_probabilities, parameters_.probability_floor, key);
}

// A track that vanished beside one the robot took away (sorted or isolated) in this same view was a piece of that
// object (segmented apart from it), not a second object someone took away.
void SceneModel::explain_vanished_beside_actions(ViewMatch& view) {
  for (const Track& t : tracks_)
    if (t.status == TrackStatus::removed && !t.history.empty() && t.history.back().cycle == cycle_)
      view.acted_from.emplace_back(t.id, t.position);
  for (auto c = changes_.begin(); c != changes_.end();) {
    const int with = acted_on_beside(*c, view.acted_from, parameters_.gate_distance);
    if (!with) {
      ++c;
      continue;
    }
    Track& t = *find_track(c->track_id);
    t.status = TrackStatus::removed;
    t.history.push_back({cycle_, TrackStatus::removed,
                         "gone with track " + std::to_string(with) + ", which the robot took from beside it"});
    c = changes_.erase(c);
  }
}

// 4. Objects nobody claimed are new tracks. One standing where the map had seen free space appeared without an
// action, unless the robot moved an object in the last two views (the new one may be it, or a piece of it, not
// re-found).
void SceneModel::create_tracks(const Observation& observation, ViewMatch& view, IntegrationResult& result) {
  bool moved_recently = false;
  for (const Track& t : tracks_)
    if (t.move_announced_cycle > 0 && cycle_ - t.move_announced_cycle <= 2) moved_recently = true;
  for (std::size_t o = 0; o < view.object_voxels.size(); ++o) {
    if (view.object_track[o] >= 0 || view.object_voxels[o].empty()) continue;
    const SegmentedObject& object = observation.objects[o];
    const bool appeared = cycle_ > 1 && !moved_recently &&
                          view.known_free_before[o] >= parameters_.appear_free_share &&
                          view.object_voxels[o].size() >= static_cast<std::size_t>(parameters_.appear_min_voxels);
    Track t;
    t.id = next_id_++;
    place_voxels(t, std::move(view.object_voxels[o]));
    fuse_view(t, object, view.sensor_origin);
    t.last_confidence = object.confidence;
    t.first_seen_cycle = t.last_seen_cycle = cycle_;
    t.history.push_back({cycle_, TrackStatus::present, "first seen"});
    result.track_of_object[o] = t.id;
    result.created.push_back(t.id);
    if (appeared) changes_.push_back(appeared_change(t, cycle_, view.known_free_before[o]));
    tracks_.push_back(std::move(t));
  }
}

}  // namespace gpipm::scene
