#include "test_support.hpp"

#include "gpipm_learning/cross_validation.hpp"
#include "gpipm_learning/csv_dataset.hpp"
#include "gpipm_learning/errors.hpp"
#include "gpipm_learning/evaluation_report.hpp"
#include "gpipm_learning/gp_classifier_model.hpp"
#include "gpipm_learning/stratified_folds.hpp"
#include "gpipm_learning/svm_classifier.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>

using namespace gpipm::learning;

namespace {

#define REQUIRE_FILE(var, name)                                                                        \
  const std::string var = test::classification_file(name);                                             \
  if (var.empty()) GTEST_SKIP() << name << " not found under " << test::data_dir() << " (set GPIPM_DATA)"

// Labels 0 x50, 1 x30, 2 x20 in a scrambled order.
Dataset unbalanced_set() {
  Dataset d = test::random_clusters(100, 2, 3, 3.0, 7);
  for (std::size_t i = 0; i < 100; ++i) d.labels[(i * 37) % 100] = i < 50 ? 0 : (i < 80 ? 1 : 2);
  return d;
}

// n rows, `groups` instances; instance g has class g % classes. random_clusters puts row i in cluster
// i % classes, so taking g = i % groups with groups a multiple of classes keeps features and labels together.
Dataset grouped_set(int n, int groups, int classes) {
  Dataset d = test::random_clusters(n, 2, classes, 10.0, 11);
  for (int i = 0; i < n; ++i) {
    const int g = i % groups;
    d.groups.push_back("object_" + std::to_string(g));
    EXPECT_EQ(d.labels[static_cast<std::size_t>(i)], g % classes);
  }
  return d;
}

void expect_partition(const FoldPlan& plan, std::size_t n) {
  std::vector<int> seen(n, 0);
  for (const auto& rows : plan.test_rows)
    for (std::size_t r : rows) {
      ASSERT_LT(r, n);
      ++seen[r];
    }
  for (std::size_t i = 0; i < n; ++i) EXPECT_EQ(seen[i], 1) << "row " << i;
}

TEST(StratifiedPlan, KeepsClassProportionsInEveryFold) {
  const Dataset d = unbalanced_set();
  const FoldPlan plan = stratified_fold_plan(d, 5, 3);
  ASSERT_EQ(plan.size(), 5u);
  expect_partition(plan, d.size());
  for (std::size_t f = 0; f < plan.size(); ++f) {
    std::vector<int> counts(3, 0);
    for (std::size_t r : plan.test_rows[f]) ++counts[static_cast<std::size_t>(d.labels[r])];
    EXPECT_EQ(counts, (std::vector<int>{10, 6, 4})) << plan.fold_names[f];
  }
  EXPECT_EQ(plan.description, "stratified 5-fold (seed 3)");
}

TEST(StratifiedPlan, GlassFoldsStayWithinOneOfTheIdealShare) {
  REQUIRE_FILE(path, "Glass.csv");
  const Dataset d = read_csv_dataset(path);
  const FoldPlan plan = stratified_fold_plan(d, 5, 1);
  expect_partition(plan, d.size());
  const std::vector<std::size_t> total = d.class_counts();
  for (const auto& rows : plan.test_rows) {
    std::vector<std::size_t> counts(total.size(), 0);
    for (std::size_t r : rows) ++counts[static_cast<std::size_t>(d.labels[r])];
    for (std::size_t c = 0; c < total.size(); ++c) {
      EXPECT_GE(counts[c], total[c] / 5) << "class " << d.class_names[c];
      EXPECT_LE(counts[c], (total[c] + 4) / 5) << "class " << d.class_names[c];
    }
  }
}

TEST(StratifiedPlan, DifferentSeedsGiveDifferentFolds) {
  const Dataset d = unbalanced_set();
  EXPECT_NE(stratified_fold_plan(d, 5, 1).test_rows, stratified_fold_plan(d, 5, 2).test_rows);
  EXPECT_EQ(stratified_fold_plan(d, 5, 1).test_rows, stratified_fold_plan(d, 5, 1).test_rows);
}

TEST(GroupedPlan, NeverPutsAGroupInTrainingAndTest) {
  const Dataset d = grouped_set(60, 6, 3);
  const FoldPlan plan = grouped_fold_plan(d);
  ASSERT_EQ(plan.size(), 6u);
  expect_partition(plan, d.size());
  for (std::size_t f = 0; f < plan.size(); ++f) {
    std::set<std::string> test_groups, train_groups;
    for (std::size_t r : plan.test_rows[f]) test_groups.insert(d.groups[r]);
    for (std::size_t r : complement_indices(d.size(), plan.test_rows[f])) train_groups.insert(d.groups[r]);
    EXPECT_EQ(test_groups, std::set<std::string>{plan.fold_names[f]});
    EXPECT_EQ(train_groups.count(plan.fold_names[f]), 0u);
    EXPECT_EQ(train_groups.size(), 5u);
  }
  EXPECT_EQ(plan.description, "leave-one-group-out (6 groups)");
}

TEST(GroupedPlan, CrossValidationHoldsOutWholeGroups) {
  const Dataset d = grouped_set(60, 6, 3);
  SvmOptions o;
  o.search = false;
  o.c = 1.0;
  o.gamma = 0.5;
  SvmClassifier svm(o);
  const CrossValidationResult r = cross_validate(svm, d, grouped_fold_plan(d));
  ASSERT_EQ(r.folds.size(), 6u);
  for (const FoldOutcome& f : r.folds) {
    EXPECT_EQ(f.test_size, 10u) << f.name;
    EXPECT_EQ(f.train_size, 50u) << f.name;
  }
  EXPECT_EQ(r.metrics.examples, 60u);
  EXPECT_GT(r.metrics.accuracy, 0.9);  // cluster centres drawn with a spread of 10 standard deviations
}

TEST(CrossValidation, GpOnIrisOutOfFoldPredictions) {
  REQUIRE_FILE(path, "iris.csv");
  const Dataset d = read_csv_dataset(path);
  GpClassifierModel gp;
  std::vector<std::size_t> reported;
  const CrossValidationResult r =
      cross_validate(gp, d, stratified_fold_plan(d, 5, 1), [&](std::size_t f, const FoldOutcome&) { reported.push_back(f); });
  EXPECT_EQ(reported, (std::vector<std::size_t>{0, 1, 2, 3, 4}));
  EXPECT_EQ(r.classifier, "GP (Laplace)");
  ASSERT_EQ(r.probabilities.rows(), 150);
  for (Eigen::Index i = 0; i < 150; ++i) EXPECT_NEAR(r.probabilities.row(i).sum(), 1.0, 1e-9);
  EXPECT_GE(r.metrics.accuracy, 0.93);
  EXPECT_LT(r.metrics.negative_log_predictive_probability, 0.5);
  EXPECT_EQ(r.metrics.confusion.sum(), 150);
  double mean_fold_accuracy = 0.0;
  for (const FoldOutcome& f : r.folds) {
    mean_fold_accuracy += f.accuracy / 5.0;
    EXPECT_FALSE(f.fit_summary.empty());
  }
  EXPECT_NEAR(mean_fold_accuracy, r.metrics.accuracy, 1e-12);  // equal-size folds
  const std::string text = format_cross_validation(r);
  EXPECT_NE(text.find("virginica"), std::string::npos);
  EXPECT_NE(text.find("confusion matrix"), std::string::npos);
}

TEST(FoldFile, ListsEveryRowWithItsFoldAndLabel) {
  const Dataset d = unbalanced_set();
  const FoldPlan plan = stratified_fold_plan(d, 4, 1);
  const std::string path = test::temp_path("folds.csv");
  std::vector<std::size_t> source_rows(d.size());
  for (std::size_t i = 0; i < d.size(); ++i) source_rows[i] = 2 * i + 1;
  write_fold_assignment(plan, d, path, source_rows);
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line.rfind("# stratified 4-fold", 0), 0u) << line;
  std::getline(in, line);
  EXPECT_EQ(line, "row,fold,label");
  const std::vector<int> fold = plan.fold_of_rows();
  for (std::size_t i = 0; i < d.size(); ++i) {
    ASSERT_TRUE(std::getline(in, line));
    EXPECT_EQ(line, std::to_string(2 * i + 1) + "," + std::to_string(fold[i]) + "," + std::to_string(d.labels[i]));
  }
  EXPECT_FALSE(std::getline(in, line));
  std::filesystem::remove(path);
}

}  // namespace
