// The scene model on rendered gpipm_sim worlds, segmented by ground-truth object ids: tracks, fusion across
// views, announced and unannounced changes, occlusion, saving.
#include <gtest/gtest.h>

#include <octomap/OcTree.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>

#include "gpipm_scene/scene_model.hpp"
#include "gpipm_sim/sim_operator.hpp"
#include "gpipm_sim/world_generator.hpp"
#include "sim_views.hpp"

using namespace gpipm;
using namespace gpipm::scene;
using gpipm::scene::sim_views::observe;

namespace {

// A classifier that knows the category, 0.7 sure, over the simulator's categories (so re-finding by belief works).
std::vector<double> by_category(const sim::WorldObject& object) {
  const auto& categories = sim::model_categories();
  const std::size_t k = categories.size();
  std::vector<double> p(k, 0.3 / static_cast<double>(k - 1));
  for (std::size_t c = 0; c < k; ++c)
    if (categories[c] == object.model.category) p[c] = 0.7;
  return p;
}

double xy_distance(const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return (a - b).head<2>().norm(); }

// The track each visible world object was associated with in this view.
std::map<int, int> tracks_by_object(const sim_views::SimView& view, const IntegrationResult& r) {
  std::map<int, int> out;
  for (const auto& [id, index] : view.object_of_id) out[id] = r.track_of_object[index];
  return out;
}

// The operator isolates the object; the spot it picks is random and may be outside the camera's view, so the
// operator's seed is chosen so that the object stays in view (the test is about the model, not the camera).
sim::ActionResult move_in_view(sim::World& world, sim::RgbdCamera& camera, int object_id) {
  for (uint64_t seed = 1; seed <= 30; ++seed) {
    sim::World trial = world;
    sim::SimOperator op(seed);
    const sim::ActionResult r = op.apply(trial, sim::Action::move(object_id));
    if (!r.accepted) continue;
    if (observe(trial, camera).object_of_id.count(object_id)) {
      world = std::move(trial);
      return r;
    }
  }
  ADD_FAILURE() << "no operator seed keeps object " << object_id << " in view";
  return {};
}

struct Scene {
  sim::World world;
  sim::RgbdCamera camera;
  SceneModel model;
  explicit Scene(uint64_t seed, int objects, SceneParameters parameters = {})
      : world(sim::generate_world(seed, objects)), model(parameters) {
    sim::prepare(world);
  }
  std::pair<sim_views::SimView, IntegrationResult> look(const sim_views::Classifier& classify = by_category) {
    sim_views::SimView view = observe(world, camera, classify);
    IntegrationResult r = model.integrate(view.observation);
    return {std::move(view), std::move(r)};
  }
};

}  // namespace

TEST(SceneModel, CreatesOneTrackPerObject) {
  Scene scene(11, 6);
  const auto [view, r] = scene.look();
  EXPECT_EQ(r.cycle, 1u);
  ASSERT_GE(view.object_of_id.size(), 5u) << "the default camera should see most objects";
  EXPECT_EQ(r.created.size(), view.object_of_id.size());
  EXPECT_EQ(scene.model.tracks().size(), view.object_of_id.size());
  std::set<int> ids;
  for (const auto& [object_id, track_id] : tracks_by_object(view, r)) {
    ASSERT_NE(track_id, 0);
    ids.insert(track_id);
    const Track& t = scene.model.track(track_id);
    EXPECT_EQ(t.status, TrackStatus::present);
    EXPECT_EQ(t.views(), 1);
    EXPECT_GT(t.voxels.size(), 20u);
    // The track sits on the object (the model frame's origin is its base centre).
    EXPECT_LT(xy_distance(t.position, scene.world.find(object_id)->pose.translation()), 0.06) << "object " << object_id;
    EXPECT_GT(t.position.z(), scene.world.table.height);
  }
  EXPECT_EQ(ids.size(), view.object_of_id.size());
  EXPECT_TRUE(scene.model.unexpected_changes().empty());
}

