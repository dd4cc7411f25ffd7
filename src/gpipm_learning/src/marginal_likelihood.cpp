#include "gpipm_learning/marginal_likelihood.hpp"

#include "gpipm_learning/errors.hpp"

#include "class_parallel.hpp"
#include "dense_linear_algebra.hpp"

#include <cmath>
#include <string>
#include <vector>

namespace gpipm::learning {

LaplaceMarginalLikelihood::LaplaceMarginalLikelihood(const Eigen::MatrixXd& inputs, const std::vector<int>& labels,
                                                     int num_classes, LaplaceOptions options)
    : options_(options) {
  if (inputs.rows() == 0) throw DataError("LaplaceMarginalLikelihood: no training examples");
  if (static_cast<std::size_t>(inputs.rows()) != labels.size()) {
    throw DataError("LaplaceMarginalLikelihood: " + std::to_string(inputs.rows()) + " inputs but " +
                    std::to_string(labels.size()) + " labels");
  }
  if (num_classes < 2) throw DataError("LaplaceMarginalLikelihood: need at least 2 classes, got " + std::to_string(num_classes));
  if (!inputs.allFinite()) throw DataError("LaplaceMarginalLikelihood: inputs contain NaN or infinite values");
  if (!(options_.jitter >= 0.0)) throw DataError("LaplaceMarginalLikelihood: jitter must be >= 0");
  targets_ = one_hot(labels, num_classes);
  squared_distances_ = gpipm::learning::squared_distances(inputs);
}

Eigen::MatrixXd LaplaceMarginalLikelihood::kernel_matrix(const RbfHyperparameters& theta) const {
  Eigen::MatrixXd k = rbf_kernel(squared_distances_, theta);
  k.diagonal().array() += options_.jitter;
  return k;
}

void LaplaceMarginalLikelihood::set_warm_start(const Eigen::MatrixXd& a) {
  if (a.rows() != targets_.rows() || a.cols() != targets_.cols()) {
    throw DataError("LaplaceMarginalLikelihood::set_warm_start: a is " + std::to_string(a.rows()) + "x" +
                    std::to_string(a.cols()) + ", expected " + std::to_string(targets_.rows()) + "x" +
                    std::to_string(targets_.cols()));
  }
  warm_a_ = a;
  has_mode_ = false;
  has_mode_derivative_ = false;
}

MarginalLikelihoodValue LaplaceMarginalLikelihood::evaluate(const RbfHyperparameters& theta, bool with_gradient) {
  if (!std::isfinite(theta.log_signal_variance) || !std::isfinite(theta.log_length_scale)) {
    throw NumericalError("LaplaceMarginalLikelihood: non-finite hyper-parameters (" +
                         std::to_string(theta.log_signal_variance) + ", " + std::to_string(theta.log_length_scale) + ")");
  }
  const SingleThreadedBlas single_threaded_blas;
  const Eigen::MatrixXd k_plain = rbf_kernel(squared_distances_, theta);
  Eigen::MatrixXd k = k_plain;
  k.diagonal().array() += options_.jitter;
  MarginalLikelihoodValue out;
  if (has_mode_ && theta.vector() == mode_theta_.vector()) {  // the mode is already known
    out.log_marginal_likelihood = mode_.log_marginal_likelihood();
    out.newton_iterations = 0;
    if (with_gradient) {
      out.gradient = log_marginal_likelihood_gradient(k_plain, k, squared_distances_, theta, targets_, mode_,
                                                      &mode_derivative_);
      has_mode_derivative_ = true;
    }
    return out;
  }

  // Warm start: the previous mode a, or a + (d a / d theta) (theta - previous theta) with
  // d a / d theta = -W d f_hat / d theta (a = y - pi at a mode), whichever has the higher Psi here.
  const Eigen::MatrixXd* start = nullptr;
  const LaplaceFactors* start_factors = nullptr;
  Eigen::MatrixXd predicted;
  if (has_mode_) {
    start = &mode_.a;
    start_factors = &mode_.factors;
    if (has_mode_derivative_) {
      const Eigen::Vector2d step = theta.vector() - mode_theta_.vector();
      const Eigen::MatrixXd df = mode_derivative_[0] * step(0) + mode_derivative_[1] * step(1);
      const Eigen::MatrixXd& pi = mode_.factors.pi;
      const Eigen::VectorXd p_df = pi.cwiseProduct(df).rowwise().sum();
      predicted = mode_.a - (pi.cwiseProduct(df) - pi.cwiseProduct(p_df.replicate(1, df.cols())));
      Eigen::MatrixXd f_old, f_predicted;
      dense::symmetric_multiply(k, mode_.a, f_old);
      dense::symmetric_multiply(k, predicted, f_predicted);
      if (predicted.allFinite() &&
          laplace_objective(f_predicted, predicted, targets_) > laplace_objective(f_old, mode_.a, targets_)) {
        start = &predicted;
      }
    }
  } else if (warm_a_.size() > 0) {
    start = &warm_a_;
  }
  LaplaceFactors workspace = std::move(spare_factors_);
  LaplaceMode found = find_laplace_mode(k, targets_, options_, start, start_factors, &workspace);
  spare_factors_ = std::move(mode_.factors);
  mode_ = std::move(found);
  warm_a_.resize(0, 0);
  has_mode_ = true;
  has_mode_derivative_ = false;
  mode_theta_ = theta;
  out.log_marginal_likelihood = mode_.log_marginal_likelihood();
  out.newton_iterations = mode_.iterations;
  out.factorizations = mode_.factorizations;
  if (with_gradient) {
    out.gradient = log_marginal_likelihood_gradient(k_plain, k, squared_distances_, theta, targets_, mode_,
                                                    &mode_derivative_);
    has_mode_derivative_ = true;
  }
  return out;
}

namespace {

// Below this a class probability's contribution to d log|I + K W| / d f is far under rounding (it is
// proportional to the probability), and computing it would divide two underflowing numbers.
constexpr double kNegligibleProbability = 1e-100;

}  // namespace

Eigen::Vector2d log_marginal_likelihood_gradient(const Eigen::MatrixXd& kernel_no_jitter, const Eigen::MatrixXd& kernel,
                                                 const Eigen::MatrixXd& squared_distances,
                                                 const RbfHyperparameters& theta, const Eigen::MatrixXd& targets,
                                                 const LaplaceMode& mode, Eigen::MatrixXd (*mode_derivative)[2]) {
  const SingleThreadedBlas single_threaded_blas;
  const LaplaceFactors& fac = mode.factors;
  const Eigen::Index n = targets.rows(), C = targets.cols();
  const Eigen::MatrixXd& pi = fac.pi;
  // dK/d(log a^2) = K without jitter; dK/d(log b) = K .* D / b^2.
  const Eigen::MatrixXd dk_length = kernel_no_jitter.cwiseProduct(squared_distances) * std::exp(-2.0 * theta.log_length_scale);
  const Eigen::MatrixXd* dk[2] = {&kernel_no_jitter, &dk_length};

  // log|I + K W| = sum_c log|B_c| + log|sum_c E_c| with B_c = I + D_c^1/2 K D_c^1/2 (Woodbury). With
  // H_c = M^-1 E_c, both parts of pi_ci d/d pi_ci are cheap:
  //   B part: 1 - [B_c^-1]_ii,  M part: |H_c e_i|^2 / pi_ci,
  // and d/d f_ie follows from d pi_ci / d f_ie = pi_ci (delta_ce - pi_ie). The trace term of the explicit
  // derivative needs Z's diagonal blocks, Z_cc = E_c - H_c' H_c, only through <Z_cc, dK>.
  Eigen::MatrixXd weighted_derivative(n, C);  // pi_ci d log|I + K W| / d pi_ci
  std::vector<Eigen::Vector2d> trace_z_dk(static_cast<std::size_t>(C));
  // Scratch n x n matrices per thread, allocated once.
  std::vector<Eigen::MatrixXd> h_scratch(static_cast<std::size_t>(class_workers(static_cast<int>(C))));
  std::vector<Eigen::MatrixXd> hth_scratch(h_scratch.size());
  for_each_class(static_cast<int>(C), [&](int c, int worker) {
    const Eigen::MatrixXd& e = fac.E[static_cast<std::size_t>(c)];
    Eigen::MatrixXd& h = h_scratch[static_cast<std::size_t>(worker)];
    Eigen::MatrixXd& hth = hth_scratch[static_cast<std::size_t>(worker)];
    h = e;
    dense::solve_lower(fac.M_lower, h, false);
    dense::gram_lower(h, hth);
    for (int j = 0; j < 2; ++j) {
      trace_z_dk[static_cast<std::size_t>(c)](j) =
          e.cwiseProduct(*dk[j]).sum() - dense::symmetric_inner_product_lower(hth, *dk[j]);
    }
    const Eigen::VectorXd column_norms = h.colwise().squaredNorm().transpose();
    for (Eigen::Index i = 0; i < n; ++i) {
      const double p = pi(i, c);
      weighted_derivative(i, c) =
          (1.0 - fac.inverse_diagonal(i, c)) + (p > kNegligibleProbability ? column_norms(i) / p : 0.0);
    }
  });
  // s2 = d log q / d f_hat = -1/2 d/df log|I + K W|.
  const Eigen::VectorXd row_sums = weighted_derivative.rowwise().sum();
  const Eigen::MatrixXd s2 = -0.5 * (weighted_derivative - pi.cwiseProduct(row_sums.replicate(1, C)));

  Eigen::MatrixXd a_and_residual(n, 2 * C);
  a_and_residual << mode.a, targets - pi;
  Eigen::Vector2d gradient;
  for (int j = 0; j < 2; ++j) {
    Eigen::MatrixXd products;  // dK [a, y - pi]
    dense::symmetric_multiply(*dk[j], a_and_residual, products);
    double trace = 0.0;
    for (const Eigen::Vector2d& t : trace_z_dk) trace += t(j);
    const double explicit_part = 0.5 * mode.a.cwiseProduct(products.leftCols(C)).sum() - 0.5 * trace;
    // d f_hat / d theta = (I + K W)^-1 dK (y - pi) = b - K Z b.
    const Eigen::MatrixXd b = products.rightCols(C);
    Eigen::MatrixXd kzb;
    dense::symmetric_multiply(kernel, apply_inverse_w_plus_k(fac, b), kzb);
    const Eigen::MatrixXd df = b - kzb;
    gradient(j) = explicit_part + s2.cwiseProduct(df).sum();
    if (mode_derivative != nullptr) (*mode_derivative)[j] = df;
  }
  return gradient;
}

}  // namespace gpipm::learning
