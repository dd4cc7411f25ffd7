#include "test_support.hpp"

#include "gpipm_learning/class_probabilities.hpp"
#include "gpipm_learning/gp_classifier.hpp"
#include "gpipm_learning/marginal_likelihood.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <gtest/gtest.h>

#include <cmath>

using namespace gpipm::learning;

namespace {

GpClassifier small_model(std::uint64_t seed) {
  FitOptions options;
  options.optimise = false;
  options.theta = {1.0, 0.3};
  return GpClassifier::fit(test::random_clusters(45, 2, 3, 1.5, seed), options);
}

// Expected softmax under N(mean, cov) in 3 dimensions by tensor Gauss-Hermite quadrature.
Eigen::VectorXd quadrature_probabilities(const Eigen::VectorXd& mean, const Eigen::MatrixXd& cov) {
  // Nodes and weights of the 40-point rule from the symmetric tridiagonal Jacobi matrix (Golub-Welsch).
  const int q = 40;
  Eigen::MatrixXd jacobi = Eigen::MatrixXd::Zero(q, q);
  for (int i = 1; i < q; ++i) jacobi(i, i - 1) = jacobi(i - 1, i) = std::sqrt(i / 2.0);
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(jacobi);
  const Eigen::VectorXd nodes = eig.eigenvalues() * std::sqrt(2.0);  // for the standard normal weight
  const Eigen::VectorXd weights = eig.eigenvectors().row(0).transpose().array().square();
  const Eigen::MatrixXd root = cov.llt().matrixL();
  Eigen::VectorXd p = Eigen::VectorXd::Zero(3);
  for (int a = 0; a < q; ++a)
    for (int b = 0; b < q; ++b)
      for (int c = 0; c < q; ++c) {
        const Eigen::Vector3d z(nodes(a), nodes(b), nodes(c));
        const Eigen::VectorXd f = mean + root * z;
        const Eigen::VectorXd e = (f.array() - f.maxCoeff()).exp();
        p += weights(a) * weights(b) * weights(c) * e / e.sum();
      }
  return p;
}

TEST(Prediction, LatentMomentsMatchDenseFormulas) {
  const Dataset data = test::random_clusters(18, 2, 3, 1.5, 4);
  FitOptions options;
  options.optimise = false;
  options.theta = {0.5, 0.2};
  options.standardize = false;
  const GpClassifier model = GpClassifier::fit(data, options);
  Eigen::MatrixXd test_points(2, 2);
  test_points << 0.3, -0.2, 2.0, 1.0;
  const LatentPrediction latent = model.predict_latent(test_points);
  // Dense reference: mean = Q*' K^-1 f, cov = k** I - Q*' (K + W^-1)^-1 Q*, with (K + W^-1)^-1 written as
  // W (I + K W)^-1 so that the singular W is not inverted.
  const Eigen::Index n = 18, C = 3, N = n * C;
  const Eigen::MatrixXd k = rbf_kernel(squared_distances(model.standardized_inputs()), model.theta()) +
                            model.jitter() * Eigen::MatrixXd::Identity(n, n);
  const Eigen::MatrixXd pi = softmax_rows(model.latent_mode());
  Eigen::MatrixXd big_k = Eigen::MatrixXd::Zero(N, N), big_pi = Eigen::MatrixXd::Zero(N, n);
  Eigen::VectorXd pi_vec(N);
  for (Eigen::Index c = 0; c < C; ++c) {
    big_k.block(c * n, c * n, n, n) = k;
    for (Eigen::Index i = 0; i < n; ++i) big_pi(c * n + i, i) = pi_vec(c * n + i) = pi(i, c);
  }
  const Eigen::MatrixXd w = Eigen::MatrixXd(pi_vec.asDiagonal()) - big_pi * big_pi.transpose();
  const Eigen::MatrixXd z = w * (Eigen::MatrixXd::Identity(N, N) + big_k * w).inverse();
  const Eigen::MatrixXd cross = rbf_kernel(squared_distances(model.standardized_inputs(), test_points), model.theta());
  for (Eigen::Index j = 0; j < 2; ++j) {
    Eigen::MatrixXd q = Eigen::MatrixXd::Zero(N, C);
    for (Eigen::Index c = 0; c < C; ++c) q.block(c * n, c, n, 1) = cross.col(j);
    Eigen::VectorXd y_minus_pi(N);
    const Eigen::MatrixXd targets = one_hot(model.labels(), 3);
    for (Eigen::Index c = 0; c < C; ++c)
      for (Eigen::Index i = 0; i < n; ++i) y_minus_pi(c * n + i) = targets(i, c) - pi(i, c);
    const Eigen::VectorXd mean = q.transpose() * y_minus_pi;
    const Eigen::MatrixXd cov = std::exp(model.theta().log_signal_variance) * Eigen::MatrixXd::Identity(C, C) -
                                q.transpose() * z * q;
    EXPECT_LT((latent.mean.row(j).transpose() - mean).cwiseAbs().maxCoeff(), 1e-8);
    EXPECT_LT((latent.covariance[static_cast<std::size_t>(j)] - cov).cwiseAbs().maxCoeff(), 1e-8);
  }
}

TEST(Prediction, BatchEqualsOneAtATime) {
  const GpClassifier model = small_model(8);
  const Eigen::MatrixXd points = test::random_clusters(7, 2, 3, 1.5, 99).features;
  const LatentPrediction batch = model.predict_latent(points);
  for (Eigen::Index j = 0; j < points.rows(); ++j) {
    const LatentPrediction one = model.predict_latent(points.row(j));
    EXPECT_LT((one.mean.row(0) - batch.mean.row(j)).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_LT((one.covariance[0] - batch.covariance[static_cast<std::size_t>(j)]).cwiseAbs().maxCoeff(), 1e-12);
  }
}

TEST(Prediction, MonteCarloProbabilitiesSumToOneAndConverge) {
  const GpClassifier model = small_model(9);
  Eigen::MatrixXd points(3, 2);
  points << 0.0, 0.0, 3.0, -3.0, -1.0, 2.5;
  const LatentPrediction latent = model.predict_latent(points);
  std::vector<double> errors;
  for (int samples : {100, 10000, 400000}) {
    ProbabilityOptions options;
    options.method = ProbabilityMethod::kMonteCarlo;
    options.samples = samples;
    const Eigen::MatrixXd p = class_probabilities(latent, options);
    double worst = 0.0;
    for (Eigen::Index j = 0; j < p.rows(); ++j) {
      EXPECT_NEAR(p.row(j).sum(), 1.0, 1e-12);
      EXPECT_TRUE((p.row(j).array() >= 0.0).all());
      const Eigen::VectorXd exact = quadrature_probabilities(latent.mean.row(j).transpose(), latent.covariance[static_cast<std::size_t>(j)]);
      EXPECT_NEAR(exact.sum(), 1.0, 1e-10);
      worst = std::max(worst, (p.row(j).transpose() - exact).cwiseAbs().maxCoeff());
    }
    errors.push_back(worst);
    // A generous multiple of the Monte Carlo standard error 0.5 / sqrt(samples).
    EXPECT_LT(worst, 3.0 / std::sqrt(static_cast<double>(samples))) << samples << " samples";
  }
  EXPECT_LT(errors.back(), errors.front());
  // Same seed, same answer; another seed, a (slightly) different one.
  ProbabilityOptions a, b;
  a.method = b.method = ProbabilityMethod::kMonteCarlo;
  b.seed = a.seed + 1;
  EXPECT_EQ(class_probabilities(latent, a), class_probabilities(latent, a));
  EXPECT_NE(class_probabilities(latent, a), class_probabilities(latent, b));
}

TEST(Prediction, SoftmaxOfMeanByDefaultAndLabels) {
  const GpClassifier model = small_model(10);
  const Eigen::MatrixXd points = test::random_clusters(20, 2, 3, 1.5, 10).features;
  const Prediction p = model.predict(points);  // the default: softmax of the latent mean
  EXPECT_LT((p.probabilities - softmax_rows(p.latent.mean)).cwiseAbs().maxCoeff(), 1e-15);
  for (Eigen::Index j = 0; j < points.rows(); ++j) {
    Eigen::Index best;
    const double top = p.probabilities.row(j).maxCoeff(&best);
    EXPECT_EQ(p.labels[static_cast<std::size_t>(j)], best);
    EXPECT_EQ(p.confidence(j), top);
  }
  // Far from all training data the prediction falls back to the prior: latent mean 0 and variance a^2, so
  // uniform probabilities with either method.
  Eigen::MatrixXd far(1, 2);
  far << 1e3, -1e3;
  ProbabilityOptions monte_carlo;
  monte_carlo.method = ProbabilityMethod::kMonteCarlo;
  for (const ProbabilityOptions& o : {ProbabilityOptions{}, monte_carlo}) {
    const Prediction pf = model.predict(far, o);
    EXPECT_NEAR(pf.latent.covariance[0](0, 0), std::exp(model.theta().log_signal_variance), 1e-9);
    EXPECT_LT((pf.probabilities.array() - 1.0 / 3.0).abs().maxCoeff(), 0.05) << probability_method_name(o.method);
  }
  EXPECT_THROW(parse_probability_method("median"), DataError);
  EXPECT_EQ(parse_probability_method("monte_carlo"), ProbabilityMethod::kMonteCarlo);
}

}  // namespace