TEST(SceneModel, TwoViewpointsKeepOneTrackAndFuseTheBelief) {
  Scene scene(12, 5);
  const auto [first, r1] = scene.look(sim_views::sixty_forty);
  scene.camera.set_pose(sim::default_camera_pose(scene.world.table, 0.9, 55.0, 30.0));
  const auto [second, r2] = scene.look(sim_views::sixty_forty);
  EXPECT_TRUE(r2.created.empty()) << r2.created.size() << " new tracks from the second viewpoint";
  const auto before = tracks_by_object(first, r1), after = tracks_by_object(second, r2);
  int both = 0;
  for (const auto& [object_id, track_id] : after) {
    if (!before.count(object_id)) continue;
    ++both;
    EXPECT_EQ(track_id, before.at(object_id)) << "object " << object_id;
    const Track& t = scene.model.track(track_id);
    EXPECT_EQ(t.views(), 2);
    EXPECT_NEAR(t.belief.probabilities()[0], 0.36 / 0.52, 1e-9);
    EXPECT_GT(t.belief.confidence(), 0.6);  // more confident than either view
  }
  EXPECT_GE(both, 4);
  EXPECT_TRUE(scene.model.unexpected_changes().empty());
  for (const Track& t : scene.model.tracks()) {
    EXPECT_EQ(t.status, TrackStatus::present) << "track " << t.id;
  }
}

TEST(SceneModel, TheSameViewpointAgainIsNotNewEvidence) {
  Scene scene(12, 5);
  const auto [first, r1] = scene.look(sim_views::sixty_forty);
  const auto [again, r2] = scene.look(sim_views::sixty_forty);  // nothing moved, the camera neither
  for (const auto& [object_id, track_id] : tracks_by_object(again, r2)) {
    const Track& t = scene.model.track(track_id);
    EXPECT_EQ(t.views(), 2);
    EXPECT_EQ(t.belief.distinct_views(), 1) << "object " << object_id;
    EXPECT_NEAR(t.belief.confidence(), 0.6, 1e-9) << "object " << object_id;  // not 0.69: one view's worth
  }
  // The plain product over every view, as before the viewpoint rule.
  SceneParameters every_view;
  every_view.viewpoint_resolution = 0;
  Scene plain(12, 5, every_view);
  plain.look(sim_views::sixty_forty);
  const auto [second, r3] = plain.look(sim_views::sixty_forty);
  for (const auto& [object_id, track_id] : tracks_by_object(second, r3))
    EXPECT_NEAR(plain.model.track(track_id).belief.confidence(), 0.36 / 0.52, 1e-9) << "object " << object_id;
}

TEST(SceneModel, SortedObjectIsRemovedOnceItsVoxelsAreSeenFree) {
  Scene scene(13, 6);
  const auto [view, r] = scene.look();
  const auto tracks = tracks_by_object(view, r);
  const int object_id = tracks.begin()->first, track_id = tracks.begin()->second;
  scene.model.expect_removal(track_id);
  EXPECT_EQ(scene.model.track(track_id).expectation, Expectation::removal);
  sim::SimOperator op(1);
  ASSERT_TRUE(op.apply(scene.world, sim::Action::remove(object_id, "bin")).accepted);
  const auto [view2, r2] = scene.look();
  const Track& t = scene.model.track(track_id);
  EXPECT_EQ(t.status, TrackStatus::removed);
  EXPECT_EQ(t.expectation, Expectation::none);
  EXPECT_EQ(t.history.back().cycle, 2u);
  EXPECT_TRUE(scene.model.unexpected_changes().empty());  // the robot caused it
  EXPECT_TRUE(r2.created.empty());
  for (const Track& other : scene.model.tracks()) {
    if (other.id == track_id) continue;
    EXPECT_EQ(other.status, TrackStatus::present) << "track " << other.id;
  }
  // A removed track takes no more actions.
  EXPECT_THROW(scene.model.expect_removal(track_id), std::invalid_argument);
}

TEST(SceneModel, UnannouncedRemovalIsReportedAsVanished) {
  Scene scene(13, 6);
  const auto [view, r] = scene.look();
  const auto tracks = tracks_by_object(view, r);
  const int object_id = tracks.begin()->first, track_id = tracks.begin()->second;
  sim::SimOperator op(1);
  ASSERT_TRUE(op.apply(scene.world, sim::Action::remove(object_id, "bin")).accepted);
  scene.look();
  EXPECT_EQ(scene.model.track(track_id).status, TrackStatus::vanished);
  ASSERT_EQ(scene.model.unexpected_changes().size(), 1u);
  const UnexpectedChange& change = scene.model.unexpected_changes()[0];
  EXPECT_EQ(change.track_id, track_id);
  EXPECT_EQ(change.kind, ChangeKind::vanished);
  EXPECT_FALSE(change.to.has_value());
  EXPECT_NE(change.description.find("vanished without an action"), std::string::npos) << change.description;
}

