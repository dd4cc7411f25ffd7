#include "gpipm_learning/lbfgs.hpp"

#include "gpipm_learning/errors.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>

namespace gpipm_learning {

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

}  // namespace

LbfgsResult minimize_lbfgs_bounded(const LbfgsObjective& f, const Eigen::VectorXd& x0, const Eigen::VectorXd& lower,
                                   const Eigen::VectorXd& upper, const LbfgsOptions& options,
                                   const LbfgsCallback& callback) {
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
  std::deque<Correction> history;
  for (r.iterations = 0; r.iterations < options.max_iterations;) {
    const Eigen::VectorXd pg = projected_gradient(r.x, r.gradient, lower, upper);
    if (pg.lpNorm<Eigen::Infinity>() < options.gradient_tolerance) {
      r.converged = true;
      r.stop_reason = "projected gradient below tolerance";
      return r;
    }
    // Two-loop recursion on the free variables.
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
    double step = 1.0;
    if (history.empty()) step = options.initial_step / std::max(d.lpNorm<Eigen::Infinity>(), 1e-300);

    Eigen::VectorXd x_new, g_new(x0.size());
    double f_new = std::numeric_limits<double>::infinity();
    bool accepted = false;
    for (int ls = 0; ls < options.max_line_search_steps; ++ls) {
      x_new = clamp(r.x + step * d, lower, upper);
      const Eigen::VectorXd dx = x_new - r.x;
      if (dx.lpNorm<Eigen::Infinity>() == 0.0) break;
      try {
        f_new = f(x_new, g_new);
      } catch (const LearningError&) {
        f_new = std::numeric_limits<double>::infinity();
      }
      ++r.evaluations;
      const double slope = r.gradient.dot(dx);
      if (std::isfinite(f_new) && g_new.allFinite() && f_new <= r.value + 1e-4 * slope) {
        accepted = true;
        break;
      }
      // Minimum of the quadratic through f(0), f'(0) and f(step), kept within [0.1, 0.5] of the step.
      double next = 0.5 * step;
      if (std::isfinite(f_new)) {
        const double denom = 2.0 * (f_new - r.value - slope);
        if (denom > 0.0) next = std::clamp(-slope * step / denom, 0.1 * step, 0.5 * step);
      }
      step = next;
    }
    if (!accepted) {
      r.stop_reason = "line search found no decrease";
      r.converged = pg.lpNorm<Eigen::Infinity>() < std::sqrt(options.gradient_tolerance);
      return r;
    }
    ++r.iterations;
    const Eigen::VectorXd s = x_new - r.x, y = g_new - r.gradient;
    const double old_value = r.value;
    r.x = x_new;
    r.value = f_new;
    r.gradient = g_new;
    if (callback) callback(r.iterations, r.x, r.value);
    const double sy = s.dot(y);
    if (sy > 1e-12 * s.norm() * y.norm()) {
      history.push_back({s, y, 1.0 / sy});
      if (static_cast<int>(history.size()) > options.history) history.pop_front();
    }
    if (std::abs(old_value - f_new) <= options.relative_tolerance * std::max(1.0, std::abs(f_new))) {
      r.converged = true;
      r.stop_reason = "relative change of the value below tolerance";
      return r;
    }
  }
  r.stop_reason = "iteration limit reached";
  return r;
}

}  // namespace gpipm_learning
