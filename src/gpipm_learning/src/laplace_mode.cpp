#include "gpipm_learning/laplace_mode.hpp"

#include "gpipm_learning/errors.hpp"

#include "class_parallel.hpp"
#include "dense_linear_algebra.hpp"

#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace gpipm_learning {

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

namespace {

// factorize_laplace into `out`, reusing its matrices' storage when the sizes match (a mode search
// factorises many times; fresh n x n allocations would be page-faulted in every time).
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

}  // namespace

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
  const Eigen::Index n = y.rows(), C = y.cols();
  if (K.rows() != n || K.cols() != n) {
    throw DataError("find_laplace_mode: kernel matrix is " + std::to_string(K.rows()) + "x" + std::to_string(K.cols()) +
                    " for " + std::to_string(n) + " examples");
  }
  if (!K.allFinite()) throw NumericalError("find_laplace_mode: the kernel matrix contains non-finite values");
  const SingleThreadedBlas single_threaded_blas;
  LaplaceMode mode;
  mode.a = Eigen::MatrixXd::Zero(n, C);
  mode.f = Eigen::MatrixXd::Zero(n, C);
  mode.psi = laplace_objective(mode.f, mode.a, y);
  bool warm = false;
  if (initial_a != nullptr && initial_a->rows() == n && initial_a->cols() == C && initial_a->allFinite()) {
    Eigen::MatrixXd f0;
    dense::symmetric_multiply(K, *initial_a, f0);
    const double psi0 = laplace_objective(f0, *initial_a, y);
    if (psi0 > mode.psi) {
      mode.a = *initial_a;
      mode.f = std::move(f0);
      mode.psi = psi0;
      warm = true;
    }
  }
  // Rounding puts a floor under the reachable gradient (ill-conditioned K); when the gradient is already
  // small and has stopped shrinking for a few plain Newton steps, the current point is the mode to working
  // precision.
  const double stall_tolerance = 1e-5;
  double best_gradient = std::numeric_limits<double>::infinity();
  int steps_without_progress = 0;
  // `factors` belong to an earlier iterate (`factors_current`: to this one); `previous_gradient` is the
  // gradient before the last step and `last_step_stale` says whether that step used older factors.
  LaplaceFactors factors;
  if (workspace != nullptr && workspace != initial_factors) factors = std::move(*workspace);
  const LaplaceFactors* active = nullptr;  // `factors` or `initial_factors`
  bool have_factors = false, factors_current = false, last_step_stale = false, force_factorization = false;
  double previous_gradient = std::numeric_limits<double>::infinity();
  // The point before the latest polishing step, restored if that step made the gradient larger.
  int polish_steps = 0;
  Eigen::MatrixXd polished_a, polished_f;
  double polished_psi = 0.0, polished_gradient = 0.0;
  bool polished_factors_current = false;
  if (warm && initial_factors != nullptr && initial_factors->pi.rows() == n && initial_factors->pi.cols() == C &&
      static_cast<Eigen::Index>(initial_factors->E.size()) == C && initial_factors->M_lower.rows() == n &&
      options.reuse_factors_ratio > 0.0) {
    active = initial_factors;
    have_factors = true;
  }
  auto factorize_here = [&] {
    factorize_laplace_into(K, mode.f, factors);
    ++mode.factorizations;
    active = &factors;
    have_factors = factors_current = true;
  };
  auto finish = [&](int iteration) {
    mode.iterations = iteration;
    if (!factors_current) factorize_here();
    mode.factors = std::move(factors);
    return std::move(mode);  // `mode` is captured, so without the move this would copy all factors
  };
  for (int iteration = 0;; ++iteration) {
    const Eigen::MatrixXd pi = softmax_rows(mode.f);
    const Eigen::MatrixXd g = y - pi - mode.a;  // dPsi/df
    const double gradient = g.cwiseAbs().maxCoeff();
    // Converged. The log determinant's error is linear in the remaining gradient (summed over all n C
    // latent values), so a few more steps with the factors at hand (cheap, no factorisation) push the
    // gradient well below the tolerance; this keeps the marginal likelihood smooth in theta to ~1e-9,
    // which the optimiser's line search needs near the optimum.
    if (polish_steps > 0 && !(gradient <= polished_gradient)) {  // the last polishing step did not help
      mode.a = std::move(polished_a);
      mode.f = std::move(polished_f);
      mode.psi = polished_psi;
      factors_current = polished_factors_current;
      return finish(iteration);
    }
    const bool polishing = gradient < options.gradient_tolerance;
    if (polishing) {
      const bool stalled = polish_steps > 0 && !(gradient <= options.reuse_factors_ratio * previous_gradient);
      if (!have_factors || stalled || gradient < 1e-3 * options.gradient_tolerance || polish_steps >= 4 ||
          options.reuse_factors_ratio <= 0.0) {
        return finish(iteration);
      }
      ++polish_steps;
      polished_a = mode.a;
      polished_f = mode.f;
      polished_psi = mode.psi;
      polished_gradient = gradient;
      polished_factors_current = factors_current;
    }
    if (gradient < 0.5 * best_gradient) {
      best_gradient = gradient;
      steps_without_progress = 0;
    } else if (!last_step_stale && ++steps_without_progress >= 3 && gradient < stall_tolerance) {
      return finish(iteration);
    }
    if (iteration >= options.max_iterations) {
      std::ostringstream msg;
      msg << "Laplace mode search did not converge in " << options.max_iterations
          << " Newton iterations (max |dPsi/df| = " << gradient << ", tolerance " << options.gradient_tolerance << ")";
      throw NumericalError(msg.str());
    }
    const bool slow = last_step_stale && !(gradient <= options.reuse_factors_ratio * previous_gradient);
    if (!polishing && !factors_current &&
        (!have_factors || slow || force_factorization || options.reuse_factors_ratio <= 0.0)) {
      factorize_here();
    }
    force_factorization = false;
    const bool stale = !factors_current;
    // Newton step: a_new = a + (I + W K)^-1 dPsi/df, the same as algorithm 3.3's
    // (I + W K)^-1 (W f + y - pi) when W is taken at f.
    Eigen::MatrixXd a_new = mode.a + solve_laplace_newton_system(K, *active, g);
    Eigen::MatrixXd f_new;
    dense::symmetric_multiply(K, a_new, f_new);
    double psi_new = laplace_objective(f_new, a_new, y);
    // Step halving guards the early iterations. Close to the mode Newton converges quadratically and the
    // change in Psi drowns in its rounding, so there a step may lower Psi by a few ulps of its terms.
    const double slack = (gradient < 1e-4 ? 1e-10 : 1e-14) * std::max(1.0, std::abs(mode.psi));
    int halvings = 0;
    while (!(psi_new >= mode.psi - slack) && halvings < options.max_step_halvings) {
      a_new = 0.5 * (a_new + mode.a);
      f_new = 0.5 * (f_new + mode.f);
      psi_new = laplace_objective(f_new, a_new, y);
      ++halvings;
    }
    if (!(psi_new >= mode.psi - slack)) {
      if (polishing) return finish(iteration);  // rounding level: keep the converged point
      if (stale) {  // the older factors gave a poor direction: retry with factors at this point
        force_factorization = true;
        last_step_stale = false;
        continue;
      }
      if (gradient < stall_tolerance) return finish(iteration);
      std::ostringstream msg;
      msg << "Laplace mode search stalled after " << iteration << " Newton iterations: no step increases Psi (max |dPsi/df| = "
          << gradient << ")";
      throw NumericalError(msg.str());
    }
    mode.a = std::move(a_new);
    mode.f = std::move(f_new);
    mode.psi = psi_new;
    previous_gradient = gradient;
    last_step_stale = stale;
    factors_current = false;
    // A halved step means the quadratic model was poor here: do not keep extrapolating with it.
    if (halvings > 0 && stale) force_factorization = true;
  }
}

}  // namespace gpipm_learning
