// The occupancy map: hits occupied, rays free, clipped to the workspace; saved as .bt that octomap reads back.
#include <gtest/gtest.h>

#include <octomap/OcTree.h>

#include <filesystem>
#include <random>
#include <set>
#include <stdexcept>

#include "gpipm_scene/occupancy_map.hpp"

using namespace gpipm::scene;

namespace {

octomap::OcTreeKey key_at(const OccupancyMap& map, double x, double y, double z) {
  octomap::OcTreeKey key;
  EXPECT_TRUE(map.key_of({x, y, z}, key)) << x << " " << y << " " << z;
  return key;
}

}  // namespace

TEST(OccupancyMap, HitIsOccupiedAndTheRayToItFree) {
  OccupancyMap map{SceneParameters{}};
  const Eigen::Vector3d origin(0.0, -0.6, 1.4);  // outside the workspace, like the camera
  const ViewEvidence& view = map.insert({Eigen::Vector3f(0.105f, 0.105f, 0.755f)}, origin);
  EXPECT_EQ(view.occupied_cells(), 1u);
  EXPECT_EQ(view.at(key_at(map, 0.105, 0.105, 0.755)), CellEvidence::occupied);
  // Points along the ray inside the workspace are free, those beyond the hit or beside the ray unobserved.
  for (double t : {0.6, 0.8, 0.95}) {
    const Eigen::Vector3d p = origin + t * (Eigen::Vector3d(0.105, 0.105, 0.755) - origin);
    if (p.z() > 1.15) continue;
    EXPECT_EQ(view.at(key_at(map, p.x(), p.y(), p.z())), CellEvidence::free) << t;
  }
  EXPECT_EQ(view.at(key_at(map, 0.105, 0.2, 0.755)), CellEvidence::unobserved);
  // The octree agrees (one update each: hit 0.7, miss 0.4).
  const octomap::OcTreeNode* hit = map.tree().search(key_at(map, 0.105, 0.105, 0.755));
  ASSERT_NE(hit, nullptr);
  EXPECT_NEAR(hit->getOccupancy(), 0.7, 1e-4);
  const Eigen::Vector3d mid = origin + 0.9 * (Eigen::Vector3d(0.105, 0.105, 0.755) - origin);
  const octomap::OcTreeNode* free = map.tree().search(key_at(map, mid.x(), mid.y(), mid.z()));
  ASSERT_NE(free, nullptr);
  EXPECT_NEAR(free->getOccupancy(), 0.4, 1e-4);
  // Nothing above the workspace was touched.
  EXPECT_EQ(map.tree().search(octomap::point3d(0.0f, -0.55f, 1.35f)), nullptr);
}

TEST(OccupancyMap, RayWalkMatchesOctomapsOwn) {
  // The grid walk must mark the same voxels as octomap's computeRayKeys (rays inside the workspace).
  SceneParameters parameters;
  std::mt19937 random(3);
  std::uniform_real_distribution<double> x(-0.6, 0.6), y(-0.4, 0.4), z(0.74, 1.14);
  for (int trial = 0; trial < 200; ++trial) {
    OccupancyMap map(parameters);
    const Eigen::Vector3d from(x(random), y(random), z(random)), to(x(random), y(random), z(random));
    const ViewEvidence& view = map.insert({to.cast<float>()}, from);
    octomap::OcTreeKey to_key;
    ASSERT_TRUE(map.key_of(to, to_key));
    const Eigen::Vector3d end = map.centre_of(to_key);  // rays go to the hit voxel's centre
    octomap::KeyRay ray;
    ASSERT_TRUE(map.tree().computeRayKeys(octomap::point3d(from.x(), from.y(), from.z()),
                                          octomap::point3d(end.x(), end.y(), end.z()), ray));
    std::size_t agree = 0;
    for (const auto& key : ray) agree += view.at(key) == CellEvidence::free;
    // Rounding at exact cell corners may pick the other of two neighbours; allow one voxel in a ray.
    EXPECT_GE(agree + 1, ray.size()) << "trial " << trial;
    EXPECT_LE(view.free_cells(), ray.size() + 1) << "trial " << trial;
  }
}

TEST(OccupancyMap, PointsOutsideTheWorkspaceOnlyCarveInsideIt) {
  OccupancyMap map{SceneParameters{}};
  // A floor point below the table: its ray crosses the workspace, so that part is free, but no hit is stored.
  const ViewEvidence& view = map.insert({Eigen::Vector3f(0.2f, 0.1f, 0.0f)}, Eigen::Vector3d(0.0, -0.6, 1.4));
  EXPECT_EQ(view.occupied_cells(), 0u);
  EXPECT_GT(view.free_cells(), 20u);
  octomap::OcTreeKey key;
  EXPECT_FALSE(map.key_of({0.2, 0.1, 0.0}, key));
}

TEST(OccupancyMap, SavesABtFileThatOctomapReads) {
  OccupancyMap map{SceneParameters{}};
  std::vector<Eigen::Vector3f> table;
  for (int i = -20; i <= 20; ++i)
    for (int j = -20; j <= 20; ++j) table.emplace_back(0.01f * i, 0.01f * j, 0.75f);
  map.insert(table, Eigen::Vector3d(0.0, -0.6, 1.4));
  const std::filesystem::path path = std::filesystem::temp_directory_path() / "gpipm_scene_test_map.bt";
  map.save(path.string());
  octomap::OcTree loaded(0.1);
  ASSERT_TRUE(loaded.readBinary(path.string()));
  EXPECT_DOUBLE_EQ(loaded.getResolution(), 0.01);
  const octomap::OcTreeNode* node = loaded.search(octomap::point3d(0.0f, 0.0f, 0.75f));
  ASSERT_NE(node, nullptr);
  EXPECT_TRUE(loaded.isNodeOccupied(node));
  node = loaded.search(octomap::point3d(0.0f, -0.1f, 0.95f));  // on the rays above the table
  ASSERT_NE(node, nullptr);
  EXPECT_FALSE(loaded.isNodeOccupied(node));
  std::filesystem::remove(path);
}

TEST(OccupancyMap, SaveToAnImpossiblePathNamesIt) {
  OccupancyMap map{SceneParameters{}};
  try {
    map.save("/nonexistent-dir/scene.bt");
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("'/nonexistent-dir/scene.bt'"), std::string::npos) << e.what();
  }
}
