// Worlds: generation from a seed, consistency, YAML round trip and clear errors for impossible files.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "gpipm_sim/mesh_io.hpp"

#include "gpipm_sim/world_generator.hpp"
#include "gpipm_sim/world_yaml.hpp"
#include "test_data.hpp"

using namespace gpipm::sim;

namespace {

std::string error_of(const std::string& yaml) {
  try {
    parse_world(yaml, "scene.yaml");
  } catch (const WorldError& e) {
    return e.what();
  }
  return "";
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

double smallest_gap(const World& world) {
  double gap = 1e9;
  for (std::size_t i = 0; i < world.objects.size(); ++i) {
    for (std::size_t j = i + 1; j < world.objects.size(); ++j) {
      gap = std::min(gap, polygon_gap(object_footprint(world.objects[i]), object_footprint(world.objects[j])));
    }
  }
  return gap;
}

}  // namespace

TEST(WorldGenerator, SameSeedSameWorld) {
  const World a = generate_world(42, 8), b = generate_world(42, 8), c = generate_world(43, 8);
  ASSERT_EQ(a.objects.size(), 8u);
  EXPECT_EQ(world_to_yaml(a), world_to_yaml(b));
  EXPECT_NE(world_to_yaml(a), world_to_yaml(c));
  for (std::size_t k = 0; k < a.objects.size(); ++k) {
    EXPECT_EQ(a.objects[k].model, b.objects[k].model);
    EXPECT_TRUE(a.objects[k].pose.matrix() == b.objects[k].pose.matrix());  // bit for bit
  }
}

TEST(WorldGenerator, WorldsAreConsistentAndSomeObjectsAreClose) {
  int close_worlds = 0;
  for (uint64_t seed = 1; seed <= 12; ++seed) {
    const World world = generate_world(seed, 10);
    ASSERT_EQ(world.objects.size(), 10u);
    const auto problems = check_world(world);
    EXPECT_TRUE(problems.empty()) << "seed " << seed << ": " << problems.front();
    const double gap = smallest_gap(world);
    EXPECT_GE(gap, 0.0) << "seed " << seed;
    if (gap < 0.011) ++close_worlds;
  }
  // With 30 % of objects placed next to another, nearly every world has touching neighbours.
  EXPECT_GE(close_worlds, 10);
}

TEST(WorldGenerator, CategoryMixIsRespected) {
  const World world = generate_world(5, 6, {{"can", 1.0}, {"box", 0.0}});
  for (const auto& o : world.objects) EXPECT_EQ(o.model.category, "can");
}

TEST(WorldGenerator, ClearErrors) {
  try {
    generate_world(1, 3, {{"teapot", 1.0}});
    FAIL();
  } catch (const WorldError& e) {
    EXPECT_TRUE(contains(e.what(), "teapot"));
  }
  WorldGeneratorOptions tiny;
  tiny.table.size = {0.3, 0.3};
  tiny.attempts = 50;
  try {
    generate_world(1, 30, {{"plate", 1.0}}, tiny);
    FAIL();
  } catch (const WorldError& e) {
    EXPECT_TRUE(contains(e.what(), "could not place object")) << e.what();
  }
}

TEST(WorldGenerator, YcbMeshesInAWorld) {
  if (!test::have_ycb()) GTEST_SKIP() << "no YCB data in " << test::ycb_dir() << " (set GPIPM_DATA)";
  WorldGeneratorOptions options;
  options.ycb_share = 1.0;
  options.ycb_directory = test::ycb_dir();
  const World world = generate_world(9, 6, {{"mug", 1}, {"can", 1}, {"box", 1}}, options);
  for (const auto& o : world.objects) EXPECT_FALSE(o.mesh_file.empty());
  const auto problems = check_world(world);
  EXPECT_TRUE(problems.empty()) << problems.front();
  const World back = parse_world(world_to_yaml(world));
  EXPECT_EQ(back.objects.size(), world.objects.size());
  EXPECT_EQ(back.objects[0].mesh_file, world.objects[0].mesh_file);
}

TEST(WorldYaml, MeshPathsRelativeToTheWorldFile) {
  const std::filesystem::path dir = test::temp_path("meshdir");
  std::filesystem::create_directories(dir / "meshes");
  write_ply(make_model("box", {{"size_x", 0.1}, {"size_y", 0.08}, {"size_z", 0.05}}), (dir / "meshes" / "b.ply").string());
  std::ofstream(dir / "scene.yaml") << "objects:\n  - {id: 1, category: box, mesh: meshes/b.ply, position: [0, 0]}\n";
  const World world = load_world((dir / "scene.yaml").string());
  ASSERT_EQ(world.objects.size(), 1u);
  EXPECT_EQ(world.objects[0].mesh_file, (dir / "meshes" / "b.ply").string());
  EXPECT_NEAR(object_bottom(world.objects[0]), world.table.height, 1e-9);
  std::filesystem::remove_all(dir);
}

TEST(WorldYaml, RoundTrip) {
  const World world = generate_world(7, 9);
  const std::string path = test::temp_path("world.yaml").string();
  save_world(world, path);
  const World back = load_world(path);
  EXPECT_EQ(back.seed, world.seed);
  EXPECT_EQ(back.name, world.name);
  EXPECT_EQ(back.table.size, world.table.size);
  EXPECT_EQ(back.table.colour, world.table.colour);
  ASSERT_EQ(back.objects.size(), world.objects.size());
  for (std::size_t k = 0; k < world.objects.size(); ++k) {
    EXPECT_EQ(back.objects[k].id, world.objects[k].id);
    EXPECT_EQ(back.objects[k].model, world.objects[k].model);  // parameters exactly
    EXPECT_TRUE(back.objects[k].pose.matrix().isApprox(world.objects[k].pose.matrix(), 1e-12));
  }
  EXPECT_TRUE(check_world(back).empty());
  std::filesystem::remove(path);
}

TEST(WorldYaml, HandWrittenSceneRestsObjectsFromXY) {
  const World world = parse_world(R"(
name: two
table: {size: [1.0, 0.6], height: 0.7}
objects:
  - {id: 1, category: can, parameters: {radius: 0.03, height: 0.1}, position: [0.0, 0.0]}
  - {id: 2, category: box, position: [0.2, 0.1], stable_pose: 1, yaw: 30}
)");
  ASSERT_EQ(world.objects.size(), 2u);
  EXPECT_NEAR(object_bottom(world.objects[0]), 0.7, 1e-9);
  EXPECT_NEAR(object_bottom(world.objects[1]), 0.7, 1e-9);
  EXPECT_EQ(world.table.size, Eigen::Vector2d(1.0, 0.6));
}

TEST(WorldYaml, UnknownCategoryNamesTheLine) {
  const std::string msg = error_of("objects:\n  - id: 1\n    category: teapot\n    position: [0, 0]\n");
  EXPECT_TRUE(contains(msg, "scene.yaml:3:")) << msg;
  EXPECT_TRUE(contains(msg, "unknown category 'teapot'")) << msg;
}

TEST(WorldYaml, ImpossiblePlacementsAreRefused) {
  std::string msg = error_of(
      "objects:\n  - {id: 1, category: can, position: [0, 0]}\n  - {id: 2, category: can, position: [0.01, 0]}\n");
  EXPECT_TRUE(contains(msg, "scene.yaml:3:")) << msg;
  EXPECT_TRUE(contains(msg, "overlaps object 1")) << msg;
  msg = error_of("objects:\n  - {id: 1, category: ball, position: [0, 0, 1.5], orientation: [1, 0, 0, 0]}\n");
  EXPECT_TRUE(contains(msg, "floating")) << msg;
  msg = error_of("objects:\n  - {id: 1, category: box, position: [0.59, 0]}\n");
  EXPECT_TRUE(contains(msg, "over the table edge")) << msg;
  msg = error_of("objects:\n  - {id: 1, category: can, position: [0, 0]}\n  - {id: 1, category: box, position: [0.3, 0]}\n");
  EXPECT_TRUE(contains(msg, "id used twice")) << msg;
}

TEST(WorldYaml, BadValuesAreNamed) {
  EXPECT_TRUE(contains(error_of("objects:\n  - {id: 1, category: can, position: [zero, 0]}\n"), "expected a number"));
  EXPECT_TRUE(contains(error_of("objects:\n  - {id: 1, category: can, parameters: {radius: 3}, position: [0, 0]}\n"),
                       "outside"));
  EXPECT_TRUE(contains(error_of("objects:\n  - {id: 1, category: can, positon: [0, 0]}\n"), "unknown key 'positon'"));
  EXPECT_TRUE(contains(error_of("objects: [\n"), "YAML syntax"));
  EXPECT_TRUE(contains(error_of("objects:\n  - {id: 1, category: box, position: [0, 0], stable_pose: 17}\n"),
                       "stable_pose"));
  EXPECT_TRUE(contains(error_of("objects:\n  - {id: 1, category: can, mesh: /no/such.ply, position: [0, 0]}\n"),
                       "cannot open"));
  try {
    load_world("/no/such/world.yaml");
    FAIL();
  } catch (const WorldError& e) {
    EXPECT_TRUE(contains(e.what(), "/no/such/world.yaml"));
  }
}

TEST(WorldGenerator, ObjectsOnlyWhereTheCameraSeesThem) {
  WorldGeneratorOptions options;
  options.view = default_camera_view(options.table);
  int out_without = 0;
  for (uint64_t seed = 1; seed <= 12; ++seed) {
    const World world = generate_world(seed, 6, {}, options);
    ASSERT_EQ(world.objects.size(), 6u);
    for (const auto& o : world.objects) EXPECT_TRUE(options.view->sees(o)) << "seed " << seed << " object " << o.id;
    EXPECT_TRUE(check_world(world).empty());
    World anywhere = generate_world(seed, 6);
    prepare(anywhere);
    for (const auto& o : anywhere.objects) out_without += !options.view->sees(o);
  }
  // Without the view some objects land where the camera cannot see them whole (the near corners).
  EXPECT_GT(out_without, 0);
}
