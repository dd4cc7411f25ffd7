#include "test_support.hpp"

#include "gpipm_learning/errors.hpp"
#include "gpipm_learning/gp_classifier.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace gpipm::learning;
using gpipm::learning::test::expect_data_error;

namespace {

FitOptions fixed_theta() {
  FitOptions o;
  o.optimise = false;
  o.theta = {1.0, 0.0};
  return o;
}


TEST(BadInput, EmptyData) {
  Dataset empty;
  empty.class_names = {"a", "b"};
  empty.features.resize(0, 3);
  empty.source = "empty.csv";
  expect_data_error([&] { GpClassifier::fit(empty, fixed_theta()); }, "empty.csv: the data set is empty");
}

TEST(BadInput, ClassWithoutExamplesIsAnError) {
  Dataset data = test::random_clusters(20, 2, 2, 1.0, 1);
  data.class_names.push_back("ghost");
  expect_data_error([&] { GpClassifier::fit(data, fixed_theta()); }, "class 'ghost' (index 2) has no training examples");
}

TEST(BadInput, ClassWithOneExampleIsFittedWithAWarning) {
  Dataset data = test::random_clusters(20, 2, 2, 1.0, 2);
  data.class_names.push_back("lonely");
  data.labels[3] = 2;
  const GpClassifier model = GpClassifier::fit(data, fixed_theta());
  ASSERT_EQ(model.report().warnings.size(), 1u);
  EXPECT_NE(model.report().warnings[0].find("'lonely' has a single training example"), std::string::npos);
  const Prediction p = model.predict(data.features.row(3));
  EXPECT_TRUE(p.probabilities.allFinite());
  EXPECT_EQ(p.probabilities.cols(), 3);
}

TEST(BadInput, NonFiniteFeatures) {
  Dataset data = test::random_clusters(10, 3, 2, 1.0, 3);
  data.features(4, 1) = std::numeric_limits<double>::quiet_NaN();
  expect_data_error([&] { GpClassifier::fit(data, fixed_theta()); }, "feature 1 of example 4 is not finite");
  data.features(4, 1) = std::numeric_limits<double>::infinity();
  expect_data_error([&] { GpClassifier::fit(data, fixed_theta()); }, "feature 1 of example 4 is not finite");
  data.features(4, 1) = 0.0;
  const GpClassifier model = GpClassifier::fit(data, fixed_theta());
  Eigen::MatrixXd bad = data.features.topRows(2);
  bad(1, 2) = std::numeric_limits<double>::quiet_NaN();
  expect_data_error([&] { model.predict(bad); }, "feature 2 of test point 1 is not finite");
}

TEST(BadInput, LabelOutOfRange) {
  Dataset data = test::random_clusters(10, 2, 2, 1.0, 4);
  data.labels[7] = 2;
  expect_data_error([&] { GpClassifier::fit(data, fixed_theta()); }, "label of example 7 is 2, outside [0, 2)");
  data.labels[7] = -1;
  expect_data_error([&] { GpClassifier::fit(data, fixed_theta()); }, "label of example 7 is -1");
}

TEST(BadInput, DimensionMismatchAtPrediction) {
  const Dataset data = test::random_clusters(12, 3, 2, 1.0, 5);
  const GpClassifier model = GpClassifier::fit(data, fixed_theta());
  expect_data_error([&] { model.predict(Eigen::MatrixXd::Zero(2, 4)); }, "test points have 4 features, the model was trained on 3");
}

TEST(BadInput, TestClassUnknownToTheModel) {
  const Dataset train = test::random_clusters(12, 2, 2, 1.0, 6);
  const GpClassifier model = GpClassifier::fit(train, fixed_theta());
  Dataset test_set = test::random_clusters(9, 2, 3, 1.0, 7);  // classes class_0..class_2
  expect_data_error([&] { model.model_labels(test_set); }, "has class 'class_2', which the model was not trained on");
  // Names are matched, not positions: a reordered, smaller test set maps correctly.
  Dataset reordered = test::random_clusters(4, 2, 2, 1.0, 8);
  reordered.class_names = {"class_1", "class_0"};
  EXPECT_EQ(model.model_labels(reordered), (std::vector<int>{1, 0, 1, 0}));
}

TEST(BadInput, ConstantFeatureIsCentredAndReported) {
  Dataset data = test::random_clusters(16, 3, 2, 1.0, 9);
  data.features.col(1).setConstant(4.5);
  data.feature_names = {"x", "flat", "z"};
  const GpClassifier model = GpClassifier::fit(data, fixed_theta());
  EXPECT_EQ(model.standardizer().constant_features(), std::vector<int>{1});
  EXPECT_EQ(model.standardizer().scale()(1), 1.0);
  EXPECT_TRUE(model.standardized_inputs().col(1).isZero());
  ASSERT_EQ(model.report().warnings.size(), 1u);
  EXPECT_NE(model.report().warnings[0].find("feature flat is constant"), std::string::npos);
  EXPECT_TRUE(model.predict(data.features).probabilities.allFinite());
}

TEST(BadInput, SingleClass) {
  Dataset data = test::random_clusters(6, 2, 1, 1.0, 10);
  expect_data_error([&] { GpClassifier::fit(data, fixed_theta()); }, "need at least two classes");
}

}  // namespace
