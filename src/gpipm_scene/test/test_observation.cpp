// Bad observations are refused with a message naming the element, and leave the scene model unchanged.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "gpipm_scene/scene_model.hpp"

using namespace gpipm::scene;

namespace {

// A 10 x 10 cm patch of points on the default table, and one object made of them.
Observation patch_observation(std::vector<double> probabilities) {
  Observation o;
  o.sensor_origin = {0, -0.6, 1.4};
  std::vector<std::size_t> indices;
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j) {
      indices.push_back(o.points.size());
      o.points.emplace_back(0.005f + 0.01f * i, 0.005f + 0.01f * j, 0.805f);  // voxel centres
    }
  o.objects.push_back(describe_segment(o.points, indices, std::move(probabilities), 0.6));
  return o;
}

std::string error_of(SceneModel& model, const Observation& o) {
  try {
    model.integrate(o);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(Observation, DescribeSegmentGivesCentroidAndBox) {
  const std::vector<Eigen::Vector3f> cloud{{0, 0, 1}, {2, 0, 1}, {0, 4, 1}, {9, 9, 9}};
  const SegmentedObject s = describe_segment(cloud, {0, 1, 2}, {1.0}, 1.0);
  EXPECT_TRUE(s.centroid.isApprox(Eigen::Vector3d(2.0 / 3, 4.0 / 3, 1)));
  EXPECT_TRUE(s.box.size.isApprox(Eigen::Vector3d(2, 4, 0)));
  EXPECT_TRUE(s.box.centre.isApprox(Eigen::Vector3d(1, 2, 1)));
  EXPECT_THROW(describe_segment(cloud, {}, {1.0}, 1.0), std::invalid_argument);
  EXPECT_THROW(describe_segment(cloud, {7}, {1.0}, 1.0), std::invalid_argument);
}

TEST(Observation, NanPointIsRefusedByIndex) {
  SceneModel model;
  Observation o = patch_observation({0.6, 0.4});
  o.points[17].y() = std::nanf("");
  const std::string error = error_of(model, o);
  EXPECT_NE(error.find("Observation.points[17] is not finite"), std::string::npos) << error;
  EXPECT_EQ(model.cycle(), 0u);
  EXPECT_TRUE(model.tracks().empty());
  EXPECT_EQ(model.map().tree().size(), 0u);  // nothing was inserted
}

TEST(Observation, ProbabilityVectorOfTheWrongSizeIsRefused) {
  SceneModel model;
  model.integrate(patch_observation({0.6, 0.4}));
  EXPECT_EQ(model.class_count(), 2);
  const std::string error = error_of(model, patch_observation({0.5, 0.3, 0.2}));
  EXPECT_NE(error.find("Observation.objects[0].class_probabilities has 3 values, the scene model expects 2"),
            std::string::npos)
      << error;
  EXPECT_EQ(model.cycle(), 1u);
  EXPECT_EQ(model.tracks().front().views(), 1);

  // With K configured, the first observation is checked too.
  SceneParameters parameters;
  parameters.class_count = 4;
  SceneModel configured(parameters);
  EXPECT_NE(error_of(configured, patch_observation({0.6, 0.4})).find("expects 4 classes"), std::string::npos);
}

TEST(Observation, OtherBadFieldsAreNamed) {
  SceneModel model;
  EXPECT_NE(error_of(model, patch_observation({0.7, 0.4})).find("sum to 1.1"), std::string::npos);
  EXPECT_NE(error_of(model, patch_observation({1.2, -0.2})).find("class_probabilities[0] = 1.2"), std::string::npos);
  EXPECT_NE(error_of(model, patch_observation({})).find("class_probabilities is empty"), std::string::npos);
  Observation o = patch_observation({0.6, 0.4});
  o.objects[0].point_indices.push_back(100);
  EXPECT_NE(error_of(model, o).find("point_indices[100] = 100 is outside the cloud of 100 points"), std::string::npos)
      << error_of(model, o);
  o = patch_observation({0.6, 0.4});
  o.objects[0].points.emplace_back(0, 0, 0);
  EXPECT_NE(error_of(model, o).find("either point_indices or points (both are set)"), std::string::npos);
  o = patch_observation({0.6, 0.4});
  o.objects[0].confidence = 2;
  EXPECT_NE(error_of(model, o).find("confidence = 2"), std::string::npos);
  o = patch_observation({0.6, 0.4});
  o.sensor_origin.x() = INFINITY;
  EXPECT_NE(error_of(model, o).find("sensor_origin is not finite"), std::string::npos);
  EXPECT_EQ(model.cycle(), 0u);
}

TEST(Observation, ObjectsGivenByTheirOwnPointsWork) {
  SceneModel model;
  Observation o = patch_observation({0.6, 0.4});
  for (std::size_t i : o.objects[0].point_indices) o.objects[0].points.push_back(o.points[i]);
  o.objects[0].point_indices.clear();
  const IntegrationResult r = model.integrate(o);
  ASSERT_EQ(r.created.size(), 1u);
  EXPECT_EQ(model.track(r.created[0]).voxels.size(), 100u);  // one voxel per point: they are 1 cm apart
}

TEST(SceneParameters, BadValuesAreNamed) {
  SceneParameters p;
  p.resolution = 0;
  try {
    SceneModel model(p);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("SceneParameters.resolution = 0"), std::string::npos) << e.what();
  }
  p = {};
  p.free_fraction = 1.5;
  EXPECT_THROW(SceneModel{p}, std::invalid_argument);
  p = {};
  p.workspace = Eigen::AlignedBox3d(Eigen::Vector3d(-50, -50, -50), Eigen::Vector3d(50, 50, 50));
  try {
    SceneModel model(p);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("voxels at resolution"), std::string::npos) << e.what();
  }
}
