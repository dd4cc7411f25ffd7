// Evaluation worlds: the clutter options and presets put objects against, behind and at the edge of the camera's
// view; draw_world never gives up on a world for bad luck, but does for the caller's mistakes.
#include <gtest/gtest.h>

#include <cstdio>
#include <stdexcept>
#include <string>

#include "gpipm_sim/stable_poses.hpp"
#include "gpipm_sim/world_clutter.hpp"
#include "gpipm_sim/world_draw.hpp"
#include "gpipm_sim/world_presets.hpp"
#include "gpipm_sim/world_yaml.hpp"
#include "test_data.hpp"

using namespace gpipm::sim;

namespace {

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

CameraView evaluation_view() { return default_camera_view(Table{}, 0.9, 50, 0); }

CategoryMix every_category() {
  CategoryMix mix;
  for (const auto& c : model_categories()) mix[c] = 1.0;
  return mix;
}

// The world `gpipm sort evaluate --worlds 10 --seed 99` aborted on (world 7): 9 objects, the last a plate.
constexpr uint64_t kUnluckySeed = 783987;

struct Shares {
  int objects = 0;
  double touching = 0, occluded = 0, partly_in_view = 0, least_in_view = 1;
};

Shares shares_of(const WorldGeneratorOptions& options, int worlds) {
  Shares s;
  for (int w = 0; w < worlds; ++w) {
    const DrawnWorld drawn = draw_world(100 + static_cast<uint64_t>(w), 4 + w % 7, {}, options);
    EXPECT_TRUE(check_world(drawn.world).empty()) << "world " << w;
    for (const ObjectClutter& c : world_clutter(drawn.world, *options.view)) {
      ++s.objects;
      s.touching += c.nearest_gap < 0.01;
      s.occluded += c.unoccluded < 0.9;
      s.partly_in_view += c.in_view < 1.0;
      s.least_in_view = std::min(s.least_in_view, c.in_view);
    }
  }
  s.touching /= s.objects;
  s.occluded /= s.objects;
  s.partly_in_view /= s.objects;
  return s;
}

}  // namespace

TEST(VisibleFraction, CountsTheHullPointsInTheImage) {
  WorldObject object;
  object.id = 1;
  object.model = random_instance("box", 3);
  prepare(object);
  const CameraView view = evaluation_view();
  object.pose = resting_pose(*object.mesh, Eigen::Matrix3d::Identity(), 0.0, {0.0, 0.0}, Table{}.height);
  EXPECT_DOUBLE_EQ(view.visible_fraction(object), 1.0);
  EXPECT_TRUE(view.sees(object));
  object.pose = resting_pose(*object.mesh, Eigen::Matrix3d::Identity(), 0.0, {3.0, 0.0}, Table{}.height);
  EXPECT_DOUBLE_EQ(view.visible_fraction(object), 0.0);
  EXPECT_FALSE(view.sees(object));
  WorldObject unprepared;
  EXPECT_THROW(view.visible_fraction(unprepared), std::invalid_argument);
}

TEST(WorldPresets, BenignIsTheEvaluationWorldOfBefore) {
  WorldGeneratorOptions before;
  before.view = evaluation_view();
  const WorldGeneratorOptions benign = world_preset("benign");
  for (uint64_t seed = 1; seed <= 5; ++seed) {
    const World world = generate_world(seed, 8, every_category(), benign);
    EXPECT_EQ(world_to_yaml(world), world_to_yaml(generate_world(seed, 8, every_category(), before)));
    for (const auto& o : world.objects) EXPECT_TRUE(benign.view->sees(o)) << "seed " << seed << " object " << o.id;
  }
}

TEST(WorldPresets, ClutteredWorldsTouchHideAndLeaveTheView) {
  const Shares benign = shares_of(world_preset("benign"), 20);
  const Shares cluttered = shares_of(world_preset("cluttered"), 20);
  for (const auto& [name, s] : {std::pair{"benign", benign}, {"cluttered", cluttered}})
    std::printf("%s: %d objects, %.2f touching, %.2f occluded, %.2f partly in view\n", name, s.objects, s.touching,
                s.occluded, s.partly_in_view);
  EXPECT_EQ(benign.partly_in_view, 0.0) << "a benign world has every object whole in view";
  EXPECT_GT(cluttered.touching, 0.55) << "objects with a neighbour within 1 cm";
  EXPECT_GT(cluttered.touching, benign.touching + 0.1);
  EXPECT_GT(cluttered.occluded, 0.2) << "objects less than 90 % unoccluded";
  EXPECT_GT(cluttered.occluded, benign.occluded + 0.05);
  EXPECT_GT(cluttered.partly_in_view, 0.04) << "objects only partly in the image";
  EXPECT_GE(cluttered.least_in_view, world_preset("cluttered").min_visible_fraction);
}

