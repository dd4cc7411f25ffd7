#pragma once

#include "gpipm_learning/laplace_mode.hpp"
#include "gpipm_learning/rbf_kernel.hpp"

#include <Eigen/Core>

#include <vector>

namespace gpipm::learning {

struct MarginalLikelihoodValue {
  double log_marginal_likelihood = 0.0;
  Eigen::Vector2d gradient = Eigen::Vector2d::Zero();  // d/d(log a^2), d/d(log b); zero unless requested
  int newton_iterations = 0;
  int factorizations = 0;  // of the mode search (see LaplaceMode::factorizations)
};

// The approximate log marginal likelihood of the multi-class Laplace model and its analytic gradient
// with respect to theta = (log a^2, log b), for fixed training inputs and labels. The squared distances
// are computed once; each evaluation warm-starts the Newton search from the previous mode, moved to
// first order towards the new theta when the previous evaluation computed the gradient (which gives
// d f_hat / d theta), and lets its first steps use the previous mode's factors.
class LaplaceMarginalLikelihood {
 public:
  // `inputs` n x d (already standardised if wanted), labels in [0, num_classes). Throws DataError on
  // empty or non-finite inputs, mismatched sizes or labels out of range.
  LaplaceMarginalLikelihood(const Eigen::MatrixXd& inputs, const std::vector<int>& labels, int num_classes,
                            LaplaceOptions options = {});

  MarginalLikelihoodValue evaluate(const RbfHyperparameters& theta, bool with_gradient = true);

  // Mode of the latest evaluate() (empty before the first).
  const LaplaceMode& mode() const { return mode_; }
  // Whether mode() is a converged mode, and at which hyper-parameters. evaluate() at the same theta reuses
  // it instead of searching again.
  bool has_mode() const { return has_mode_; }
  const RbfHyperparameters& mode_theta() const { return mode_theta_; }
  // Kernel matrix with jitter for theta.
  Eigen::MatrixXd kernel_matrix(const RbfHyperparameters& theta) const;

  const Eigen::MatrixXd& squared_distances() const { return squared_distances_; }
  const Eigen::MatrixXd& targets() const { return targets_; }
  const LaplaceOptions& options() const { return options_; }
  // Forget the previous mode, so the next evaluation starts from f = 0.
  void reset_warm_start() {
    has_mode_ = false;
    has_mode_derivative_ = false;
  }
  // The next evaluation starts the Newton search from f = K a (if that is better than f = 0), e.g. the
  // `mode().a` of an earlier evaluation at the same or nearby hyper-parameters. DataError on a size mismatch.
  void set_warm_start(const Eigen::MatrixXd& a);

 private:
  Eigen::MatrixXd squared_distances_;
  Eigen::MatrixXd targets_;  // n x C one-hot
  LaplaceOptions options_;
  LaplaceMode mode_;
  LaplaceFactors spare_factors_;  // storage of an older mode's factors, reused by the next evaluation
  bool has_mode_ = false;  // mode_ is a converged mode at mode_theta_ (else only warm_a_ may be set)
  RbfHyperparameters mode_theta_;
  Eigen::MatrixXd warm_a_;  // from set_warm_start, used once
  // d f_hat / d theta_j at mode_ (from the latest gradient), for the first-order warm start.
  Eigen::MatrixXd mode_derivative_[2];
  bool has_mode_derivative_ = false;
};

// Gradient of log q(y|X,theta) at a converged mode: the explicit part 1/2 a' dK a - 1/2 tr((W^-1+K)^-1 dK)
// plus the implicit part through f_hat, both through the algorithm 3.3 factors (no nC x nC matrices).
// `kernel_no_jitter` is a^2 exp(-D/(2b^2)), `kernel` the same plus jitter on the diagonal. About 2 C n^3
// flops, split over threads by class. If `mode_derivative` is given, it receives d f_hat / d theta_j
// (n x C each), which the gradient computes anyway.
Eigen::Vector2d log_marginal_likelihood_gradient(const Eigen::MatrixXd& kernel_no_jitter, const Eigen::MatrixXd& kernel,
                                                 const Eigen::MatrixXd& squared_distances,
                                                 const RbfHyperparameters& theta, const Eigen::MatrixXd& targets,
                                                 const LaplaceMode& mode, Eigen::MatrixXd (*mode_derivative)[2] = nullptr);

}  // namespace gpipm::learning
