#include "test_support.hpp"

#include "gpipm_learning/csv_dataset.hpp"
#include "gpipm_learning/errors.hpp"
#include "gpipm_learning/laplace_mode.hpp"
#include "gpipm_learning/marginal_likelihood.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace gpipm::learning;
using gpipm::learning::test::classification_file;

namespace {

struct Golden {
  RbfHyperparameters theta;
  double lml, d_log_a2, d_log_b;
};

TEST(LaplaceGolden, IrisMarginalLikelihoodAndGradient) {
  const std::string path = classification_file("iris.csv");
  if (path.empty()) GTEST_SKIP() << "iris.csv not found under " << test::data_dir() << " (set GPIPM_DATA)";
  const auto set = test::standardised(read_csv_dataset(path));
  ASSERT_EQ(set.x.rows(), 150);
  LaplaceOptions options;
  options.jitter = 1e-8;
  LaplaceMarginalLikelihood objective(set.x, set.labels, set.num_classes, options);
  const Golden golden[] = {
      {{0.0, 0.0}, -60.49805854, 17.57067548, 16.69014046},
      {{std::log(4.0), std::log(2.0)}, -41.28915041, 10.65813374, -12.10126730},
  };
  for (const Golden& g : golden) {
    objective.reset_warm_start();
    const MarginalLikelihoodValue v = objective.evaluate(g.theta);
    std::printf("theta (%.6f, %.6f): lml %.10f gradient [%.10f, %.10f] (%d Newton steps)\n", g.theta.log_signal_variance,
                g.theta.log_length_scale, v.log_marginal_likelihood, v.gradient(0), v.gradient(1), v.newton_iterations);
    EXPECT_NEAR(v.log_marginal_likelihood, g.lml, 1e-6);
    EXPECT_NEAR(v.gradient(0), g.d_log_a2, 1e-6);
    EXPECT_NEAR(v.gradient(1), g.d_log_b, 1e-6);
  }
  // A warm start from another theta's mode must reach the same values.
  objective.evaluate(golden[1].theta, false);
  const MarginalLikelihoodValue warm = objective.evaluate(golden[0].theta);
  EXPECT_NEAR(warm.log_marginal_likelihood, golden[0].lml, 1e-6);
  EXPECT_NEAR(warm.gradient(0), golden[0].d_log_a2, 1e-6);
}

TEST(LaplaceMode, MarginalLikelihoodMatchesDenseFormula) {
  const Dataset data = test::random_clusters(14, 3, 3, 1.5, 7);
  LaplaceOptions options;
  options.jitter = 1e-6;
  LaplaceMarginalLikelihood objective(data.features, data.labels, 3, options);
  for (const RbfHyperparameters theta : {RbfHyperparameters{0.0, 0.0}, RbfHyperparameters{2.0, 0.5}, RbfHyperparameters{-1.0, -0.7}}) {
    const double lml = objective.evaluate(theta, false).log_marginal_likelihood;
    const Eigen::MatrixXd k = objective.kernel_matrix(theta);
    const LaplaceMode& mode = objective.mode();
    // The mode is a stationary point of Psi: K^-1 f = y - pi.
    EXPECT_LT((mode.a - (objective.targets() - mode.factors.pi)).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_LT((k * mode.a - mode.f).cwiseAbs().maxCoeff(), 1e-9);
    const double dense = test::dense_log_marginal_likelihood(k, objective.targets(), mode.f);
    EXPECT_NEAR(lml, dense, 1e-8 * std::max(1.0, std::abs(dense)));
    // Without the log|sum E_c| term (the book's listing) the value would be visibly different.
    EXPECT_GT(std::abs(mode.factors.M_lower.diagonal().array().log().sum()), 1e-3);
  }
}

TEST(LaplaceMode, ConvergesOnHardProblems) {
  // Very large signal variance with short length scale (K close to e^10 I) and with a long one
  // (nearly rank-one K): plain Newton steps overshoot here and need step halving.
  const Dataset data = test::random_clusters(60, 4, 4, 0.5, 3);
  LaplaceMarginalLikelihood objective(data.features, data.labels, 4);
  for (const RbfHyperparameters theta : {RbfHyperparameters{10.0, std::log(0.05)}, RbfHyperparameters{10.0, std::log(50.0)},
                                         RbfHyperparameters{-5.0, 0.0}, RbfHyperparameters{8.0, 0.0}}) {
    objective.reset_warm_start();
    MarginalLikelihoodValue v;
    ASSERT_NO_THROW(v = objective.evaluate(theta, true)) << "theta " << theta.log_signal_variance << ", " << theta.log_length_scale;
    EXPECT_TRUE(std::isfinite(v.log_marginal_likelihood));
    EXPECT_TRUE(v.gradient.allFinite());
    const LaplaceMode& mode = objective.mode();
    EXPECT_LT((objective.targets() - mode.factors.pi - mode.a).cwiseAbs().maxCoeff(), 1e-5);
  }
}

TEST(LaplaceMode, IterationCapIsAClearError) {
  const Dataset data = test::random_clusters(30, 2, 3, 2.0, 5);
  LaplaceOptions options;
  options.max_iterations = 1;
  LaplaceMarginalLikelihood objective(data.features, data.labels, 3, options);
  try {
    objective.evaluate({6.0, 0.0});
    FAIL() << "expected NumericalError";
  } catch (const NumericalError& e) {
    EXPECT_NE(std::string(e.what()).find("did not converge in 1 Newton iterations"), std::string::npos) << e.what();
  }
}

TEST(LaplaceMode, DuplicatePointsAreHandledByJitter) {
  Dataset data = test::random_clusters(20, 3, 2, 1.0, 11);
  // Exact copies of points, including one with a conflicting label.
  data.features.conservativeResize(24, 3);
  data.features.row(20) = data.features.row(0);
  data.features.row(21) = data.features.row(0);
  data.features.row(22) = data.features.row(5);
  data.features.row(23) = data.features.row(5);
  data.labels.insert(data.labels.end(), {data.labels[0], 1 - data.labels[0], data.labels[5], data.labels[5]});
  for (double jitter : {1e-8, 0.0}) {
    LaplaceOptions options;
    options.jitter = jitter;
    LaplaceMarginalLikelihood objective(data.features, data.labels, 2, options);
    MarginalLikelihoodValue v;
    ASSERT_NO_THROW(v = objective.evaluate({2.0, 0.0}));
    EXPECT_TRUE(std::isfinite(v.log_marginal_likelihood));
    EXPECT_TRUE(v.gradient.allFinite());
    // Identical inputs get identical latent values.
    EXPECT_LT((objective.mode().f.row(20) - objective.mode().f.row(0)).norm(), 1e-6);
  }
}

TEST(LaplaceMode, SoftmaxIsStableForHugeLatentValues) {
  Eigen::MatrixXd f(2, 3);
  f << 1000.0, 999.0, -1000.0, -800.0, -800.0, -800.0;
  const Eigen::MatrixXd p = softmax_rows(f);
  ASSERT_TRUE(p.allFinite());
  EXPECT_NEAR(p(0, 0), 1.0 / (1.0 + std::exp(-1.0)), 1e-12);
  EXPECT_NEAR(p(1, 2), 1.0 / 3.0, 1e-12);
}

}  // namespace
