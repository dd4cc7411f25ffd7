#pragma once

#include "gpipm_learning/latent_prediction.hpp"

#include <Eigen/Core>

#include <cstdint>

namespace gpipm_learning {

enum class ProbabilityMethod {
  kMonteCarlo,   // average softmax over samples of the latent Gaussian (the predictive probabilities)
  kSoftmaxMean,  // softmax of the latent mean only (ignores the latent uncertainty)
};

struct ProbabilityOptions {
  ProbabilityMethod method = ProbabilityMethod::kMonteCarlo;
  int samples = 1000;          // Monte Carlo samples per test point
  std::uint64_t seed = 20160;  // fixed, so predictions are reproducible
};

// m x C class probabilities (rows sum to 1) from the latent Gaussian of each test point. Monte Carlo uses
// the same standard-normal draws for every point (deterministic for a given seed and sample count).
// Throws DataError if samples < 1 or a covariance is not a finite C x C matrix.
Eigen::MatrixXd class_probabilities(const LatentPrediction& latent, const ProbabilityOptions& options = {});

}  // namespace gpipm_learning
