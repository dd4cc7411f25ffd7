// Stable resting poses: objects put down in them lie on the table with their centre of mass over the support.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "gpipm_sim/convex_hull.hpp"
#include "gpipm_sim/mesh_builders.hpp"
#include "gpipm_sim/mesh_io.hpp"
#include "gpipm_sim/parametric_models.hpp"
#include "gpipm_sim/stable_poses.hpp"
#include "gpipm_sim/world.hpp"
#include "gpipm_sim/ycb_catalog.hpp"
#include "test_data.hpp"

using namespace gpipm::sim;

namespace {

const double kTable = 0.75;

double lowest_z(const TriangleMesh& mesh, const Eigen::Isometry3d& pose) {
  double z = std::numeric_limits<double>::infinity();
  for (const auto& v : mesh.vertices) z = std::min(z, (pose * v.cast<double>()).z());
  return z;
}

// The object alone on a table in every stable pose: resting, centre of mass over the support.
void expect_rests_in_every_pose(const TriangleMesh& mesh, const std::string& what) {
  const auto poses = stable_poses(mesh);
  ASSERT_FALSE(poses.empty()) << what;
  double total = 0;
  for (std::size_t k = 0; k < poses.size(); ++k) {
    SCOPED_TRACE(what + " pose " + std::to_string(k));
    const StablePose& p = poses[k];
    total += p.probability;
    EXPECT_GT(p.margin, 0.0);
    if (k > 0) {
      EXPECT_LE(p.probability, poses[k - 1].probability);
    }
    const Eigen::Isometry3d pose = resting_pose(mesh, p.rotation, 0.7, {0.1, -0.05}, kTable);
    EXPECT_NEAR(lowest_z(mesh, pose), kTable, 1e-6);
    EXPECT_TRUE((p.rotation * p.support_normal).isApprox(-Eigen::Vector3d::UnitZ(), 1e-9));
    // Centre of mass straight above (0.1, -0.05) and at com_height over the table.
    const Eigen::Vector3d com = pose * centre_of_mass(mesh);
    EXPECT_NEAR(com.x(), 0.1, 1e-9);
    EXPECT_NEAR(com.y(), -0.05, 1e-9);
    EXPECT_NEAR(com.z() - kTable, p.com_height, 1e-4);
    World world;
    world.table.height = kTable;
    WorldObject o;
    o.id = 1;
    o.model.category = "box";
    o.mesh = std::make_shared<TriangleMesh>(mesh);
    o.hull = std::make_shared<TriangleMesh>(convex_hull(mesh));
    o.pose = pose;
    world.objects.push_back(o);
    const auto problems = check_world(world, 1e-6);
    EXPECT_TRUE(problems.empty()) << problems.front();
  }
  EXPECT_NEAR(total, 1.0, 1e-9);
}

}  // namespace

TEST(StablePoses, BoxHasSixFacesLargestMostLikely) {
  const TriangleMesh box = make_box({0.2, 0.1, 0.05}, {0.3, 0.2, 0.1});
  const auto poses = stable_poses(box);
  ASSERT_EQ(poses.size(), 6u);
  // Lying flat (on a 0.2 x 0.1 face) is the most likely, standing on the small end the least.
  EXPECT_NEAR(std::abs(poses[0].support_normal.z()), 1.0, 1e-9);
  EXPECT_NEAR(poses[0].com_height, 0.025, 1e-6);
  EXPECT_NEAR(std::abs(poses[5].support_normal.x()), 1.0, 1e-9);
  EXPECT_NEAR(poses[5].com_height, 0.1, 1e-6);
  EXPECT_NEAR(poses[0].margin, 0.05, 1e-6);  // half the shorter side of the support
  expect_rests_in_every_pose(box, "box");
}

TEST(StablePoses, ObjectsRestOnTheTableInEveryPose) {
  for (const auto& category : model_categories()) {
    for (uint64_t seed = 1; seed <= 3; ++seed) {
      expect_rests_in_every_pose(make_model(random_instance(category, seed)), category + " " + std::to_string(seed));
    }
  }
}

TEST(StablePoses, TallCanStandsOrLiesOnItsSide) {
  const TriangleMesh can = make_model("can", {{"radius", 0.033}, {"height", 0.12}, {"segments", 32}});
  const auto poses = stable_poses(can);
  // Upright and upside down, and lying on any of the 32 side facets.
  int upright = 0, side = 0;
  for (const auto& p : poses) {
    if (std::abs(p.support_normal.z()) > 0.99) ++upright;
    if (std::abs(p.support_normal.z()) < 0.01) ++side;
  }
  EXPECT_EQ(upright, 2);
  EXPECT_EQ(side, 32);
}

TEST(StablePoses, NoPoseWhereTheCentreOfMassOverhangs) {
  // A wedge leaning far out: the face it would "stand" on does not hold the centre of mass.
  std::vector<Eigen::Vector3f> points = {{0, 0, 0}, {0.01f, 0, 0}, {0, 0.01f, 0}, {0.01f, 0.01f, 0},
                                         {0.3f, 0, 0.1f}, {0.3f, 0.01f, 0.1f}};
  const TriangleMesh hull = convex_hull(points);
  const Eigen::Vector3d com = centre_of_mass(hull);
  for (const auto& p : stable_poses(hull)) {
    // The support must not be the tiny 1 cm base at x < 0.01 (the centre of mass is at x ~ 0.1).
    EXPECT_FALSE(p.support_normal.isApprox(-Eigen::Vector3d::UnitZ(), 1e-6)) << com.transpose();
  }
}

TEST(StablePoses, YcbMugRests) {
  if (!test::have_ycb()) GTEST_SKIP() << "no YCB data in " << test::ycb_dir() << " (set GPIPM_DATA)";
  const TriangleMesh mug = read_ply(test::ycb_dir() + "/025_mug.ply");
  expect_rests_in_every_pose(mug, "025_mug");
  // Upright is among the likely poses: its support normal is the scan's down direction or close to an axis.
  EXPECT_GE(stable_poses(mug).front().probability, 0.1);
}

TEST(StablePoses, EveryYcbMeshRestsInItsLikeliestPoses) {
  if (!test::have_ycb()) GTEST_SKIP() << "no YCB data in " << test::ycb_dir() << " (set GPIPM_DATA)";
  for (const auto& object : read_ycb_catalog(test::ycb_dir())) {
    const TriangleMesh mesh = read_mesh(object.mesh_path);
    const TriangleMesh hull = convex_hull(mesh);
    const auto poses = stable_poses(mesh);
    ASSERT_FALSE(poses.empty()) << object.id;
    for (std::size_t k = 0; k < std::min<std::size_t>(3, poses.size()); ++k) {
      World world;
      WorldObject o;
      o.id = 1;
      o.model.category = object.category;
      o.mesh = std::make_shared<TriangleMesh>(mesh);
      o.hull = std::make_shared<TriangleMesh>(hull);
      o.pose = resting_pose(mesh, poses[k].rotation, 0.3, {0.0, 0.0}, world.table.height);
      world.objects.push_back(o);
      EXPECT_NEAR(object_bottom(o), world.table.height, 1e-6) << object.id;
      const auto problems = check_world(world, 1e-6);
      EXPECT_TRUE(problems.empty()) << object.id << " pose " << k << ": " << problems.front();
    }
  }
}
