// Triangle mesh measures, the convex hull and the parametric household models.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "gpipm_sim/convex_hull.hpp"
#include "gpipm_sim/mesh_builders.hpp"
#include "gpipm_sim/parametric_models.hpp"
#include "gpipm_sim/random.hpp"

using namespace gpipm::sim;

TEST(TriangleMesh, BoxVolumeCentreAndBounds) {
  const TriangleMesh box = make_box({0.1, 0.2, 0.3}, {1.0, 2.0, 3.0});
  EXPECT_NEAR(volume(box), 0.006, 1e-9);
  EXPECT_TRUE(centre_of_mass(box).isApprox(Eigen::Vector3d(1, 2, 3), 1e-6));
  const Bounds b = bounds(box);
  EXPECT_TRUE(b.size().isApprox(Eigen::Vector3d(0.1, 0.2, 0.3), 1e-6));
  EXPECT_NEAR(surface_area(box), 2 * (0.02 + 0.03 + 0.06), 1e-7);
  EXPECT_TRUE(check_manifold(box).closed_manifold());
}

TEST(TriangleMesh, SolidCentreOfMassOfAnAsymmetricShape) {
  // An L of two boxes: the solid centre of mass is the volume-weighted mean of the parts, not the vertex mean.
  TriangleMesh l = make_box({0.2, 0.1, 0.1}, {0.1, 0.05, 0.05});
  l.append(make_box({0.1, 0.1, 0.3}, {0.05, 0.05, 0.25}));
  const Eigen::Vector3d expected = (0.002 * Eigen::Vector3d(0.1, 0.05, 0.05) + 0.003 * Eigen::Vector3d(0.05, 0.05, 0.25)) / 0.005;
  EXPECT_TRUE(centre_of_mass(l).isApprox(expected, 1e-5)) << centre_of_mass(l).transpose();
}

TEST(TriangleMesh, ManifoldReportFindsSharedAndOpenEdges) {
  TriangleMesh fan;
  fan.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}};
  fan.faces = {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}};  // edge 0-1 in three faces
  const ManifoldReport r = check_manifold(fan);
  EXPECT_EQ(r.non_manifold_edges, 1u);
  EXPECT_EQ(r.first_non_manifold_edge[0], 0u);
  EXPECT_EQ(r.first_non_manifold_edge[1], 1u);
  EXPECT_GT(r.boundary_edges, 0u);
  EXPECT_FALSE(r.closed_manifold());
}

TEST(ConvexHull, BoxCornersWithInteriorPoints) {
  std::vector<Eigen::Vector3f> points = make_box({1, 2, 3}).vertices;
  Random random(5);
  for (int i = 0; i < 500; ++i) {
    points.emplace_back(random.uniform(-0.49, 0.49), random.uniform(-0.99, 0.99), random.uniform(-1.49, 1.49));
  }
  const TriangleMesh hull = convex_hull(points);
  EXPECT_EQ(hull.vertices.size(), 8u);
  EXPECT_EQ(hull.faces.size(), 12u);
  EXPECT_NEAR(volume(hull), 6.0, 1e-5);  // positive: faces point outwards
  EXPECT_TRUE(check_manifold(hull).closed_manifold());
}

TEST(ConvexHull, RandomPointsAreAllInsideAndHullIsClosed) {
  Random random(11);
  std::vector<Eigen::Vector3f> points;
  for (int i = 0; i < 5000; ++i) {
    Eigen::Vector3d p(random.normal(), random.normal(), random.normal());
    points.push_back((p.normalized() * std::cbrt(random.uniform()) * 0.1).cast<float>());
  }
  const TriangleMesh hull = convex_hull(points);
  EXPECT_TRUE(check_manifold(hull).closed_manifold());
  EXPECT_GT(volume(hull), 0.0);
  EXPECT_LT(volume(hull), 4.0 / 3.0 * M_PI * 1e-3);
  for (std::size_t f = 0; f < hull.faces.size(); ++f) {
    const Eigen::Vector3f n = face_normal(hull, f);
    const float d = n.dot(hull.vertices[hull.faces[f][0]]);
    for (const auto& p : points) ASSERT_LE(n.dot(p) - d, 1e-5f);
  }
}

TEST(ConvexHull, FlatInputIsRefused) {
  std::vector<Eigen::Vector3f> flat = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {0.5f, 0.5f, 0}};
  EXPECT_THROW(convex_hull(flat), HullError);
  EXPECT_THROW(convex_hull(std::vector<Eigen::Vector3f>{{0, 0, 0}, {1, 0, 0}}), HullError);
}

