#include "gpipm_learning/rbf_kernel.hpp"

#include "gpipm_learning/errors.hpp"

#include "dense_linear_algebra.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace gpipm::learning {

Eigen::MatrixXd squared_distances(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  if (a.cols() != b.cols()) {
    throw DataError("squared_distances: points have " + std::to_string(a.cols()) + " and " + std::to_string(b.cols()) +
                    " features");
  }
  // |x|^2 + |y|^2 - 2 x.y is one matrix product; rounding can make it slightly negative, so clamp.
  const Eigen::VectorXd na = a.rowwise().squaredNorm();
  const Eigen::VectorXd nb = b.rowwise().squaredNorm();
  Eigen::MatrixXd d;
  dense::multiply_by_transpose(a, b, d);  // n x m x dim flops, the bulk of the work: BLAS
  d *= -2.0;
  d.colwise() += na;
  d.rowwise() += nb.transpose();
  return d.cwiseMax(0.0);
}

Eigen::MatrixXd squared_distances(const Eigen::MatrixXd& a) {
  Eigen::MatrixXd d = squared_distances(a, a);
  d = 0.5 * (d + d.transpose()).eval();
  d.diagonal().setZero();
  return d;
}

double median_distance(const Eigen::MatrixXd& squared_distances) {
  const Eigen::Index n = squared_distances.rows();
  if (n < 2) return 0.0;
  std::vector<double> values;
  values.reserve(static_cast<std::size_t>(n * (n - 1) / 2));
  for (Eigen::Index j = 0; j < n; ++j)
    for (Eigen::Index i = j + 1; i < n; ++i) values.push_back(std::sqrt(squared_distances(i, j)));
  const std::size_t mid = values.size() / 2;
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(mid), values.end());
  return values[mid];
}

Eigen::MatrixXd rbf_kernel(const Eigen::MatrixXd& squared_distances, const RbfHyperparameters& theta) {
  const double a2 = std::exp(theta.log_signal_variance);
  const double inv_two_b2 = 0.5 * std::exp(-2.0 * theta.log_length_scale);
  return (a2 * (-inv_two_b2 * squared_distances.array()).exp()).matrix();
}

}  // namespace gpipm::learning
