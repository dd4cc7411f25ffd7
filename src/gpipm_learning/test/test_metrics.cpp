#include "gpipm_learning/classification_metrics.hpp"
#include "gpipm_learning/errors.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "test_support.hpp"

using namespace gpipm::learning;
using gpipm::learning::test::expect_data_error;

namespace {

// Rows with probability `confidence` on `predicted` and the rest spread evenly over the other classes.
Eigen::MatrixXd rows_with_confidence(const std::vector<std::pair<int, double>>& rows, int classes) {
  Eigen::MatrixXd p(static_cast<Eigen::Index>(rows.size()), classes);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    p.row(static_cast<Eigen::Index>(i)).setConstant((1.0 - rows[i].second) / (classes - 1));
    p(static_cast<Eigen::Index>(i), rows[i].first) = rows[i].second;
  }
  return p;
}

TEST(Metrics, ConfusionMatrixAndTruePositiveRates) {
  const std::vector<int> truth = {0, 0, 1, 1, 2, 2, 2};
  const std::vector<int> predicted = {0, 1, 1, 1, 2, 0, 2};
  const Eigen::MatrixXi m = confusion_matrix(truth, predicted, 3);
  Eigen::MatrixXi expected(3, 3);
  expected << 1, 1, 0,  //
      0, 2, 0,          //
      1, 0, 2;
  EXPECT_EQ(m, expected);
  const std::vector<double> tpr = true_positive_rates(m);
  ASSERT_EQ(tpr.size(), 3u);
  EXPECT_DOUBLE_EQ(tpr[0], 0.5);
  EXPECT_DOUBLE_EQ(tpr[1], 1.0);
  EXPECT_DOUBLE_EQ(tpr[2], 2.0 / 3.0);
}

TEST(Metrics, ClassWithoutExamplesHasUndefinedRate) {
  const Eigen::MatrixXi m = confusion_matrix({0, 0, 1}, {0, 1, 1}, 3);
  const std::vector<double> tpr = true_positive_rates(m);
  EXPECT_DOUBLE_EQ(tpr[0], 0.5);
  EXPECT_DOUBLE_EQ(tpr[1], 1.0);
  EXPECT_TRUE(std::isnan(tpr[2]));
}

TEST(Metrics, MostProbableClassTakesTheFirstOfEqualMaxima) {
  Eigen::MatrixXd p(2, 3);
  p << 0.2, 0.4, 0.4,  //
      0.5, 0.2, 0.3;
  EXPECT_EQ(most_probable_classes(p), (std::vector<int>{1, 0}));
}

TEST(Metrics, NegativeLogPredictiveProbability) {
  Eigen::MatrixXd p(2, 2);
  p << 0.5, 0.5,  //
      0.75, 0.25;
  // -(log 0.5 + log 0.25) / 2 = 1.5 log 2
  EXPECT_NEAR(negative_log_predictive_probability(p, {1, 1}), 1.5 * std::log(2.0), 1e-15);
  EXPECT_NEAR(negative_log_predictive_probability(p, {0, 0}), -0.5 * (std::log(0.5) + std::log(0.75)), 1e-15);
}

TEST(Metrics, ZeroProbabilityOfTheTrueClassIsClippedNotInfinite) {
  Eigen::MatrixXd p(1, 2);
  p << 1.0, 0.0;
  EXPECT_NEAR(negative_log_predictive_probability(p, {1}), -std::log(kMinimumLogProbability), 1e-12);
  EXPECT_NEAR(negative_log_predictive_probability(p, {1}), 34.538776394910684, 1e-12);
}

TEST(Metrics, ExpectedCalibrationErrorKnownValue) {
  // Four rows at confidence 0.9 (three right) and two at 0.6 (both right):
  // ECE = 4/6 |0.75 - 0.9| + 2/6 |1 - 0.6| = 0.1 + 0.4/3.
  const Eigen::MatrixXd p = rows_with_confidence({{0, 0.9}, {1, 0.9}, {2, 0.9}, {0, 0.9}, {1, 0.6}, {2, 0.6}}, 3);
  const std::vector<int> truth = {0, 1, 2, 1, 1, 2};
  const std::vector<ReliabilityBin> bins = reliability_bins(p, truth, 10);
  ASSERT_EQ(bins.size(), 10u);
  EXPECT_EQ(bins[9].count, 4u);
  EXPECT_NEAR(bins[9].mean_confidence, 0.9, 1e-15);
  EXPECT_DOUBLE_EQ(bins[9].accuracy, 0.75);
  EXPECT_EQ(bins[6].count, 2u);
  EXPECT_DOUBLE_EQ(bins[6].accuracy, 1.0);
  for (int b : {0, 1, 2, 3, 4, 5, 7, 8}) EXPECT_EQ(bins[static_cast<std::size_t>(b)].count, 0u) << "bin " << b;
  EXPECT_NEAR(expected_calibration_error(bins), 0.1 + 0.4 / 3.0, 1e-14);
}

