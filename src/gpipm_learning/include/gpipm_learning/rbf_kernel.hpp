#pragma once

#include <Eigen/Core>

namespace gpipm::learning {

// Hyper-parameters of the shared RBF kernel k(x1,x2) = a^2 exp(-|x1-x2|^2 / (2 b^2)), in the log space
// in which they are optimised: theta = (log a^2, log b).
struct RbfHyperparameters {
  double log_signal_variance = 0.0;  // log a^2
  double log_length_scale = 0.0;     // log b

  Eigen::Vector2d vector() const { return {log_signal_variance, log_length_scale}; }
  static RbfHyperparameters from_vector(const Eigen::Vector2d& theta) { return {theta(0), theta(1)}; }
};

// Squared Euclidean distances between the rows of `a` (n x d) and the rows of `b` (m x d), n x m, never
// negative. They do not depend on the hyper-parameters, so callers compute them once.
Eigen::MatrixXd squared_distances(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b);
// The symmetric n x n version for one set, with an exactly zero diagonal.
Eigen::MatrixXd squared_distances(const Eigen::MatrixXd& a);

// Median of the pairwise (non-squared) distances i < j of a symmetric squared-distance matrix; used to
// place the length-scale bounds and starting points. Zero if there are fewer than two points.
double median_distance(const Eigen::MatrixXd& squared_distances);

// a^2 exp(-D / (2 b^2)) elementwise for a matrix of squared distances D (no jitter).
Eigen::MatrixXd rbf_kernel(const Eigen::MatrixXd& squared_distances, const RbfHyperparameters& theta);

}  // namespace gpipm::learning
