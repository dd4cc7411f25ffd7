#include "test_support.hpp"

#include "gpipm_learning/cross_validation.hpp"
#include "gpipm_learning/csv_dataset.hpp"
#include "gpipm_learning/errors.hpp"
#include "gpipm_learning/svm_classifier.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace gpipm::learning;

namespace {

#define REQUIRE_FILE(var, name)                                                                        \
  const std::string var = test::classification_file(name);                                             \
  if (var.empty()) GTEST_SKIP() << name << " not found under " << test::data_dir() << " (set GPIPM_DATA)"

TEST(Svm, IrisFiveFoldAccuracyAtLeast93Percent) {
  REQUIRE_FILE(path, "iris.csv");
  const Dataset d = read_csv_dataset(path);
  SvmClassifier svm;
  const CrossValidationResult r = cross_validate(svm, d, stratified_fold_plan(d, 5, 1));
  EXPECT_GE(r.metrics.accuracy, 0.93);
  EXPECT_LT(r.metrics.negative_log_predictive_probability, 0.4);
  for (const FoldOutcome& f : r.folds) EXPECT_NE(f.fit_summary.find("C = 2^"), std::string::npos) << f.fit_summary;
}

TEST(Svm, ProbabilitiesAreDistributionsOverTheTrainingClasses) {
  REQUIRE_FILE(path, "wine_data.csv");
  const Dataset d = read_csv_dataset(path);
  SvmClassifier svm;
  svm.fit(d);
  EXPECT_EQ(svm.report().grid.size(), 11u * 10u);
  EXPECT_GT(svm.report().inner_accuracy, 0.9);
  EXPECT_GT(svm.report().support_vectors, 0);
  const Eigen::MatrixXd p = svm.predict_proba(d.features);
  ASSERT_EQ(p.rows(), static_cast<Eigen::Index>(d.size()));
  ASSERT_EQ(p.cols(), 3);
  EXPECT_TRUE((p.array() >= 0.0).all());
  for (Eigen::Index i = 0; i < p.rows(); ++i) EXPECT_NEAR(p.row(i).sum(), 1.0, 1e-12) << "row " << i;
}

TEST(Svm, ColumnsFollowOurClassOrderWhateverTheRowOrder) {
  // libsvm numbers classes in order of first appearance; the first rows here are class 2.
  Dataset d = test::random_clusters(60, 2, 3, 6.0, 21);
  std::reverse(d.labels.begin(), d.labels.end());
  d.features.colwise().reverseInPlace();
  ASSERT_EQ(d.labels.front(), 2);
  SvmOptions o;
  o.search = false;
  o.c = 4.0;
  o.gamma = 0.5;
  SvmClassifier svm(o);
  svm.fit(d);
  const Eigen::MatrixXd p = svm.predict_proba(d.features);
  int correct = 0;
  for (Eigen::Index i = 0; i < p.rows(); ++i) {
    Eigen::Index best = 0;
    p.row(i).maxCoeff(&best);
    correct += best == d.labels[static_cast<std::size_t>(i)];
  }
  EXPECT_GE(correct, 57);
}

TEST(Svm, RepeatedFitsGiveTheSameProbabilities) {
  const Dataset d = test::random_clusters(80, 3, 3, 1.5, 4);
  SvmOptions o;
  o.c_values = powers_of_two(-1, 5, 2);
  o.gamma_values = powers_of_two(-5, 1, 2);
  SvmClassifier a(o), b(o);
  a.fit(d);
  b.fit(d);
  EXPECT_EQ(a.report().c, b.report().c);
  EXPECT_EQ(a.predict_proba(d.features), b.predict_proba(d.features));
}

TEST(Svm, LibsvmPrintsNothing) {
  const Dataset d = test::random_clusters(50, 2, 2, 2.0, 5);
  SvmOptions o;
  o.c_values = {1.0, 8.0};
  o.gamma_values = {0.25, 1.0};
  SvmClassifier svm(o);
  testing::internal::CaptureStdout();
  svm.fit(d);
  const std::string printed = testing::internal::GetCapturedStdout();
  EXPECT_EQ(printed, "");
}

TEST(Svm, UseBeforeFitAndDimensionMismatch) {
  SvmClassifier svm;
  EXPECT_FALSE(svm.fitted());
  EXPECT_THROW(svm.predict_proba(Eigen::MatrixXd::Zero(1, 2)), LearningError);
  SvmOptions o;
  o.search = false;
  SvmClassifier fixed(o);
  fixed.fit(test::random_clusters(30, 2, 2, 2.0, 6));
  EXPECT_TRUE(fixed.fitted());
  EXPECT_DOUBLE_EQ(fixed.report().gamma, 0.5);  // 1 / dimension
  try {
    fixed.predict_proba(Eigen::MatrixXd::Zero(1, 3));
    FAIL() << "expected DataError";
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find("test points have 3 features, the model was trained on 2"), std::string::npos)
        << e.what();
  }
}

TEST(Svm, MovedClassifierStillPredicts) {
  const Dataset d = test::random_clusters(40, 2, 2, 4.0, 8);
  SvmOptions o;
  o.search = false;
  SvmClassifier a(o);
  a.fit(d);
  const Eigen::MatrixXd before = a.predict_proba(d.features);
  SvmClassifier b = std::move(a);
  EXPECT_EQ(b.predict_proba(d.features), before);
}

}  // namespace