TEST(Metrics, PerfectlyCalibratedBinsHaveZeroError) {
  // Confidence 0.75 and three of four right; confidence 0.5 and one of two right.
  const Eigen::MatrixXd p = rows_with_confidence({{0, 0.75}, {0, 0.75}, {0, 0.75}, {0, 0.75}, {1, 0.5}, {1, 0.5}}, 2);
  const std::vector<int> truth = {0, 0, 0, 1, 1, 0};
  EXPECT_NEAR(expected_calibration_error(reliability_bins(p, truth, 4)), 0.0, 1e-15);
}

TEST(Metrics, BinEdges) {
  // Confidence 1 belongs to the last bin, 0.5 to the bin starting at 0.5.
  const Eigen::MatrixXd p = rows_with_confidence({{0, 1.0}, {0, 0.5}}, 2);
  const std::vector<ReliabilityBin> bins = reliability_bins(p, {0, 0}, 10);
  EXPECT_EQ(bins[9].count, 1u);
  EXPECT_EQ(bins[5].count, 1u);
  EXPECT_DOUBLE_EQ(bins[5].lower, 0.5);
  EXPECT_DOUBLE_EQ(bins[5].upper, 0.6);
}

TEST(Metrics, EvaluateProbabilitiesCombinesEverything) {
  const Eigen::MatrixXd p = rows_with_confidence({{0, 0.9}, {1, 0.8}, {1, 0.7}, {2, 0.6}}, 3);
  const std::vector<int> truth = {0, 1, 2, 2};
  const ClassificationMetrics m = evaluate_probabilities(p, truth, {"a", "b", "c"});
  EXPECT_EQ(m.examples, 4u);
  EXPECT_DOUBLE_EQ(m.accuracy, 0.75);
  EXPECT_EQ(m.confusion(2, 1), 1);
  EXPECT_DOUBLE_EQ(m.true_positive_rate[2], 0.5);
  const double nlpp = -(std::log(0.9) + std::log(0.8) + std::log(0.15) + std::log(0.6)) / 4.0;
  EXPECT_NEAR(m.negative_log_predictive_probability, nlpp, 1e-14);
  // Bins: 0.9 right (gap 0.1), 0.8 right (0.2), 0.7 wrong (0.7), 0.6 right (0.4) -> mean 0.35.
  EXPECT_NEAR(m.expected_calibration_error, 0.35, 1e-14);
}


TEST(Metrics, BadInputIsRejectedWithTheRow) {
  Eigen::MatrixXd p(2, 2);
  p << 0.5, 0.5,  //
      0.7, 0.2;
  expect_data_error([&] { evaluate_probabilities(p, {0, 1}, {"a", "b"}); }, "probabilities of example 1 sum to 0.9");
  p(1, 1) = std::numeric_limits<double>::quiet_NaN();
  expect_data_error([&] { evaluate_probabilities(p, {0, 1}, {"a", "b"}); }, "class 1 for example 1 is nan");
  p(1, 1) = 0.3;
  expect_data_error([&] { evaluate_probabilities(p, {0, 2}, {"a", "b"}); }, "label of example 1 is 2, outside [0, 2)");
  expect_data_error([&] { evaluate_probabilities(p, {0}, {"a", "b"}); }, "2 probability rows for 1 labels");
  expect_data_error([&] { evaluate_probabilities(p, {0, 1}, {"a", "b", "c"}); }, "2 probability columns for 3 classes");
  expect_data_error([&] { confusion_matrix({0, 1}, {0}, 2); }, "2 true labels but 1 predicted labels");
  expect_data_error([&] { reliability_bins(p, {0, 1}, 0); }, "at least one bin");
}

}  // namespace
