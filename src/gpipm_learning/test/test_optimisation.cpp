#include "test_support.hpp"

#include "gpipm_learning/csv_dataset.hpp"
#include "gpipm_learning/gp_classifier.hpp"
#include "gpipm_learning/lbfgs.hpp"
#include "gpipm_learning/stratified_folds.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace gpipm::learning;

namespace {

double rosenbrock(const Eigen::VectorXd& x, Eigen::VectorXd& g) {
  g.resize(2);
  const double a = 1.0 - x(0), b = x(1) - x(0) * x(0);
  g(0) = -2.0 * a - 400.0 * x(0) * b;
  g(1) = 200.0 * b;
  return a * a + 100.0 * b * b;
}

TEST(Lbfgs, FindsTheRosenbrockMinimum) {
  LbfgsOptions o;
  o.max_iterations = 200;
  o.gradient_tolerance = 1e-8;
  o.relative_tolerance = 0.0;
  const LbfgsResult r = minimize_lbfgs_bounded(rosenbrock, Eigen::Vector2d(-1.2, 1.0), Eigen::Vector2d(-5, -5),
                                               Eigen::Vector2d(5, 5), o);
  EXPECT_TRUE(r.converged) << r.stop_reason;
  EXPECT_NEAR(r.x(0), 1.0, 1e-6);
  EXPECT_NEAR(r.x(1), 1.0, 1e-6);
}

TEST(Lbfgs, StopsAtAnActiveBound) {
  // The unconstrained minimum (1, 1) lies outside the box; the constrained one is on x1 = 0.5, x0 ~ sqrt(0.5).
  const LbfgsResult r = minimize_lbfgs_bounded(rosenbrock, Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(-2, -2),
                                               Eigen::Vector2d(2, 0.5));
  EXPECT_DOUBLE_EQ(r.x(1), 0.5);
  EXPECT_NEAR(r.x(0), 0.7071, 2e-3);
  EXPECT_LT(r.gradient(1), 0.0);  // the objective still falls beyond the bound: the bound is what holds x1
}

TEST(HyperparameterSearch, ImprovesTheLikelihoodAndReportsProgress) {
  const Dataset data = test::random_clusters(60, 3, 3, 1.0, 41);
  FitOptions options;
  int calls = 0;
  double first = 0.0, best = -1e300;
  const GpClassifier model = GpClassifier::fit(data, options, [&](const HyperparameterProgress& p) {
    if (calls++ == 0) first = p.log_marginal_likelihood;
    best = std::max(best, p.log_marginal_likelihood);
    EXPECT_GE(p.restart, 0);
    EXPECT_LT(p.restart, options.search.restarts);
  });
  EXPECT_GT(calls, options.search.restarts);
  EXPECT_GE(model.report().log_marginal_likelihood, first);
  EXPECT_NEAR(model.report().log_marginal_likelihood, best, 1e-9);
  // At the optimum the gradient vanishes (or theta sits on a bound).
  LaplaceMarginalLikelihood objective(model.standardized_inputs(), model.labels(), 3);
  const Eigen::Vector2d g = objective.evaluate(model.theta()).gradient;
  EXPECT_LT(g.lpNorm<Eigen::Infinity>(), 1e-2);
}

TEST(CrossValidation, IrisFiveFoldStratifiedAccuracy) {
  const std::string path = test::classification_file("iris.csv");
  if (path.empty()) GTEST_SKIP() << "iris.csv not found under " << test::data_dir() << " (set GPIPM_DATA)";
  const Dataset iris = read_csv_dataset(path);
  const auto folds = stratified_folds(iris.labels, 5, 2016);
  std::size_t correct = 0;
  for (const auto& fold : folds) {
    const Dataset train = iris.subset(complement_indices(iris.size(), fold));
    const Dataset test_set = iris.subset(fold);
    const GpClassifier model = GpClassifier::fit(train);
    const Prediction p = model.predict(test_set.features);
    const std::vector<int> truth = model.model_labels(test_set);
    for (std::size_t i = 0; i < truth.size(); ++i) correct += p.labels[i] == truth[i];
    std::printf("fold: theta (%.4f, %.4f) lml %.4f, %d evaluations, %.2f s\n", model.theta().log_signal_variance,
                model.theta().log_length_scale, model.report().log_marginal_likelihood, model.report().evaluations,
                model.report().seconds);
  }
  const double accuracy = static_cast<double>(correct) / static_cast<double>(iris.size());
  std::printf("iris 5-fold stratified accuracy: %.4f\n", accuracy);
  EXPECT_GE(accuracy, 0.93);
}

}  // namespace
