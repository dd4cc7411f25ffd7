// Open set: the GP's novelty score, its calibration on known data only, and the "unknown" class it adds.
#include "gpipm_learning/open_set.hpp"
#include "gpipm_learning/open_set_classifier.hpp"

#include "test_support.hpp"

namespace gpipm::learning {
namespace {

// Three clusters in 3-D; every 4 views of one class are one "object" (group), as the simulator's turntable makes.
Dataset known_objects() {
  Dataset d = test::random_clusters(120, 3, 3, 4.0, 7);
  for (std::size_t i = 0; i < d.size(); ++i)
    d.groups.push_back(d.class_names[static_cast<std::size_t>(d.labels[i])] + "_" + std::to_string(i / 12));
  return d;
}

// A cluster of 10 points far from every training cluster.
Eigen::MatrixXd far_cluster() {
  Eigen::MatrixXd x = Eigen::MatrixXd::Constant(10, 3, 40.0);
  for (Eigen::Index i = 0; i < x.rows(); ++i) x(i, i % 3) += static_cast<double>(i) * 0.3;
  return x;
}

TEST(OpenSet, AFarClusterIsUnknownAndTheTrainingPointsAreNot) {
  const Dataset train = known_objects();
  OpenSetGpClassifier model;
  model.fit(train);
  ASSERT_EQ(model.class_names().size(), 4u);
  EXPECT_EQ(model.class_names().back(), kUnknownClass);
  const Eigen::MatrixXd far = model.predict_proba(far_cluster());
  for (Eigen::Index i = 0; i < far.rows(); ++i) {
    EXPECT_GT(far(i, 3), 0.9) << "far point " << i;
    EXPECT_NEAR(far.row(i).sum(), 1.0, 1e-12);
  }
  const Eigen::MatrixXd seen = model.predict_proba(train.features);
  int unknown = 0;
  for (Eigen::Index i = 0; i < seen.rows(); ++i) {
    Eigen::Index best = 0;
    seen.row(i).maxCoeff(&best);
    unknown += best == 3;
    EXPECT_NEAR(seen.row(i).sum(), 1.0, 1e-12);
  }
  // The threshold is the 95 % quantile of held-out known views; the training views themselves are known better.
  EXPECT_LE(unknown, static_cast<int>(seen.rows()) / 10) << "training points called unknown";
}

TEST(OpenSet, NoveltyIsNearOneFarFromTheDataAndTheThresholdLiesBetween) {
  const Dataset train = known_objects();
  const GpClassifier gp = GpClassifier::fit(train);
  const Eigen::VectorXd far = novelty_scores(gp, gp.predict_latent(far_cluster()));
  const Eigen::VectorXd seen = novelty_scores(gp, gp.predict_latent(train.features));
  EXPECT_GT(far.minCoeff(), 0.95);
  EXPECT_LE(far.maxCoeff(), 1.0 + 1e-9);
  const OpenSetCalibration c = calibrate_open_set(train, gp);
  EXPECT_EQ(c.held_out, train.size());  // every known view held out once
  EXPECT_NE(c.plan.find("groups"), std::string::npos) << c.plan;
  EXPECT_GT(c.threshold, seen.maxCoeff() * 0.5);  // held out, a view is less well known than in training
  EXPECT_LT(c.threshold, far.minCoeff());
}

TEST(OpenSet, WithoutGroupsTheFoldsAreByViewAndThePlanSaysSo) {
  Dataset train = known_objects();
  train.groups.clear();
  const GpClassifier gp = GpClassifier::fit(train);
  const OpenSetCalibration c = calibrate_open_set(train, gp);
  EXPECT_NE(c.plan.find("no groups"), std::string::npos) << c.plan;
}

TEST(OpenSet, TheUnknownProbabilityIsOneHalfAtTheThreshold) {
  OpenSetCalibration c;
  c.threshold = 0.3;
  EXPECT_NEAR(unknown_probability(0.3, c), 0.5, 1e-12);
  EXPECT_LT(unknown_probability(0.15, c), 0.01);
  EXPECT_GT(unknown_probability(0.6, c), 0.99);
  EXPECT_EQ(unknown_probability(0.0, c), 0.0);
  c.threshold = 0.0;
  test::expect_data_error([&] { unknown_probability(0.3, c); }, "threshold");
}

TEST(OpenSet, BadOptionsAreRefusedNamingTheOption) {
  const Dataset train = known_objects();
  const GpClassifier gp = GpClassifier::fit(train);
  OpenSetOptions o;
  o.quantile = 1.5;
  test::expect_data_error([&] { calibrate_open_set(train, gp, o); }, "quantile");
  o = {};
  o.folds = 1;
  test::expect_data_error([&] { calibrate_open_set(train, gp, o); }, "folds");
  o = {};
  o.sharpness = 0;
  test::expect_data_error([&] { calibrate_open_set(train, gp, o); }, "sharpness");
}

TEST(OpenSet, AClassNamedUnknownIsRefusedNamingTheSource) {
  Dataset train = known_objects();
  train.class_names[1] = kUnknownClass;
  OpenSetGpClassifier model;
  test::expect_data_error([&] { model.fit(train); }, "random clusters");
  EXPECT_FALSE(model.fitted());
}

}  // namespace
}  // namespace gpipm::learning