TEST(SceneModel, UnannouncedMoveIsReportedAsAnUnexpectedChange) {
  Scene scene(14, 6);
  const auto [view, r] = scene.look();
  const auto tracks = tracks_by_object(view, r);
  const int object_id = tracks.begin()->first, track_id = tracks.begin()->second;
  const std::size_t n_tracks = scene.model.tracks().size();
  const sim::ActionResult moved = move_in_view(scene.world, scene.camera, object_id);  // nobody told the model
  ASSERT_TRUE(moved.accepted) << moved.reason;
  const auto [view2, r2] = scene.look();
  ASSERT_TRUE(view2.object_of_id.count(object_id)) << "the moved object should be in view";
  ASSERT_EQ(scene.model.unexpected_changes().size(), 1u);
  const UnexpectedChange& change = scene.model.unexpected_changes()[0];
  EXPECT_EQ(change.track_id, track_id);
  EXPECT_EQ(change.kind, ChangeKind::moved);
  ASSERT_TRUE(change.to.has_value());
  // The track sits at the centroid of what the camera sees of the object, and the operator also turned it: up to
  // the association gate from the model's origin.
  EXPECT_LT(xy_distance(*change.to, moved.new_pose->translation()), SceneParameters{}.gate_distance);
  EXPECT_GT(xy_distance(change.from, *change.to), 0.05);
  std::printf("reported: %s\n", change.description.c_str());
  const Track& t = scene.model.track(track_id);
  EXPECT_EQ(t.status, TrackStatus::moved);
  EXPECT_EQ(t.views(), 2);
  EXPECT_EQ(r2.track_of_object[view2.object_of_id.at(object_id)], track_id);
  EXPECT_EQ(scene.model.tracks().size(), n_tracks);  // no new track for it
}

TEST(SceneModel, AnObjectPutWhereTheMapSawFreeSpaceIsReportedAsAppeared) {
  Scene scene(16, 6);
  const auto [view, r] = scene.look();
  ASSERT_FALSE(r.created.empty());
  // The first view has been taken without one of the objects it would have seen; then it is put back.
  Scene without(16, 6);
  const auto seen = tracks_by_object(view, r);
  const int object_id = seen.rbegin()->first;
  const auto it = std::find_if(without.world.objects.begin(), without.world.objects.end(),
                               [&](const sim::WorldObject& o) { return o.id == object_id; });
  ASSERT_NE(it, without.world.objects.end());
  const sim::WorldObject put_back = *it;
  without.world.objects.erase(it);
  without.look();
  EXPECT_TRUE(without.model.unexpected_changes().empty());
  without.world.objects.push_back(put_back);
  const auto [view2, r2] = without.look();
  ASSERT_TRUE(view2.object_of_id.count(object_id));
  const int track_id = r2.track_of_object[view2.object_of_id.at(object_id)];
  ASSERT_EQ(without.model.unexpected_changes().size(), 1u);
  const UnexpectedChange& change = without.model.unexpected_changes()[0];
  EXPECT_EQ(change.track_id, track_id);
  EXPECT_EQ(change.kind, ChangeKind::appeared);
  EXPECT_LT(xy_distance(change.from, put_back.pose.translation()), 0.06);
  EXPECT_NE(change.description.find("appeared without an action"), std::string::npos) << change.description;
  // Looking again at the unchanged table reports nothing.
  without.look();
  EXPECT_TRUE(without.model.unexpected_changes().empty());
}

