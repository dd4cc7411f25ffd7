#pragma once

#include "gpipm_learning/laplace_mode.hpp"

#include <Eigen/Core>

#include <vector>

namespace gpipm::learning {

// Gaussian approximation of the latent values at m test points (GPML algorithm 3.4).
struct LatentPrediction {
  Eigen::MatrixXd mean;                     // m x C
  std::vector<Eigen::MatrixXd> covariance;  // m matrices C x C
};

// Latent mean K*' (y - pi) and covariance diag(k**) - Q*' (K + W^-1)^-1 Q* for all test points at once,
// through the algorithm 3.3 factors at the mode (W is never inverted).
// `cross_kernel` is n x m (training x test), `self_variance` the m prior variances k(x*, x*).
LatentPrediction predict_latent(const LaplaceFactors& factors, const Eigen::MatrixXd& targets,
                                const Eigen::MatrixXd& cross_kernel, const Eigen::VectorXd& self_variance);

}  // namespace gpipm::learning
