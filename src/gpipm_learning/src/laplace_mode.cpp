#include "gpipm_learning/laplace_mode.hpp"

#include "gpipm_learning/errors.hpp"

#include "class_parallel.hpp"
#include "dense_linear_algebra.hpp"
#include "laplace_mode_search.hpp"

#include <cmath>
#include <string>
#include <vector>

namespace gpipm::learning {

Eigen::MatrixXd one_hot(const std::vector<int>& labels, int num_classes) {
  Eigen::MatrixXd y = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(labels.size()), num_classes);
  for (std::size_t i = 0; i < labels.size(); ++i) {
    if (labels[i] < 0 || labels[i] >= num_classes) {
      throw DataError("one_hot: label " + std::to_string(labels[i]) + " of example " + std::to_string(i) +
                      " outside [0, " + std::to_string(num_classes) + ")");
    }
    y(static_cast<Eigen::Index>(i), labels[i]) = 1.0;
  }
  return y;
}

Eigen::MatrixXd softmax_rows(const Eigen::MatrixXd& f) {
  Eigen::MatrixXd p = f.colwise() - f.rowwise().maxCoeff();
  p = p.array().exp().matrix();
  p.array().colwise() /= p.rowwise().sum().array();
  return p;
}

namespace {

double sum_log_sum_exp(const Eigen::MatrixXd& f) {
  const Eigen::VectorXd row_max = f.rowwise().maxCoeff();
  const Eigen::VectorXd sums = (f.colwise() - row_max).array().exp().rowwise().sum();
  return (row_max.array() + sums.array().log()).sum();
}

double sum_log_diagonal(const Eigen::MatrixXd& lower) { return lower.diagonal().array().log().sum(); }

}  // namespace

double laplace_objective(const Eigen::MatrixXd& f, const Eigen::MatrixXd& a, const Eigen::MatrixXd& y) {
  return -0.5 * a.cwiseProduct(f).sum() + y.cwiseProduct(f).sum() - sum_log_sum_exp(f);
}

void factorize_laplace_into(const Eigen::MatrixXd& K, const Eigen::MatrixXd& f, LaplaceFactors& out) {
  const Eigen::Index n = f.rows(), C = f.cols();
  if (K.rows() != n || K.cols() != n) {
    throw DataError("factorize_laplace: kernel matrix is " + std::to_string(K.rows()) + "x" + std::to_string(K.cols()) +
                    " for " + std::to_string(n) + " examples");
  }
  out.pi = softmax_rows(f);
  out.E.resize(static_cast<std::size_t>(C));
  out.inverse_diagonal.resize(n, C);
  out.half_log_det = 0.0;
  std::vector<double> class_log_det(static_cast<std::size_t>(C), 0.0);
  for_each_class(static_cast<int>(C), [&](int c, int) {
    const Eigen::VectorXd sd = out.pi.col(c).cwiseSqrt();
    Eigen::MatrixXd& e = out.E[static_cast<std::size_t>(c)];
    e.resize(n, n);
    // B_c = I + D^1/2 K D^1/2 (lower triangle), factorised and inverted in place: chol, then L^-T L^-1
    // from the triangular inverse (about n^3 flops in all, a third of solving against the identity and
    // multiplying out).
    for (Eigen::Index j = 0; j < n; ++j) {
      e.col(j).tail(n - j) = K.col(j).tail(n - j).cwiseProduct(sd.tail(n - j)) * sd(j);
      e(j, j) += 1.0;
    }
    if (!dense::cholesky_lower(e)) {
      throw NumericalError("Laplace factorisation: I + D^1/2 K D^1/2 of class " + std::to_string(c) +
                           " is not positive definite (kernel matrix contains non-finite values?)");
    }
    class_log_det[static_cast<std::size_t>(c)] = sum_log_diagonal(e);
    dense::inverse_from_cholesky_lower(e);
    out.inverse_diagonal.col(c) = e.diagonal();
    // E_c = D^1/2 B_c^-1 D^1/2, made fully symmetric.
    for (Eigen::Index j = 0; j < n; ++j) e.col(j).tail(n - j) = e.col(j).tail(n - j).cwiseProduct(sd.tail(n - j)) * sd(j);
    dense::copy_lower_to_upper(e);
  });
  // Summed in class order, so the result does not depend on the threads.
  for (double v : class_log_det) out.half_log_det += v;
  out.M_lower = out.E[0];
  for (Eigen::Index c = 1; c < C; ++c) out.M_lower += out.E[static_cast<std::size_t>(c)];
  if (!dense::cholesky_lower(out.M_lower)) {
    throw NumericalError("Laplace factorisation: sum_c E_c is not positive definite");
  }
  out.M_lower.triangularView<Eigen::StrictlyUpper>().setZero();
  out.half_log_det += sum_log_diagonal(out.M_lower);
}

LaplaceFactors factorize_laplace(const Eigen::MatrixXd& K, const Eigen::MatrixXd& f) {
  LaplaceFactors out;
  factorize_laplace_into(K, f, out);
  return out;
}

Eigen::MatrixXd apply_inverse_w_plus_k(const LaplaceFactors& fac, const Eigen::MatrixXd& b) {
  // (W^-1 + K)^-1 b = E b - E R (M M')^-1 R' E b (GPML section 3.5), without nC x nC matrices.
  const Eigen::Index n = b.rows(), C = b.cols();
  Eigen::MatrixXd eb(n, C);
  for (Eigen::Index c = 0; c < C; ++c)
    dense::symmetric_multiply_vector(fac.E[static_cast<std::size_t>(c)], b.col(c).data(), eb.col(c).data());
  Eigen::MatrixXd t = eb.rowwise().sum();
  dense::solve_lower(fac.M_lower, t, false);
  dense::solve_lower(fac.M_lower, t, true);
  Eigen::VectorXd et(n);
  for (Eigen::Index c = 0; c < C; ++c) {
    dense::symmetric_multiply_vector(fac.E[static_cast<std::size_t>(c)], t.data(), et.data());
    eb.col(c) -= et;
  }
  return eb;
}

Eigen::MatrixXd solve_laplace_newton_system(const Eigen::MatrixXd& K, const LaplaceFactors& fac, const Eigen::MatrixXd& g) {
  // (I + W K)^-1 g = g - (W^-1 + K)^-1 K g.
  Eigen::MatrixXd kg;
  dense::symmetric_multiply(K, g, kg);
  return g - apply_inverse_w_plus_k(fac, kg);
}

LaplaceMode find_laplace_mode(const Eigen::MatrixXd& K, const Eigen::MatrixXd& y, const LaplaceOptions& options,
                              const Eigen::MatrixXd* initial_a, const LaplaceFactors* initial_factors,
                              LaplaceFactors* workspace) {
  ModeSearch search(K, y, options, workspace != initial_factors ? workspace : nullptr);
  const SingleThreadedBlas single_threaded_blas;
  search.warm_start(initial_a, initial_factors);
  return search.run();
}

}  // namespace gpipm::learning