TEST(SceneModel, AnnouncedMoveKeepsTheTrackAndItsBelief) {
  Scene scene(15, 6);
  const auto [view, r] = scene.look();
  const auto tracks = tracks_by_object(view, r);
  const int object_id = tracks.begin()->first, track_id = tracks.begin()->second;
  const std::vector<double> belief_before = scene.model.track(track_id).belief.probabilities();
  scene.model.expect_move(track_id);
  EXPECT_EQ(scene.model.track(track_id).status, TrackStatus::investigating);
  const sim::ActionResult moved = move_in_view(scene.world, scene.camera, object_id);
  ASSERT_TRUE(moved.accepted) << moved.reason;
  const auto [view2, r2] = scene.look();
  ASSERT_TRUE(view2.object_of_id.count(object_id));
  EXPECT_EQ(r2.track_of_object[view2.object_of_id.at(object_id)], track_id);
  EXPECT_TRUE(r2.created.empty());
  EXPECT_TRUE(scene.model.unexpected_changes().empty());
  const Track& t = scene.model.track(track_id);
  EXPECT_EQ(t.status, TrackStatus::present);
  EXPECT_EQ(t.expectation, Expectation::none);
  EXPECT_EQ(t.views(), 2);
  EXPECT_GT(t.belief.confidence(), belief_before[t.belief.most_likely()]);  // the new view was fused in
  EXPECT_LT(xy_distance(t.position, moved.new_pose->translation()), 0.06);
}

TEST(SceneModel, AMoveOfAMergedSegmentRestartsItsBeliefAtTheNewPlace) {
  Scene scene(15, 6);
  const auto [view, r] = scene.look();
  const auto tracks = tracks_by_object(view, r);
  const int object_id = tracks.begin()->first, track_id = tracks.begin()->second;
  scene.model.expect_move(track_id, true);  // its segment held a neighbour too: those views are not its own
  ASSERT_TRUE(move_in_view(scene.world, scene.camera, object_id).accepted);
  const auto [view2, r2] = scene.look();
  ASSERT_EQ(r2.track_of_object[view2.object_of_id.at(object_id)], track_id);
  const Track& t = scene.model.track(track_id);
  EXPECT_EQ(t.views(), 1);  // only the view at the new place
  EXPECT_EQ(t.status, TrackStatus::present);
}

TEST(SceneModel, AnnouncedMoveReFindsTheObjectThoughItLooksDifferent) {
  // Re-finding by appearance is made strict here, so the moved object (turned, seen from another side) does not
  // pass it. After an announced move it must still be taken for the track, not start a new one and leave the old
  // track behind as a track of nothing; an unannounced move under the same strictness starts a new track.
  SceneParameters strict;
  strict.refind_max_cost = 1e-3;
  for (const bool announced : {true, false}) {
    SCOPED_TRACE(announced ? "announced" : "unannounced");
    sim::World world = sim::generate_world(15, 6);
    sim::prepare(world);
    sim::RgbdCamera camera;
    SceneModel model(strict);
    const auto view = observe(world, camera, by_category);
    const IntegrationResult r = model.integrate(view.observation);
    const auto tracks = tracks_by_object(view, r);
    const int object_id = tracks.begin()->first, track_id = tracks.begin()->second;
    if (announced) model.expect_move(track_id);
    const sim::ActionResult moved = move_in_view(world, camera, object_id);
    ASSERT_TRUE(moved.accepted) << moved.reason;
    const auto view2 = observe(world, camera, by_category);
    const IntegrationResult r2 = model.integrate(view2.observation);
    ASSERT_TRUE(view2.object_of_id.count(object_id));
    const int found_as = r2.track_of_object[view2.object_of_id.at(object_id)];
    if (announced) {
      EXPECT_EQ(found_as, track_id);
      EXPECT_TRUE(r2.created.empty());
      EXPECT_EQ(model.track(track_id).status, TrackStatus::present);
      EXPECT_EQ(model.track(track_id).views(), 2);
    } else {
      EXPECT_NE(found_as, track_id);
      EXPECT_EQ(r2.created.size(), 1u);
    }
  }
}

namespace {

// A can behind a tall box (seen from the -y side), both on the default table.
sim::World occlusion_world() {
  sim::World world;
  sim::WorldObject wall;
  wall.id = 1;
  wall.model.category = "box";
  wall.model.parameters = {{"size_x", 0.2}, {"size_y", 0.05}, {"size_z", 0.24}};
  wall.pose.translation() = Eigen::Vector3d(0, -0.05, world.table.height);
  sim::WorldObject can;
  can.id = 2;
  can.model.category = "can";
  can.model.parameters = {{"radius", 0.03}, {"height", 0.08}};
  can.pose.translation() = Eigen::Vector3d(0, 0.08, world.table.height);
  world.objects = {wall, can};
  sim::prepare(world);
  return world;
}

}  // namespace

