#include "gpipm_learning/class_probabilities.hpp"

#include "gpipm_learning/errors.hpp"
#include "gpipm_learning/laplace_mode.hpp"

#include <Eigen/Eigenvalues>

#include <cmath>
#include <random>
#include <string>

namespace gpipm::learning {

namespace {

// Standard normal draws by Box-Muller on a 64-bit Mersenne twister: the generator is specified exactly
// by the C++ standard, std::normal_distribution is not, so this is reproducible across libraries.
Eigen::MatrixXd standard_normal(Eigen::Index rows, Eigen::Index cols, std::uint64_t seed) {
  std::mt19937_64 engine(seed);
  const double two_pi = 6.283185307179586476925286766559;
  auto uniform = [&engine]() { return (static_cast<double>(engine() >> 11) + 0.5) * 0x1.0p-53; };
  Eigen::MatrixXd z(rows, cols);
  double* data = z.data();
  const Eigen::Index count = z.size();
  for (Eigen::Index k = 0; k < count; k += 2) {
    const double r = std::sqrt(-2.0 * std::log(uniform()));
    const double angle = two_pi * uniform();
    data[k] = r * std::cos(angle);
    if (k + 1 < count) data[k + 1] = r * std::sin(angle);
  }
  return z;
}

// A square root R of a symmetric positive semi-definite matrix (S = R R'), tolerant of the tiny negative
// eigenvalues rounding can produce.
Eigen::MatrixXd psd_square_root(const Eigen::MatrixXd& s) {
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(s);
  const Eigen::VectorXd values = eig.eigenvalues().cwiseMax(0.0).cwiseSqrt();
  return eig.eigenvectors() * values.asDiagonal();
}

}  // namespace

Eigen::MatrixXd class_probabilities(const LatentPrediction& latent, const ProbabilityOptions& options) {
  const Eigen::Index m = latent.mean.rows(), C = latent.mean.cols();
  if (!latent.mean.allFinite()) throw NumericalError("class_probabilities: the latent mean contains non-finite values");
  if (options.method == ProbabilityMethod::kSoftmaxMean) return softmax_rows(latent.mean);
  if (options.samples < 1) throw DataError("class_probabilities: samples must be >= 1, got " + std::to_string(options.samples));
  if (static_cast<Eigen::Index>(latent.covariance.size()) != m) {
    throw DataError("class_probabilities: " + std::to_string(latent.covariance.size()) + " covariances for " +
                    std::to_string(m) + " test points");
  }
  const Eigen::MatrixXd z = standard_normal(options.samples, C, options.seed);  // samples x C
  Eigen::MatrixXd probabilities(m, C);
  for (Eigen::Index j = 0; j < m; ++j) {
    const Eigen::MatrixXd& cov = latent.covariance[static_cast<std::size_t>(j)];
    if (cov.rows() != C || cov.cols() != C || !cov.allFinite()) {
      throw NumericalError("class_probabilities: latent covariance of test point " + std::to_string(j) +
                           " is not a finite " + std::to_string(C) + "x" + std::to_string(C) + " matrix");
    }
    Eigen::MatrixXd f = z * psd_square_root(cov).transpose();
    f.rowwise() += latent.mean.row(j);
    probabilities.row(j) = softmax_rows(f).colwise().mean();
  }
  return probabilities;
}

ProbabilityMethod parse_probability_method(const std::string& name) {
  if (name == "mean") return ProbabilityMethod::kSoftmaxMean;
  if (name == "monte_carlo") return ProbabilityMethod::kMonteCarlo;
  throw DataError("probability method must be 'mean' or 'monte_carlo', got '" + name + "'");
}

const char* probability_method_name(ProbabilityMethod method) {
  return method == ProbabilityMethod::kSoftmaxMean ? "mean" : "monte_carlo";
}

}  // namespace gpipm::learning
