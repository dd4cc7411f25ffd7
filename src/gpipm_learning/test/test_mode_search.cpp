// The fast paths of the Laplace mode search and the marginal likelihood: factors by triangular inversion,
// Newton steps that reuse older factors, warm starts from nearby hyper-parameters, the per-class threads,
// and the screening hyper-parameter search. Each is checked against a plain or dense reference.
#include "test_support.hpp"

#include "gpipm_learning/errors.hpp"
#include "gpipm_learning/hyperparameter_search.hpp"
#include "gpipm_learning/laplace_mode.hpp"
#include "gpipm_learning/marginal_likelihood.hpp"

#include "../src/class_parallel.hpp"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <stdexcept>
#include <vector>

extern "C" int openblas_get_num_threads(void) __attribute__((weak));

using namespace gpipm::learning;

namespace {

// W = diag(pi) - Pi Pi' as a dense nC x nC matrix (class-major blocks, as the latent vector f(:)).
Eigen::MatrixXd dense_w(const Eigen::MatrixXd& pi) {
  const Eigen::Index n = pi.rows(), C = pi.cols();
  Eigen::MatrixXd w = Eigen::MatrixXd::Zero(n * C, n * C);
  for (Eigen::Index c = 0; c < C; ++c)
    for (Eigen::Index d = 0; d < C; ++d)
      for (Eigen::Index i = 0; i < n; ++i) w(c * n + i, d * n + i) = (c == d ? pi(i, c) : 0.0) - pi(i, c) * pi(i, d);
  return w;
}

Eigen::MatrixXd block_diagonal(const Eigen::MatrixXd& k, Eigen::Index C) {
  const Eigen::Index n = k.rows();
  Eigen::MatrixXd big = Eigen::MatrixXd::Zero(n * C, n * C);
  for (Eigen::Index c = 0; c < C; ++c) big.block(c * n, c * n, n, n) = k;
  return big;
}

Eigen::VectorXd stacked(const Eigen::MatrixXd& m) { return Eigen::Map<const Eigen::VectorXd>(m.data(), m.size()); }

TEST(LaplaceFactors, MatchTheirDefinitions) {
  const Dataset data = test::random_clusters(18, 3, 3, 1.0, 71);
  LaplaceMarginalLikelihood objective(data.features, data.labels, 3);
  const Eigen::MatrixXd k = objective.kernel_matrix({1.5, 0.2});
  Eigen::MatrixXd f = 2.0 * Eigen::MatrixXd::Random(18, 3);
  f(0, 0) = 40.0;  // one nearly certain example: probabilities near 0 and 1
  const LaplaceFactors fac = factorize_laplace(k, f);
  Eigen::MatrixXd sum_e = Eigen::MatrixXd::Zero(18, 18);
  for (Eigen::Index c = 0; c < 3; ++c) {
    const Eigen::VectorXd sd = fac.pi.col(c).cwiseSqrt();
    const Eigen::MatrixXd b = Eigen::MatrixXd::Identity(18, 18) + sd.asDiagonal() * k * sd.asDiagonal();
    const Eigen::MatrixXd b_inverse = b.inverse();
    const Eigen::MatrixXd e = sd.asDiagonal() * b_inverse * sd.asDiagonal();
    EXPECT_LT((fac.E[static_cast<std::size_t>(c)] - e).cwiseAbs().maxCoeff(), 1e-12) << "class " << c;
    EXPECT_LT((fac.inverse_diagonal.col(c) - b_inverse.diagonal()).cwiseAbs().maxCoeff(), 1e-12) << "class " << c;
    sum_e += e;
  }
  EXPECT_LT((fac.M_lower * fac.M_lower.transpose() - sum_e).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_EQ(fac.M_lower.triangularView<Eigen::StrictlyUpper>().toDenseMatrix().cwiseAbs().maxCoeff(), 0.0);
  const Eigen::MatrixXd i_plus_kw = Eigen::MatrixXd::Identity(54, 54) + block_diagonal(k, 3) * dense_w(fac.pi);
  EXPECT_NEAR(fac.half_log_det, 0.5 * std::log(i_plus_kw.determinant()), 1e-10);
}

TEST(LaplaceFactors, NewtonSystemSolveMatchesTheDenseInverse) {
  const Dataset data = test::random_clusters(15, 2, 4, 1.0, 72);
  LaplaceMarginalLikelihood objective(data.features, data.labels, 4);
  const Eigen::MatrixXd k = objective.kernel_matrix({2.0, 0.0});
  const Eigen::MatrixXd f = Eigen::MatrixXd::Random(15, 4);
  const LaplaceFactors fac = factorize_laplace(k, f);
  const Eigen::MatrixXd g = Eigen::MatrixXd::Random(15, 4);
  const Eigen::MatrixXd x = solve_laplace_newton_system(k, fac, g);
  const Eigen::MatrixXd system = Eigen::MatrixXd::Identity(60, 60) + dense_w(fac.pi) * block_diagonal(k, 4);
  const Eigen::VectorXd expected = system.lu().solve(stacked(g));
  EXPECT_LT((stacked(x) - expected).cwiseAbs().maxCoeff(), 1e-10);
}

// The same mode, value and gradient whether every Newton step refactorises or steps reuse older factors.
TEST(ModeSearch, ReusedFactorsGiveThePlainNewtonResult) {
  const Dataset data = test::random_clusters(80, 5, 4, 0.8, 61);
  LaplaceOptions plain;
  plain.reuse_factors_ratio = 0.0;
  LaplaceMarginalLikelihood reference(data.features, data.labels, 4, plain);
  LaplaceMarginalLikelihood fast(data.features, data.labels, 4);
  int plain_factorizations = 0, fast_factorizations = 0;
  for (const RbfHyperparameters theta : {RbfHyperparameters{0.0, 0.5}, RbfHyperparameters{4.0, 1.0},
                                         RbfHyperparameters{8.0, 1.5}, RbfHyperparameters{-2.0, 0.0}}) {
    reference.reset_warm_start();
    fast.reset_warm_start();
    const MarginalLikelihoodValue a = reference.evaluate(theta);
    const MarginalLikelihoodValue b = fast.evaluate(theta);
    plain_factorizations += a.factorizations;
    fast_factorizations += b.factorizations;
    EXPECT_NEAR(b.log_marginal_likelihood, a.log_marginal_likelihood, 1e-8 * std::abs(a.log_marginal_likelihood));
    for (int j = 0; j < 2; ++j) EXPECT_NEAR(b.gradient(j), a.gradient(j), 1e-6 * std::max(1.0, std::abs(a.gradient(j))));
    EXPECT_LT((fast.mode().f - reference.mode().f).cwiseAbs().maxCoeff(), 1e-7);
    // Plain Newton factorises once per step and once at the mode.
    EXPECT_EQ(a.factorizations, a.newton_iterations + 1);
  }
  EXPECT_LT(fast_factorizations, plain_factorizations);
}

// Warm starts (first-order prediction from the previous gradient, previous factors for the first steps)
// reach the cold-start values, for small and large jumps in theta.
TEST(ModeSearch, WarmStartsFromOtherHyperparametersMatchColdStarts) {
  const Dataset data = test::random_clusters(70, 4, 3, 1.0, 62);
  LaplaceMarginalLikelihood warm(data.features, data.labels, 3);
  LaplaceMarginalLikelihood cold(data.features, data.labels, 3);
  const RbfHyperparameters path[] = {{1.0, 0.5}, {1.02, 0.49}, {1.5, 0.8}, {6.0, 1.2}, {6.001, 1.2}, {-1.0, -0.5}};
  for (const RbfHyperparameters& theta : path) {
    const MarginalLikelihoodValue w = warm.evaluate(theta);
    cold.reset_warm_start();
    const MarginalLikelihoodValue c = cold.evaluate(theta);
    EXPECT_NEAR(w.log_marginal_likelihood, c.log_marginal_likelihood, 1e-8 * std::abs(c.log_marginal_likelihood))
        << "theta " << theta.log_signal_variance << ", " << theta.log_length_scale;
    for (int j = 0; j < 2; ++j) EXPECT_NEAR(w.gradient(j), c.gradient(j), 1e-6 * std::max(1.0, std::abs(c.gradient(j))));
  }
  // The same theta again reuses the mode.
  const MarginalLikelihoodValue first = warm.evaluate({2.0, 0.3});
  const MarginalLikelihoodValue again = warm.evaluate({2.0, 0.3});
  EXPECT_EQ(again.newton_iterations, 0);
  EXPECT_EQ(again.log_marginal_likelihood, first.log_marginal_likelihood);
  EXPECT_EQ(again.gradient, first.gradient);
  EXPECT_TRUE(warm.has_mode());
  EXPECT_EQ(warm.mode_theta().vector(), Eigen::Vector2d(2.0, 0.3));
}

TEST(ModeSearch, SetWarmStartChecksTheSize) {
  const Dataset data = test::random_clusters(12, 2, 3, 1.0, 63);
  LaplaceMarginalLikelihood objective(data.features, data.labels, 3);
  EXPECT_THROW(objective.set_warm_start(Eigen::MatrixXd::Zero(12, 2)), DataError);
  const MarginalLikelihoodValue v = objective.evaluate({1.0, 0.0});
  const Eigen::MatrixXd a = objective.mode().a;
  objective.set_warm_start(a);
  EXPECT_FALSE(objective.has_mode());
  const MarginalLikelihoodValue again = objective.evaluate({1.0, 0.0});
  EXPECT_LE(again.newton_iterations, 1);  // started at its own mode
  EXPECT_NEAR(again.log_marginal_likelihood, v.log_marginal_likelihood, 1e-9);
}

TEST(ClassParallel, EveryClassOnceAndTheLowestIndexErrorWins) {
  const int count = 13;
  std::vector<int> calls(count, 0);
  std::atomic<int> total{0};
  for_each_class(count, [&](int c, int worker) {
    ++calls[static_cast<std::size_t>(c)];
    ++total;
    ASSERT_GE(worker, 0);
    ASSERT_LT(worker, class_workers(count));
  });
  for (int c = 0; c < count; ++c) EXPECT_EQ(calls[static_cast<std::size_t>(c)], 1) << "class " << c;
  EXPECT_EQ(total.load(), count);

  total = 0;
  try {
    for_each_class(count, [&](int c, int) {
      ++total;
      if (c == 4 || c == 9) throw std::runtime_error("class " + std::to_string(c));
    });
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "class 4");
  }
  EXPECT_EQ(total.load(), count);  // the other classes still ran
}

TEST(ClassParallel, BlasThreadCountIsRestored) {
  if (openblas_get_num_threads == nullptr) GTEST_SKIP() << "the BLAS in use is not OpenBLAS";
  const int before = openblas_get_num_threads();
  {
    const SingleThreadedBlas outer;
    EXPECT_EQ(openblas_get_num_threads(), 1);
    {
      const SingleThreadedBlas inner;
      EXPECT_EQ(openblas_get_num_threads(), 1);
    }
    EXPECT_EQ(openblas_get_num_threads(), 1);
  }
  EXPECT_EQ(openblas_get_num_threads(), before);
}

TEST(HyperparameterSearch, ScreensEveryStartAndOptimisesTheBest) {
  const Dataset data = test::random_clusters(50, 3, 3, 1.0, 64);
  const auto set = test::standardised(data);
  for (int optimised : {1, 2}) {
    LaplaceMarginalLikelihood objective(set.x, set.labels, 3);
    HyperparameterSearchOptions options;
    options.restarts = 4;
    options.optimised_starts = optimised;
    std::vector<HyperparameterProgress> seen;
    const HyperparameterSearchResult r =
        optimise_hyperparameters(objective, options, [&](const HyperparameterProgress& p) { seen.push_back(p); });
    ASSERT_EQ(r.start_values.size(), 4u);
    ASSERT_GE(seen.size(), 5u);
    for (int k = 0; k < 4; ++k) {  // screening comes first, one report per start
      EXPECT_EQ(seen[static_cast<std::size_t>(k)].restart, k);
      EXPECT_EQ(seen[static_cast<std::size_t>(k)].iteration, 0);
      EXPECT_EQ(seen[static_cast<std::size_t>(k)].log_marginal_likelihood, r.start_values[static_cast<std::size_t>(k)]);
    }
    std::vector<int> order = {0, 1, 2, 3};
    std::sort(order.begin(), order.end(), [&](int i, int j) {
      return r.start_values[static_cast<std::size_t>(i)] > r.start_values[static_cast<std::size_t>(j)];
    });
    std::vector<bool> optimised_restart(4, false);
    for (std::size_t s = 4; s < seen.size(); ++s) optimised_restart[static_cast<std::size_t>(seen[s].restart)] = true;
    for (int rank = 0; rank < 4; ++rank) {
      EXPECT_EQ(optimised_restart[static_cast<std::size_t>(order[static_cast<std::size_t>(rank)])], rank < optimised)
          << "start ranked " << rank;
    }
    EXPECT_GE(r.log_marginal_likelihood, r.start_values[static_cast<std::size_t>(order[0])]);
    EXPECT_GT(r.gradient_evaluations, 0);
    EXPECT_LT(r.gradient_evaluations, r.evaluations);
    // The objective is left at the best mode.
    EXPECT_EQ(objective.mode_theta().vector(), r.theta.vector());
    EXPECT_NEAR(objective.mode().log_marginal_likelihood(), r.log_marginal_likelihood, 1e-9);
  }
}

}  // namespace
