// The named steps of the Laplace mode search (laplace_mode_search.hpp): backtracking, the rounding stall, the warm
// start, and the search they make up.
#include "test_support.hpp"

#include "gpipm_learning/errors.hpp"
#include "gpipm_learning/laplace_mode.hpp"
#include "gpipm_learning/marginal_likelihood.hpp"

#include "../src/laplace_mode_search.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <initializer_list>
#include <limits>

using namespace gpipm::learning;

namespace {

struct Problem {
  Eigen::MatrixXd K, y;
};

Problem problem(int n, int classes, unsigned seed) {
  const Dataset data = test::random_clusters(n, 3, classes, 1.0, seed);
  LaplaceMarginalLikelihood objective(data.features, data.labels, classes);
  return {objective.kernel_matrix({2.0, 0.3}), one_hot(data.labels, classes)};
}

ModePoint at(const Problem& p, const Eigen::MatrixXd& a) {
  ModePoint point;
  point.a = a;
  point.f = p.K * a;
  point.psi = laplace_objective(point.f, point.a, p.y);
  return point;
}

TEST(Backtrack, HalvesAnOvershootingStepUntilPsiDoesNotDrop) {
  const Problem p = problem(20, 3, 81);
  const ModePoint from = at(p, Eigen::MatrixXd::Zero(20, 3));
  // Along the gradient at a = 0 (uphill), but far too far.
  ModePoint to = at(p, 1e3 * (p.y - Eigen::MatrixXd::Constant(20, 3, 1.0 / 3)));
  ASSERT_LT(to.psi, from.psi);
  const int halvings = backtrack(to, from, p.y, 40, 0.0);
  EXPECT_GT(halvings, 0);
  EXPECT_GE(to.psi, from.psi);
  EXPECT_NEAR(to.psi, laplace_objective(to.f, to.a, p.y), 1e-12);  // Psi of the point it stopped at
}

TEST(Backtrack, KeepsAStepThatIncreasesPsiAndStopsAtTheLimit) {
  const Problem p = problem(20, 3, 82);
  const ModePoint from = at(p, Eigen::MatrixXd::Zero(20, 3));
  ModePoint uphill = at(p, 0.01 * (p.y - Eigen::MatrixXd::Constant(20, 3, 1.0 / 3)));
  ASSERT_GT(uphill.psi, from.psi);
  EXPECT_EQ(backtrack(uphill, from, p.y, 40, 0.0), 0);
  ModePoint downhill = at(p, -100.0 * p.y);
  const double psi = downhill.psi;
  EXPECT_EQ(backtrack(downhill, from, p.y, 0, 0.0), 0);  // no halvings allowed: left as it was
  EXPECT_EQ(downhill.psi, psi);
}

TEST(StallTest, OnlySmallGradientsThatStopHalvingOverPlainStepsStall) {
  StallTest shrinking;
  for (double g = 1e-6; g > 1e-12; g *= 0.4) EXPECT_FALSE(shrinking.stalled(g, false));
  StallTest flat;
  EXPECT_FALSE(flat.stalled(1e-6, false));  // the first sets the best gradient
  EXPECT_FALSE(flat.stalled(1e-6, false));
  EXPECT_FALSE(flat.stalled(1e-6, true));  // a step with older factors does not count
  EXPECT_FALSE(flat.stalled(1e-6, false));
  EXPECT_TRUE(flat.stalled(1e-6, false));  // the third plain step without progress
  StallTest large;
  for (int k = 0; k < 10; ++k) EXPECT_FALSE(large.stalled(1e-2, false));  // above StallTest::kTolerance
}

TEST(ModeSearch, WarmStartTakesOnlyAFiniteBetterStartOfTheRightSize) {
  const Problem p = problem(15, 3, 83);
  const LaplaceMode mode = find_laplace_mode(p.K, p.y, LaplaceOptions{});
  const LaplaceOptions options;
  const Eigen::MatrixXd wrong_size = Eigen::MatrixXd::Zero(15, 2);
  Eigen::MatrixXd not_finite = mode.a;
  not_finite(3, 1) = std::numeric_limits<double>::quiet_NaN();
  const Eigen::MatrixXd worse = -100.0 * p.y;
  for (const Eigen::MatrixXd* start : std::initializer_list<const Eigen::MatrixXd*>{&wrong_size, &not_finite, &worse}) {
    ModeSearch search(p.K, p.y, options, nullptr);
    EXPECT_FALSE(search.warm_start(start, nullptr));
  }
  ModeSearch search(p.K, p.y, options, nullptr);
  EXPECT_FALSE(search.warm_start(nullptr, nullptr));
  ModeSearch from_mode(p.K, p.y, options, nullptr);
  EXPECT_TRUE(from_mode.warm_start(&mode.a, nullptr));
  const LaplaceMode again = from_mode.run();
  EXPECT_EQ(again.iterations, 0);  // converged where it started
  EXPECT_EQ(again.factorizations, 1);  // only the factors at the mode
  EXPECT_LT((again.f - mode.f).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(ModeSearch, ReachesTheModeOfPlainNewtonAndRejectsABadKernel) {
  const Problem p = problem(30, 4, 84);
  LaplaceOptions plain;
  plain.reuse_factors_ratio = 0.0;
  ModeSearch reference(p.K, p.y, plain, nullptr);
  const LaplaceMode a = reference.run();
  ModeSearch fast(p.K, p.y, LaplaceOptions{}, nullptr);
  const LaplaceMode b = fast.run();
  EXPECT_LT((b.f - a.f).cwiseAbs().maxCoeff(), 1e-7);
  EXPECT_NEAR(b.log_marginal_likelihood(), a.log_marginal_likelihood(), 1e-8 * std::abs(a.log_marginal_likelihood()));
  EXPECT_LT((p.y - softmax_rows(b.f) - b.a).cwiseAbs().maxCoeff(), LaplaceOptions{}.gradient_tolerance);
  Eigen::MatrixXd bad = p.K;
  bad(0, 0) = std::numeric_limits<double>::infinity();
  EXPECT_THROW(ModeSearch(bad, p.y, plain, nullptr), NumericalError);
  EXPECT_THROW(ModeSearch(p.K.topLeftCorner(29, 29), p.y, plain, nullptr), DataError);
}

}  // namespace