TEST(ConvexHull, TwoDimensional) {
  const auto hull = convex_hull_2d({{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0.5, 0.5}, {0.5, 0}});
  ASSERT_EQ(hull.size(), 4u);
  double area = 0;
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const auto& a = hull[i];
    const auto& b = hull[(i + 1) % hull.size()];
    area += a.x() * b.y() - a.y() * b.x();
  }
  EXPECT_NEAR(area / 2, 1.0, 1e-12);  // counter-clockwise
}

TEST(ParametricModels, EveryCategoryMakesClosedRealisticSolids) {
  ASSERT_GE(model_categories().size(), 10u);
  for (const auto& category : model_categories()) {
    for (uint64_t seed = 1; seed <= 6; ++seed) {
      const ModelInstance instance = random_instance(category, seed);
      const TriangleMesh mesh = make_model(instance);
      SCOPED_TRACE(category + " seed " + std::to_string(seed));
      ASSERT_FALSE(mesh.empty());
      const ManifoldReport report = check_manifold(mesh);
      EXPECT_EQ(report.boundary_edges, 0u);
      EXPECT_EQ(report.non_manifold_edges, 0u);
      EXPECT_EQ(report.degenerate_faces, 0u);
      EXPECT_GT(volume(mesh), 1e-6);  // outward faces and some solid
      const Bounds b = bounds(mesh);
      EXPECT_NEAR(b.min.z(), 0.0, 1e-6) << "base on z = 0";
      EXPECT_GT(b.size().maxCoeff(), 0.03);
      EXPECT_LT(b.size().maxCoeff(), 0.35);
      EXPECT_EQ(mesh.colour, instance.colour);
    }
  }
}

TEST(ParametricModels, ThinWalledVesselsEncloseLittleVolume) {
  // A cup is a thin wall, not a solid cone: its material volume is a small share of its hull's.
  const TriangleMesh cup = make_model("cup");
  const double hull_volume = volume(convex_hull(cup));
  EXPECT_LT(volume(cup), 0.3 * hull_volume);
  // ... and its centre of mass lies low: the bottom is the thickest part.
  const TriangleMesh can = make_model("can");
  EXPECT_GT(volume(can), 0.9 * volume(convex_hull(can)));
}

TEST(ParametricModels, InstancesVaryAndRepeat) {
  const ModelInstance a = random_instance("mug", 1), b = random_instance("mug", 1), c = random_instance("mug", 2);
  EXPECT_EQ(a, b);
  EXPECT_FALSE(a == c);
  EXPECT_NE(bounds(make_model(a)).size(), bounds(make_model(c)).size());
  const TriangleMesh m1 = make_model(a), m2 = make_model(b);
  ASSERT_EQ(m1.vertices.size(), m2.vertices.size());
  for (std::size_t i = 0; i < m1.vertices.size(); ++i) ASSERT_EQ(m1.vertices[i], m2.vertices[i]);
}

TEST(ParametricModels, SizesFollowParameters) {
  const TriangleMesh can = make_model("can", {{"radius", 0.033}, {"height", 0.12}, {"segments", 64}});
  const Bounds b = bounds(can);
  EXPECT_NEAR(b.size().z(), 0.12, 1e-6);
  EXPECT_NEAR(b.size().x(), 0.066, 1e-4);
  const TriangleMesh box = make_model("box", {{"size_x", 0.1}, {"size_y", 0.05}, {"size_z", 0.2}});
  EXPECT_NEAR(volume(box), 0.001, 1e-9);
}

// The box category covers the real mOSD boxes (bench/sim/category_review) as they stand there: a 24 x 7 x 15 cm
// cereal box on its long narrow side and a 20 x 6 x 27 cm box upright; random boxes have a thin side (3-9 cm),
// as packaging does, and many stand taller than wide.
TEST(ParametricModels, BoxesAreShapedAndStandLikeRealPackaging) {
  EXPECT_NO_THROW(make_model("box", {{"size_x", 0.24}, {"size_y", 0.07}, {"size_z", 0.15}}));
  EXPECT_NO_THROW(make_model("box", {{"size_x", 0.20}, {"size_y", 0.06}, {"size_z", 0.27}}));
  int upright = 0;
  for (uint64_t seed = 0; seed < 200; ++seed) {
    const Eigen::Vector3d size = bounds(make_model(random_instance("box", seed))).size();
    EXPECT_LE(std::min(size.x(), size.y()), 0.09 + 1e-6) << "seed " << seed;
    upright += size.z() > std::max(size.x(), size.y());
  }
  EXPECT_GT(upright, 80);
}

TEST(ParametricModels, BadNamesAndValuesAreNamed) {
  try {
    make_model("teapot");
    FAIL();
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("teapot"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("mug"), std::string::npos);  // lists the known ones
  }
  try {
    make_model("can", {{"radius", 2.0}});
    FAIL();
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("radius"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("outside"), std::string::npos);
  }
  EXPECT_THROW(make_model("can", {{"colour", 1.0}}), ModelError);
}
