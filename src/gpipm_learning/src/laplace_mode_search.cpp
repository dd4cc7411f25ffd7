#include "laplace_mode_search.hpp"

#include "gpipm_learning/errors.hpp"

#include "dense_linear_algebra.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <utility>

namespace gpipm::learning {

int backtrack(ModePoint& to, const ModePoint& from, const Eigen::MatrixXd& y, int max_halvings, double slack) {
  int halvings = 0;
  while (!(to.psi >= from.psi - slack) && halvings < max_halvings) {
    to.a = 0.5 * (to.a + from.a);
    to.f = 0.5 * (to.f + from.f);
    to.psi = laplace_objective(to.f, to.a, y);
    ++halvings;
  }
  return halvings;
}

bool StallTest::stalled(double gradient, bool last_step_stale) {
  if (gradient < 0.5 * best_gradient_) {
    best_gradient_ = gradient;
    steps_without_progress_ = 0;
    return false;
  }
  return !last_step_stale && ++steps_without_progress_ >= 3 && gradient < kTolerance;
}

ModeSearch::ModeSearch(const Eigen::MatrixXd& K, const Eigen::MatrixXd& y, const LaplaceOptions& options,
                       LaplaceFactors* workspace)
    : K_(K), y_(y), options_(options) {
  const Eigen::Index n = y.rows(), C = y.cols();
  if (K.rows() != n || K.cols() != n) {
    throw DataError("find_laplace_mode: kernel matrix is " + std::to_string(K.rows()) + "x" + std::to_string(K.cols()) +
                    " for " + std::to_string(n) + " examples");
  }
  if (!K.allFinite()) throw NumericalError("find_laplace_mode: the kernel matrix contains non-finite values");
  point_.a = Eigen::MatrixXd::Zero(n, C);
  point_.f = Eigen::MatrixXd::Zero(n, C);
  point_.psi = laplace_objective(point_.f, point_.a, y);
  if (workspace != nullptr) factors_ = std::move(*workspace);
}

bool ModeSearch::warm_start(const Eigen::MatrixXd* initial_a, const LaplaceFactors* initial_factors) {
  const Eigen::Index n = y_.rows(), C = y_.cols();
  if (initial_a == nullptr || initial_a->rows() != n || initial_a->cols() != C || !initial_a->allFinite())
    return false;
  ModePoint start;
  dense::symmetric_multiply(K_, *initial_a, start.f);
  start.psi = laplace_objective(start.f, *initial_a, y_);
  if (!(start.psi > point_.psi)) return false;
  start.a = *initial_a;
  point_ = std::move(start);
  if (initial_factors != nullptr && initial_factors->pi.rows() == n && initial_factors->pi.cols() == C &&
      static_cast<Eigen::Index>(initial_factors->E.size()) == C && initial_factors->M_lower.rows() == n &&
      options_.reuse_factors_ratio > 0.0) {
    active_ = initial_factors;
    have_factors_ = true;
  }
  return true;
}

LaplaceMode ModeSearch::run() {
  for (int iteration = 0;; ++iteration)
    if (iterate(iteration) == Next::done) return finish(iteration);
}

// One Newton iteration from the current point: the convergence tests, then a step a_new = a + (I + W K)^-1 dPsi/df
// (the same as algorithm 3.3's (I + W K)^-1 (W f + y - pi) when W is taken at f), backtracked.
ModeSearch::Next ModeSearch::iterate(int iteration) {
  const Eigen::MatrixXd pi = softmax_rows(point_.f);
  const Eigen::MatrixXd g = y_ - pi - point_.a;  // dPsi/df
  const double gradient = g.cwiseAbs().maxCoeff();
  if (polish_steps_ > 0 && !(gradient <= polished_gradient_)) {  // the last polishing step did not help
    point_ = std::move(polished_);
    factors_current_ = polished_factors_current_;
    return Next::done;
  }
  const bool polishing = gradient < options_.gradient_tolerance;
  if (polishing && !keep_polishing(gradient)) return Next::done;
  if (stall_.stalled(gradient, last_step_stale_)) return Next::done;
  if (iteration >= options_.max_iterations) {
    std::ostringstream msg;
    msg << "Laplace mode search did not converge in " << options_.max_iterations
        << " Newton iterations (max |dPsi/df| = " << gradient << ", tolerance " << options_.gradient_tolerance << ")";
    throw NumericalError(msg.str());
  }
  refresh_factors(polishing, gradient);
  const bool stale = !factors_current_;
  ModePoint trial;
  trial.a = point_.a + solve_laplace_newton_system(K_, *active_, g);
  dense::symmetric_multiply(K_, trial.a, trial.f);
  trial.psi = laplace_objective(trial.f, trial.a, y_);
  // Step halving guards the early iterations. Close to the mode Newton converges quadratically and the change in
  // Psi drowns in its rounding, so there a step may lower Psi by a few ulps of its terms.
  const double slack = (gradient < 1e-4 ? 1e-10 : 1e-14) * std::max(1.0, std::abs(point_.psi));
  const int halvings = backtrack(trial, point_, y_, options_.max_step_halvings, slack);
  if (!(trial.psi >= point_.psi - slack)) return rejected(iteration, gradient, polishing, stale);
  point_ = std::move(trial);
  previous_gradient_ = gradient;
  last_step_stale_ = stale;
  factors_current_ = false;
  // A halved step means the quadratic model was poor here: do not keep extrapolating with it.
  if (halvings > 0 && stale) force_factorization_ = true;
  return Next::step;
}

// Converged. The log determinant's error is linear in the remaining gradient (summed over all n C latent values), so
// a few more steps with the factors at hand (cheap, no factorisation) push the gradient well below the tolerance;
// this keeps the marginal likelihood smooth in theta to ~1e-9, which the optimiser's line search needs near the
// optimum. False: stop here.
bool ModeSearch::keep_polishing(double gradient) {
  const bool stalled = polish_steps_ > 0 && !(gradient <= options_.reuse_factors_ratio * previous_gradient_);
  if (!have_factors_ || stalled || gradient < 1e-3 * options_.gradient_tolerance || polish_steps_ >= 4 ||
      options_.reuse_factors_ratio <= 0.0)
    return false;
  ++polish_steps_;
  polished_ = point_;
  polished_gradient_ = gradient;
  polished_factors_current_ = factors_current_;
  return true;
}

// Factors at this point unless older ones still converge fast enough (LaplaceOptions::reuse_factors_ratio).
void ModeSearch::refresh_factors(bool polishing, double gradient) {
  const bool slow = last_step_stale_ && !(gradient <= options_.reuse_factors_ratio * previous_gradient_);
  if (!polishing && !factors_current_ &&
      (!have_factors_ || slow || force_factorization_ || options_.reuse_factors_ratio <= 0.0))
    factorize_here();
  force_factorization_ = false;
}

// No step size increased Psi.
ModeSearch::Next ModeSearch::rejected(int iteration, double gradient, bool polishing, bool stale) {
  if (polishing) return Next::done;  // rounding level: keep the converged point
  if (stale) {  // the older factors gave a poor direction: retry with factors at this point
    force_factorization_ = true;
    last_step_stale_ = false;
    return Next::step;
  }
  if (gradient < StallTest::kTolerance) return Next::done;
  std::ostringstream msg;
  msg << "Laplace mode search stalled after " << iteration << " Newton iterations: no step increases Psi (max |dPsi/df| = "
      << gradient << ")";
  throw NumericalError(msg.str());
}

void ModeSearch::factorize_here() {
  factorize_laplace_into(K_, point_.f, factors_);
  ++factorizations_;
  active_ = &factors_;
  have_factors_ = factors_current_ = true;
}

LaplaceMode ModeSearch::finish(int iteration) {
  if (!factors_current_) factorize_here();
  LaplaceMode mode;
  mode.a = std::move(point_.a);
  mode.f = std::move(point_.f);
  mode.psi = point_.psi;
  mode.iterations = iteration;
  mode.factorizations = factorizations_;
  mode.factors = std::move(factors_);
  return mode;
}

}  // namespace gpipm::learning
