#include "test_support.hpp"

#include "gpipm_learning/cross_validation.hpp"
#include "gpipm_learning/errors.hpp"
#include "gpipm_learning/gp_classifier_model.hpp"
#include "gpipm_learning/svm_classifier.hpp"

#include <gtest/gtest.h>

#include <limits>

using namespace gpipm::learning;
using gpipm::learning::test::expect_data_error;

namespace {


SvmOptions fixed_svm() {
  SvmOptions o;
  o.search = false;
  return o;
}

TEST(EvaluationBadInput, FewerExamplesOfAClassThanFolds) {
  Dataset d = test::random_clusters(30, 2, 2, 2.0, 1);
  d.class_names.push_back("rare");
  d.labels[0] = d.labels[1] = d.labels[2] = 2;
  d.source = "small.csv";
  expect_data_error([&] { stratified_fold_plan(d, 5); },
                    "small.csv: class 'rare' has 3 examples, fewer than the 5 folds; use at most 3 folds");
  EXPECT_EQ(stratified_fold_plan(d, 3).size(), 3u);
}

TEST(EvaluationBadInput, TooFewFolds) {
  const Dataset d = test::random_clusters(30, 2, 2, 2.0, 1);
  expect_data_error([&] { stratified_fold_plan(d, 1); }, "needs at least 2 folds, got 1");
}

TEST(EvaluationBadInput, GroupsMissingForGroupedCrossValidation) {
  Dataset d = test::random_clusters(20, 2, 2, 2.0, 2);
  d.source = "views.csv";
  expect_data_error([&] { grouped_fold_plan(d); }, "views.csv: grouped (leave-one-instance-out) cross-validation needs a group id per row");
  d.groups.assign(20, "mug_1");
  expect_data_error([&] { grouped_fold_plan(d); }, "needs at least two groups, all rows are in group 'mug_1'");
  d.groups[7] = "";
  expect_data_error([&] { grouped_fold_plan(d); }, "row 7 has an empty group id");
  d.groups.resize(19);
  expect_data_error([&] { grouped_fold_plan(d); }, "19 group ids for 20 examples");
}

TEST(EvaluationBadInput, HeldOutGroupWithAllExamplesOfAClass) {
  Dataset d = test::random_clusters(30, 2, 3, 3.0, 3);
  for (std::size_t i = 0; i < d.size(); ++i) d.groups.push_back(d.labels[i] == 2 ? "only_class_2" : (i % 2 ? "a" : "b"));
  SvmClassifier svm(fixed_svm());
  expect_data_error([&] { cross_validate(svm, d, grouped_fold_plan(d)); },
                    "leave-one-group-out (3 groups), only_class_2: the training part has no example of class 'class_2'");
}

TEST(EvaluationBadInput, NanFeatures) {
  Dataset d = test::random_clusters(30, 3, 2, 2.0, 4);
  d.features(12, 2) = std::numeric_limits<double>::quiet_NaN();
  d.source = "nan.csv";
  expect_data_error([&] { stratified_fold_plan(d, 3); }, "nan.csv: feature 2 of example 12 is not finite");
  SvmClassifier svm(fixed_svm());
  expect_data_error([&] { svm.fit(d); }, "feature 2 of example 12 is not finite");
  GpClassifierModel gp;
  expect_data_error([&] { gp.fit(d); }, "feature 2 of example 12 is not finite");

  const Dataset clean = test::random_clusters(30, 3, 2, 2.0, 4);
  svm.fit(clean);
  Eigen::MatrixXd x = clean.features.topRows(2);
  x(1, 0) = std::numeric_limits<double>::infinity();
  expect_data_error([&] { svm.predict_proba(x); }, "feature 0 of test point 1 is not finite");
}

TEST(EvaluationBadInput, PlanForAnotherDataSet) {
  const Dataset d = test::random_clusters(30, 2, 2, 2.0, 5);
  const FoldPlan plan = stratified_fold_plan(test::random_clusters(40, 2, 2, 2.0, 5), 4);
  SvmClassifier svm(fixed_svm());
  expect_data_error([&] { cross_validate(svm, d, plan); }, "is for 40 rows, the data set has 30");
  FoldPlan twice = stratified_fold_plan(d, 3);
  twice.test_rows[1].push_back(twice.test_rows[0].front());
  expect_data_error([&] { cross_validate(svm, d, twice); }, "holds out row " + std::to_string(twice.test_rows[0].front()) + " 2 times");
}

TEST(EvaluationBadInput, SvmClassWithoutExamplesAndBadGrid) {
  Dataset d = test::random_clusters(20, 2, 2, 2.0, 6);
  d.class_names.push_back("ghost");
  SvmClassifier svm(fixed_svm());
  expect_data_error([&] { svm.fit(d); }, "class 'ghost' (index 2) has no training examples");
  EXPECT_FALSE(svm.fitted());
  SvmOptions o;
  o.c_values = {1.0, -2.0};
  SvmClassifier bad(o);
  expect_data_error([&] { bad.fit(test::random_clusters(20, 2, 2, 2.0, 6)); }, "grid value C = -2.000000 is not a positive number");
}

TEST(EvaluationBadInput, FailedFitDropsThePreviousModel) {
  SvmClassifier svm(fixed_svm());
  svm.fit(test::random_clusters(20, 2, 2, 2.0, 7));
  ASSERT_TRUE(svm.fitted());
  Dataset bad = test::random_clusters(20, 2, 2, 2.0, 7);
  bad.labels[0] = 5;
  EXPECT_THROW(svm.fit(bad), DataError);
  EXPECT_FALSE(svm.fitted());
}

}  // namespace