TEST(SceneModel, OccludedObjectStaysPresent) {
  sim::World world = occlusion_world();
  ASSERT_TRUE(sim::check_world(world).empty());
  sim::RgbdCamera above({}, sim::default_camera_pose(world.table, 0.9, 85.0));
  sim::RgbdCamera low({}, sim::default_camera_pose(world.table, 0.9, 12.0));
  SceneModel model;
  const auto first = observe(world, above, by_category);
  const IntegrationResult r1 = model.integrate(first.observation);
  ASSERT_EQ(first.object_of_id.size(), 2u);
  const int can_track = r1.track_of_object[first.object_of_id.at(2)];
  const auto hidden = observe(world, low, by_category);
  ASSERT_EQ(hidden.object_of_id.count(2), 0u) << "the can should be hidden behind the box";
  model.integrate(hidden.observation);
  EXPECT_EQ(model.track(can_track).status, TrackStatus::present);
  EXPECT_TRUE(model.unexpected_changes().empty());
  EXPECT_EQ(model.track(can_track).views(), 1);
  // The same check can fail: once the can is really gone and its place seen from above, it has vanished.
  world.objects.pop_back();
  model.integrate(observe(world, above, by_category).observation);
  EXPECT_EQ(model.track(can_track).status, TrackStatus::vanished);
  for (const auto& c : model.unexpected_changes()) std::printf("reported: %s\n", c.description.c_str());
  ASSERT_EQ(model.unexpected_changes().size(), 1u);
  EXPECT_EQ(model.unexpected_changes()[0].track_id, can_track);
}

TEST(SceneModel, SavesTheOctreeAsBt) {
  Scene scene(16, 5);
  const auto [view, r] = scene.look();
  const std::filesystem::path path = std::filesystem::temp_directory_path() / "gpipm_scene_test_scene.bt";
  scene.model.save(path.string());
  octomap::OcTree loaded(0.05);
  ASSERT_TRUE(loaded.readBinary(path.string()));
  EXPECT_DOUBLE_EQ(loaded.getResolution(), 0.01);
  EXPECT_GT(loaded.getNumLeafNodes(), 1000u);
  // Every track's voxels are occupied in the file.
  const Track& t = scene.model.tracks().front();
  std::size_t occupied = 0;
  for (const auto& key : t.voxels) {
    const octomap::OcTreeNode* node = loaded.search(key);
    occupied += node && loaded.isNodeOccupied(node);
  }
  EXPECT_EQ(occupied, t.voxels.size());
  std::filesystem::remove(path);
  EXPECT_THROW(scene.model.save("/nonexistent-dir/x.bt"), std::runtime_error);
}

TEST(SceneModel, ActionsOnUnknownTracksAreRefused) {
  SceneModel model;
  try {
    model.expect_move(42);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("no track with id 42"), std::string::npos) << e.what();
  }
  EXPECT_THROW(model.track(1), std::invalid_argument);
}

TEST(SceneModel, IntegratesA640x480ViewQuickly) {
  Scene scene(17, 8);
  std::vector<double> ms;
  for (int v = 0; v < 4; ++v) {
    scene.camera.set_pose(sim::default_camera_pose(scene.world.table, 0.9, 50.0, v % 2 ? 20.0 : 0.0));
    const auto [view, r] = scene.look();
    ms.push_back(r.milliseconds);
    std::printf("view %d: %zu points, integrate %.1f ms (octree insert %.1f ms), %zu free + %zu occupied voxels\n", v,
                view.observation.points.size(), r.milliseconds, r.map_milliseconds, r.free_cells, r.occupied_cells);
  }
  std::sort(ms.begin(), ms.end());
  // Requirement: well under 100 ms (bench/integrate_bench measures it quietly); a loose bound here, as other
  // builds may share the machine while the tests run.
  EXPECT_LT(ms[ms.size() / 2], 100.0);
}
