#pragma once

#include "gpipm_learning/latent_prediction.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <string>

namespace gpipm::learning {

enum class ProbabilityMethod {
  kMonteCarlo,   // average softmax over samples of the latent Gaussian (the predictive probabilities)
  kSoftmaxMean,  // softmax of the latent mean only (ignores the latent uncertainty)
};

// The default is the softmax of the latent mean. Averaging over the Laplace posterior (Monte Carlo) is the
// textbook predictive, but at the marginal-likelihood optimum a^2 is large (e^6-e^7), the softmax saturates at
// the training points, W is near 0 and the latent Gaussian keeps almost the prior variance, so the average pulls
// every probability towards uniform: measured on the same cross-validation folds, expected calibration error
// 0.15-0.50 with Monte Carlo against 0.01-0.09 with the mean, and accuracy equal or better with the mean
// (digits: 280 against 273 of 300). The sorting policy thresholds the confidence, so calibration matters.
struct ProbabilityOptions {
  ProbabilityMethod method = ProbabilityMethod::kSoftmaxMean;
  int samples = 1000;          // Monte Carlo samples per test point
  std::uint64_t seed = 20160;  // fixed, so predictions are reproducible
};

// m x C class probabilities (rows sum to 1) from the latent Gaussian of each test point. Monte Carlo uses
// the same standard-normal draws for every point (deterministic for a given seed and sample count).
// Throws DataError if samples < 1 or a covariance is not a finite C x C matrix.
Eigen::MatrixXd class_probabilities(const LatentPrediction& latent, const ProbabilityOptions& options = {});

// "mean" or "monte_carlo" (as parameters and command options spell them); throws DataError naming the value.
ProbabilityMethod parse_probability_method(const std::string& name);
const char* probability_method_name(ProbabilityMethod method);

}  // namespace gpipm::learning
