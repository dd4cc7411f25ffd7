#include "gpipm_learning/lbfgs.hpp"

#include "gpipm_learning/errors.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <utility>
#include <vector>

namespace gpipm::learning {

namespace {

Eigen::VectorXd clamp(const Eigen::VectorXd& x, const Eigen::VectorXd& lo, const Eigen::VectorXd& hi) {
  return x.cwiseMax(lo).cwiseMin(hi);
}

// Gradient with the components that push against an active bound removed.
Eigen::VectorXd projected_gradient(const Eigen::VectorXd& x, const Eigen::VectorXd& g, const Eigen::VectorXd& lo,
                                   const Eigen::VectorXd& hi) {
  Eigen::VectorXd pg = g;
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    if ((x(i) <= lo(i) && g(i) > 0.0) || (x(i) >= hi(i) && g(i) < 0.0)) pg(i) = 0.0;
  }
  return pg;
}

struct Correction {
  Eigen::VectorXd s, y;
  double rho;
};

// The L-BFGS direction on the free variables (two-loop recursion); steepest descent, with the history cleared,
// when that is not a descent direction.
Eigen::VectorXd search_direction(const Eigen::VectorXd& pg, std::deque<Correction>& history) {
  Eigen::VectorXd q = pg;
  std::vector<double> alpha(history.size());
  for (std::size_t k = history.size(); k-- > 0;) {
    alpha[k] = history[k].rho * history[k].s.dot(q);
    q -= alpha[k] * history[k].y;
  }
  if (!history.empty()) q *= history.back().s.dot(history.back().y) / history.back().y.squaredNorm();
  for (std::size_t k = 0; k < history.size(); ++k) {
    const double beta = history[k].rho * history[k].y.dot(q);
    q += (alpha[k] - beta) * history[k].s;
  }
  Eigen::VectorXd d = -q;
  for (Eigen::Index i = 0; i < d.size(); ++i)
    if (pg(i) == 0.0) d(i) = 0.0;
  if (!(d.dot(pg) < 0.0)) {  // not a descent direction: restart from steepest descent
    history.clear();
    d = -pg;
  }
  return d;
}

// A point of the line search: x, f(x) and its gradient.
struct Trial {
  Eigen::VectorXd x, g;
  double value = std::numeric_limits<double>::infinity();
};

// Backtracking along d from r.x within the bounds until the Armijo condition holds; false when no step of
// max_line_search_steps gives a decrease (or the step vanishes at a bound).
bool line_search(const LbfgsObjective& f, LbfgsResult& r, const Eigen::VectorXd& d, double step,
                 const Eigen::VectorXd& lower, const Eigen::VectorXd& upper, const LbfgsOptions& options,
                 Trial& trial) {
  trial.g.resize(r.x.size());
  for (int ls = 0; ls < options.max_line_search_steps; ++ls) {
    trial.x = clamp(r.x + step * d, lower, upper);
    const Eigen::VectorXd dx = trial.x - r.x;
    if (dx.lpNorm<Eigen::Infinity>() == 0.0) return false;
    try {
      trial.value = f(trial.x, trial.g);
    } catch (const LearningError&) {
      trial.value = std::numeric_limits<double>::infinity();
    }
    ++r.evaluations;
    const double slope = r.gradient.dot(dx);
    if (std::isfinite(trial.value) && trial.g.allFinite() && trial.value <= r.value + 1e-4 * slope) return true;
    // Minimum of the quadratic through f(0), f'(0) and f(step), kept within [0.1, 0.5] of the step.
    double next = 0.5 * step;
    if (std::isfinite(trial.value)) {
      const double denom = 2.0 * (trial.value - r.value - slope);
      if (denom > 0.0) next = std::clamp(-slope * step / denom, 0.1 * step, 0.5 * step);
    }
    step = next;
  }
  return false;
}

// Moves to the accepted trial point and keeps its correction pair when the curvature condition holds.
void accept(LbfgsResult& r, Trial&& trial, std::deque<Correction>& history, int max_history) {
  ++r.iterations;
  const Eigen::VectorXd s = trial.x - r.x, y = trial.g - r.gradient;
  r.x = std::move(trial.x);
  r.value = trial.value;
  r.gradient = std::move(trial.g);
  const double sy = s.dot(y);
  if (sy > 1e-12 * s.norm() * y.norm()) {
    history.push_back({s, y, 1.0 / sy});
    if (static_cast<int>(history.size()) > max_history) history.pop_front();
  }
}

LbfgsResult start_at(const LbfgsObjective& f, const Eigen::VectorXd& x0, const Eigen::VectorXd& lower,
                     const Eigen::VectorXd& upper) {
  if (lower.size() != x0.size() || upper.size() != x0.size() || (lower.array() > upper.array()).any()) {
    throw NumericalError("minimize_lbfgs_bounded: bounds do not match the starting point or lower > upper");
  }
  LbfgsResult r;
  r.x = clamp(x0, lower, upper);
  r.gradient.resize(x0.size());
  r.value = f(r.x, r.gradient);
  r.evaluations = 1;
  if (!std::isfinite(r.value) || !r.gradient.allFinite()) {
    throw NumericalError("minimize_lbfgs_bounded: objective is not finite at the starting point");
  }
  return r;
}

}  // namespace

LbfgsResult minimize_lbfgs_bounded(const LbfgsObjective& f, const Eigen::VectorXd& x0, const Eigen::VectorXd& lower,
                                   const Eigen::VectorXd& upper, const LbfgsOptions& options,
                                   const LbfgsCallback& callback) {
  LbfgsResult r = start_at(f, x0, lower, upper);
  std::deque<Correction> history;
  while (r.iterations < options.max_iterations) {
    const Eigen::VectorXd pg = projected_gradient(r.x, r.gradient, lower, upper);
    if (pg.lpNorm<Eigen::Infinity>() < options.gradient_tolerance) {
      r.converged = true;
      r.stop_reason = "projected gradient below tolerance";
      return r;
    }
    const Eigen::VectorXd d = search_direction(pg, history);
    const double step =
        history.empty() ? options.initial_step / std::max(d.lpNorm<Eigen::Infinity>(), 1e-300) : 1.0;
    Trial trial;
    if (!line_search(f, r, d, step, lower, upper, options, trial)) {
      r.stop_reason = "line search found no decrease";
      r.converged = pg.lpNorm<Eigen::Infinity>() < std::sqrt(options.gradient_tolerance);
      return r;
    }
    const double old_value = r.value;
    accept(r, std::move(trial), history, options.history);
    if (callback) callback(r.iterations, r.x, r.value);
    if (std::abs(old_value - r.value) <= options.relative_tolerance * std::max(1.0, std::abs(r.value))) {
      r.converged = true;
      r.stop_reason = "relative change of the value below tolerance";
      return r;
    }
  }
  r.stop_reason = "iteration limit reached";
  return r;
}

}  // namespace gpipm::learning
