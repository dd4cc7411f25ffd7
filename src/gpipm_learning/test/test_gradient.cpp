#include "test_support.hpp"

#include "gpipm_learning/csv_dataset.hpp"
#include "gpipm_learning/marginal_likelihood.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace gpipm::learning;

namespace {

// Central differences of the log marginal likelihood, each evaluation from a cold start with a tight
// Newton tolerance so the mode search adds no noise to the quotient.
Eigen::Vector2d finite_difference(LaplaceMarginalLikelihood& objective, const RbfHyperparameters& theta, double h) {
  Eigen::Vector2d g;
  for (int j = 0; j < 2; ++j) {
    Eigen::Vector2d plus = theta.vector(), minus = theta.vector();
    plus(j) += h;
    minus(j) -= h;
    objective.reset_warm_start();
    const double fp = objective.evaluate(RbfHyperparameters::from_vector(plus), false).log_marginal_likelihood;
    objective.reset_warm_start();
    const double fm = objective.evaluate(RbfHyperparameters::from_vector(minus), false).log_marginal_likelihood;
    g(j) = (fp - fm) / (2.0 * h);
  }
  return g;
}

void expect_gradient_matches(LaplaceMarginalLikelihood& objective, const RbfHyperparameters& theta) {
  objective.reset_warm_start();
  const Eigen::Vector2d analytic = objective.evaluate(theta, true).gradient;
  const Eigen::Vector2d numeric = finite_difference(objective, theta, 1e-4);
  for (int j = 0; j < 2; ++j) {
    const double rel = std::abs(analytic(j) - numeric(j)) / std::max(1.0, std::abs(numeric(j)));
    EXPECT_LT(rel, 1e-5) << "component " << j << " at theta (" << theta.log_signal_variance << ", "
                         << theta.log_length_scale << "): analytic " << analytic(j) << ", numeric " << numeric(j);
  }
}

LaplaceOptions tight() {
  LaplaceOptions o;
  o.gradient_tolerance = 1e-13;
  return o;
}

TEST(Gradient, MatchesFiniteDifferencesOnRandomProblems) {
  const Dataset three = test::random_clusters(40, 3, 3, 1.2, 21);
  LaplaceMarginalLikelihood objective(three.features, three.labels, 3, tight());
  for (const RbfHyperparameters theta : {RbfHyperparameters{0.0, 0.0}, RbfHyperparameters{2.5, 0.8},
                                         RbfHyperparameters{-1.5, -0.5}, RbfHyperparameters{5.0, 1.5}}) {
    expect_gradient_matches(objective, theta);
  }
  const Dataset five = test::random_clusters(50, 6, 5, 0.8, 22);
  LaplaceMarginalLikelihood objective5(five.features, five.labels, 5, tight());
  expect_gradient_matches(objective5, {1.0, std::log(3.0)});
}

TEST(Gradient, MatchesFiniteDifferencesOnIris) {
  const std::string path = test::classification_file("iris.csv");
  if (path.empty()) GTEST_SKIP() << "iris.csv not found under " << test::data_dir() << " (set GPIPM_DATA)";
  const auto set = test::standardised(read_csv_dataset(path));
  LaplaceMarginalLikelihood objective(set.x, set.labels, set.num_classes, tight());
  expect_gradient_matches(objective, {0.0, 0.0});
  expect_gradient_matches(objective, {std::log(4.0), std::log(2.0)});
  expect_gradient_matches(objective, {4.0, 0.3});
}

}  // namespace
