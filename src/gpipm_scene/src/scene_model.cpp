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

void SceneModel::expect_move(int track_id) {
  Track& t = active_track(track_id, "expect_move");
  t.expectation = Expectation::move;
  t.status = TrackStatus::investigating;
  t.move_announced_cycle = cycle_;
  t.history.push_back({cycle_, t.status, "move announced (isolate)"});
}

void SceneModel::clear_expectation(int track_id) {
  Track& t = active_track(track_id, "clear_expectation");
  t.expectation = Expectation::none;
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

IntegrationResult SceneModel::integrate(const Observation& observation) {
  const Clock::time_point start = Clock::now();
  validate_observation(observation, class_count_, parameters_.probability_sum_tolerance);
  if (class_count_ == 0 && !observation.objects.empty())
    class_count_ = static_cast<int>(observation.objects.front().class_probabilities.size());

  IntegrationResult result;
  result.cycle = ++cycle_;
  changes_.clear();
  const std::size_t n_objects = observation.objects.size();
  std::vector<VoxelSet> object_voxels(n_objects);
  std::vector<double> known_free_before(n_objects, 0.0);  // share of each object's voxels the map had seen free
  for (std::size_t o = 0; o < n_objects; ++o) {
    object_voxels[o] = voxels_of(observation, observation.objects[o]);
    known_free_before[o] = map_.free_share(object_voxels[o]);
  }
  const Clock::time_point map_start = Clock::now();
  const ViewEvidence& view = map_.insert(observation.points, observation.sensor_origin);
  result.map_milliseconds = milliseconds_since(map_start);
  result.free_cells = view.free_cells();
  result.occupied_cells = view.occupied_cells();
  for (std::size_t o = 0; o < n_objects; ++o) map_.mark_segmented(object_voxels[o]);
  result.track_of_object.assign(n_objects, 0);

  // The active tracks and what this view saw where each of them was.
  std::vector<std::size_t> active;
  std::vector<PlaceEvidence> place;
  for (std::size_t i = 0; i < tracks_.size(); ++i) {
    if (!is_active(tracks_[i].status)) continue;
    active.push_back(i);
    place.push_back(judge_place(tracks_[i].voxels, view, parameters_.min_observed_fraction, parameters_.free_fraction,
                                parameters_.min_free_share));
  }

  // 1. Objects where a track is: by voxel overlap and centroid distance. A place seen (mostly) empty still
  // matches an object that shares voxels with it: rays grazing an object's sides carve voxels that another
  // viewpoint saw as its surface, and the shared voxels prove it is there. Without overlap, such a track is only
  // re-found by appearance (step 2), so that a neighbour cannot take over the track of an object that left.
  std::vector<AssociationCandidate> candidates;
  for (std::size_t o = 0; o < n_objects; ++o) {
    if (object_voxels[o].empty()) continue;
    for (std::size_t a = 0; a < active.size(); ++a) {
      const Track& t = tracks_[active[a]];
      if (place[a] == PlaceEvidence::empty && overlap_share(object_voxels[o], t.voxels) < parameters_.min_overlap)
        continue;
      const auto cost = placement_cost(object_voxels[o], observation.objects[o].centroid, t.voxels, t.position,
                                       parameters_.gate_distance, parameters_.min_overlap);
      if (cost) candidates.push_back({o, a, *cost});
    }
  }
  std::vector<long> object_track(n_objects, -1);  // index into `active`
  std::vector<Sighting> sighting(active.size(), Sighting::none);
  for (const auto& [o, a] : assign_greedy(std::move(candidates))) {
    object_track[o] = static_cast<long>(a);
    const Track& t = tracks_[active[a]];
    sighting[a] = Sighting::at_place;
    if (t.expectation == Expectation::move) {
      Eigen::Vector3d centre = Eigen::Vector3d::Zero();
      for (const auto& key : object_voxels[o]) centre += map_.centre_of(key);
      centre /= static_cast<double>(object_voxels[o].size());
      if ((centre - t.position).norm() > parameters_.move_distance) sighting[a] = Sighting::elsewhere;
    }
  }

  // 2. Tracks whose place was seen empty and that nothing matched there (nor were sorted off the table): look for
  // them among the objects no track claimed, by size and class belief; more leniently for one the robot moved.
  candidates.clear();
  for (std::size_t a = 0; a < active.size(); ++a) {
    const Track& t = tracks_[active[a]];
    if (place[a] != PlaceEvidence::empty || sighting[a] != Sighting::none || t.expectation == Expectation::removal)
      continue;
    const double max_cost = t.expectation == Expectation::move ? parameters_.refind_max_cost_after_move
                                                                : parameters_.refind_max_cost;
    for (std::size_t o = 0; o < n_objects; ++o) {
      if (object_track[o] >= 0 || object_voxels[o].empty()) continue;
      const SegmentedObject& object = observation.objects[o];
      const auto cost = appearance_cost(object.box.size, object.class_probabilities, t.box.size, t.belief, max_cost);
      if (cost) candidates.push_back({o, a, *cost});
    }
  }
  for (const auto& [o, a] : assign_greedy(std::move(candidates))) {
    object_track[o] = static_cast<long>(a);
    sighting[a] = Sighting::elsewhere;
  }

  // 3. Update the matched tracks and move every active track through its status machine.
  std::vector<long> object_of_active(active.size(), -1);
  // Where the robot's own actions of this view took objects from: a sorted track's place, or an isolated one's
  // old place (a piece of that object left behind, segmented apart, vanishes with it).
  std::vector<std::pair<int, Eigen::Vector3d>> acted_from;
  for (std::size_t o = 0; o < n_objects; ++o)
    if (object_track[o] >= 0) object_of_active[object_track[o]] = static_cast<long>(o);
  for (std::size_t a = 0; a < active.size(); ++a) {
    Track& t = tracks_[active[a]];
    const Eigen::Vector3d was_at = t.position;
    const Transition transition = next_status(t, place[a], sighting[a]);
    if (object_of_active[a] >= 0) {
      const std::size_t o = static_cast<std::size_t>(object_of_active[a]);
      const SegmentedObject& object = observation.objects[o];
      if (sighting[a] == Sighting::elsewhere) {
        place_voxels(t, object_voxels[o]);  // a new place: the old voxels say nothing about it
      } else {
        // Same place: keep what earlier views saw of it, minus what this view saw through.
        VoxelSet kept;
        kept.reserve(t.voxels.size());
        for (const auto& key : t.voxels)
          if (view.at(key) != CellEvidence::free) kept.push_back(key);
        place_voxels(t, unite(kept, object_voxels[o]));
      }
      t.belief.fuse(object.class_probabilities, parameters_.probability_floor);
      t.last_confidence = object.confidence;
      t.last_seen_cycle = cycle_;
      result.track_of_object[o] = t.id;
    }
    if (!transition.changed) continue;
    if (t.expectation == Expectation::move && transition.expectation == Expectation::none && !transition.unexpected)
      acted_from.emplace_back(t.id, was_at);  // the announced move was seen done
    t.status = transition.status;
    t.expectation = transition.expectation;
    t.history.push_back({cycle_, t.status, transition.note});
    if (!transition.unexpected) continue;
    UnexpectedChange change;
    change.track_id = t.id;
    change.kind = t.status == TrackStatus::moved ? ChangeKind::moved : ChangeKind::vanished;
    change.cycle = cycle_;
    change.from = was_at;
    change.description = "track " + std::to_string(t.id) + " " + to_string(t.status) + " without an action from " +
                         format_point(was_at);
    if (t.status == TrackStatus::moved) {
      change.to = t.position;
      change.description += " to " + format_point(t.position);
    }
    changes_.push_back(std::move(change));
  }

  // A track that vanished beside one the robot took away (sorted or isolated) in this same view was a piece of that
  // object (segmented apart from it), not a second object someone took away.
  for (const Track& t : tracks_)
    if (t.status == TrackStatus::removed && !t.history.empty() && t.history.back().cycle == cycle_)
      acted_from.emplace_back(t.id, t.position);
  for (auto c = changes_.begin(); c != changes_.end();) {
    int with = 0;  // the nearest track the robot acted on within the gate
    double nearest = parameters_.gate_distance;
    if (c->kind == ChangeKind::vanished)
      for (const auto& [id, at] : acted_from) {
        const double d = (at - c->from).head<2>().norm();
        if (id != c->track_id && d <= nearest) {
          nearest = d;
          with = id;
        }
      }
    if (!with) {
      ++c;
      continue;
    }
    Track& t = *find_track(c->track_id);
    t.status = TrackStatus::removed;
    t.history.push_back({cycle_, TrackStatus::removed, "gone with track " + std::to_string(with) + ", which the robot took from beside it"});
    c = changes_.erase(c);
  }

  // 4. Objects nobody claimed are new tracks. One standing where the map had seen free space appeared without an
  // action, unless the robot moved an object in the last two views (the new one may be it, or a piece of it, not
  // re-found).
  bool moved_recently = false;
  for (const Track& t : tracks_)
    if (t.move_announced_cycle > 0 && cycle_ - t.move_announced_cycle <= 2) moved_recently = true;
  for (std::size_t o = 0; o < n_objects; ++o) {
    if (object_track[o] >= 0 || object_voxels[o].empty()) continue;
    const SegmentedObject& object = observation.objects[o];
    const bool appeared = cycle_ > 1 && !moved_recently &&
                          known_free_before[o] >= parameters_.appear_free_share &&
                          object_voxels[o].size() >= static_cast<std::size_t>(parameters_.appear_min_voxels);
    Track t;
    t.id = next_id_++;
    place_voxels(t, std::move(object_voxels[o]));
    t.belief.fuse(object.class_probabilities, parameters_.probability_floor);
    t.last_confidence = object.confidence;
    t.first_seen_cycle = t.last_seen_cycle = cycle_;
    t.history.push_back({cycle_, TrackStatus::present, "first seen"});
    result.track_of_object[o] = t.id;
    result.created.push_back(t.id);
    if (appeared) {
      UnexpectedChange change;
      change.track_id = t.id;
      change.kind = ChangeKind::appeared;
      change.cycle = cycle_;
      change.from = t.position;
      char share[16];
      std::snprintf(share, sizeof share, "%.0f", 100.0 * known_free_before[o]);
      change.description = "track " + std::to_string(t.id) + " appeared without an action at " +
                           format_point(t.position) + ", where the map had seen " + share + " % of it free";
      changes_.push_back(std::move(change));
    }
    tracks_.push_back(std::move(t));
  }
  result.milliseconds = milliseconds_since(start);
  return result;
}

}  // namespace gpipm::scene