TEST(WorldPresets, UnknownNamesAndMissingYcbAreErrors) {
  try {
    world_preset("messy");
    FAIL() << "an unknown preset was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_TRUE(contains(e.what(), "messy")) << e.what();
    for (const auto& name : world_preset_names()) EXPECT_TRUE(contains(e.what(), name)) << e.what();
  }
  EXPECT_THROW(world_preset("ycb"), std::invalid_argument);
  EXPECT_THROW(world_preset("cluttered_ycb", ""), std::invalid_argument);
  EXPECT_TRUE(contains(describe_world_options(world_preset("cluttered")), "behind 0.35"));
}

TEST(WorldPresets, YcbPresetsMixInScans) {
  if (!test::have_ycb()) GTEST_SKIP() << "no YCB meshes in " << test::ycb_dir();
  int scans = 0;
  for (uint64_t seed = 1; seed <= 3; ++seed) {
    const World world = draw_world(seed, 8, {}, world_preset("cluttered_ycb", test::ycb_dir())).world;
    for (const auto& o : world.objects) scans += !o.mesh_file.empty();
  }
  EXPECT_GT(scans, 3);
}

TEST(WorldGeneratorOptions, BadClutterOptionsNameTheOption) {
  WorldGeneratorOptions behind;
  behind.behind_fraction = 0.3;  // behind as which camera sees it?
  WorldGeneratorOptions share;
  share.partly_visible_share = 1.5;
  for (const auto& [options, name] : {std::pair{behind, "behind_fraction"}, {share, "partly_visible_share"}}) {
    try {
      generate_world(1, 3, {}, options);
      FAIL() << name;
    } catch (const WorldError& e) {
      EXPECT_TRUE(contains(e.what(), name)) << e.what();
    }
  }
}

TEST(DrawWorld, RecoversTheSeedTheEvaluationAbortedOn) {
  WorldGeneratorOptions options;
  options.view = evaluation_view();
  EXPECT_THROW(generate_world(kUnluckySeed, 9, every_category(), options), PlacementError);
  const DrawnWorld drawn = draw_world(kUnluckySeed, 9, every_category(), options);
  EXPECT_FALSE(drawn.world.objects.empty());
  EXPECT_TRUE(check_world(drawn.world).empty());
  EXPECT_TRUE(contains(drawn.note, std::to_string(kUnluckySeed))) << drawn.note;
  EXPECT_TRUE(contains(drawn.note, std::to_string(drawn.world.seed))) << drawn.note;
  for (const auto& o : drawn.world.objects) EXPECT_TRUE(options.view->sees(o));
}

TEST(DrawWorld, AWorldThatPlacesIsTheOneAskedFor) {
  const DrawnWorld drawn = draw_world(42, 8);
  EXPECT_TRUE(drawn.note.empty()) << drawn.note;
  EXPECT_EQ(world_to_yaml(drawn.world), world_to_yaml(generate_world(42, 8)));
}

TEST(DrawWorld, TooManyObjectsGiveFewerAndSaySo) {
  WorldGeneratorOptions tiny;
  tiny.table.size = {0.4, 0.4};
  tiny.attempts = 50;
  const DrawnWorld drawn = draw_world(1, 20, {{"plate", 1.0}}, tiny, 2);
  EXPECT_GE(drawn.world.objects.size(), 1u);
  EXPECT_LT(drawn.world.objects.size(), 20u);
  EXPECT_TRUE(contains(drawn.note, std::to_string(drawn.world.objects.size()) + " object")) << drawn.note;
  tiny.table.size = {0.08, 0.08};  // nothing fits inside the edge margins
  EXPECT_THROW(draw_world(1, 3, {{"plate", 1.0}}, tiny, 1), PlacementError);
}

TEST(DrawWorld, TheCallersMistakesThrowAtOnce) {
  try {
    draw_world(1, 3, {{"teapot", 1.0}});
    FAIL();
  } catch (const PlacementError&) {
    FAIL() << "an unknown category was taken for bad luck";
  } catch (const WorldError& e) {
    EXPECT_TRUE(contains(e.what(), "teapot"));
  }
  EXPECT_THROW(draw_world(1, 3, {{"can", -1.0}}), WorldError);
}
