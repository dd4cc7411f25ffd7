#pragma once

#include <Eigen/Core>

#include <functional>
#include <string>

namespace gpipm::learning {

struct LbfgsOptions {
  int max_iterations = 100;
  int history = 6;                   // stored correction pairs
  double gradient_tolerance = 1e-5;  // stop when the projected gradient's max norm is below this
  double relative_tolerance = 1e-10; // ... or when an iteration changes the value by less than this, relatively
  int max_line_search_steps = 30;
  double initial_step = 1.0;         // max-norm of the first step (later steps use the L-BFGS scaling)
};

struct LbfgsResult {
  Eigen::VectorXd x;
  double value = 0.0;
  Eigen::VectorXd gradient;
  int iterations = 0;
  int evaluations = 0;
  bool converged = false;
  std::string stop_reason;
};

// f(x, gradient): returns the value and writes the gradient. It may throw LearningError for points
// where it cannot be evaluated; the line search then treats the point as infinitely bad.
using LbfgsObjective = std::function<double(const Eigen::VectorXd& x, Eigen::VectorXd& gradient)>;
using LbfgsCallback = std::function<void(int iteration, const Eigen::VectorXd& x, double value)>;

// Minimises f over the box [lower, upper] with limited-memory BFGS: the search direction is restricted to
// the variables not held at a bound, steps are projected onto the box, and a backtracking (Armijo) line
// search with safeguarded quadratic interpolation picks the step. Throws NumericalError if f cannot be
// evaluated at the (clamped) starting point.
LbfgsResult minimize_lbfgs_bounded(const LbfgsObjective& f, const Eigen::VectorXd& x0, const Eigen::VectorXd& lower,
                                   const Eigen::VectorXd& upper, const LbfgsOptions& options = {},
                                   const LbfgsCallback& callback = {});

}  // namespace gpipm::learning
