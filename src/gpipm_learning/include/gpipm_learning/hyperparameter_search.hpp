#pragma once

#include "gpipm_learning/lbfgs.hpp"
#include "gpipm_learning/marginal_likelihood.hpp"
#include "gpipm_learning/rbf_kernel.hpp"

#include <functional>
#include <vector>

namespace gpipm::learning {

struct HyperparameterSearchOptions {
  // Starting points (deterministic, spread over the box). Each is screened by its marginal likelihood
  // alone (no gradient); L-BFGS then runs from the `optimised_starts` best of them.
  int restarts = 3;
  int optimised_starts = 1;
  double min_log_signal_variance = -5.0;
  double max_log_signal_variance = 10.0;
  // The length scale stays within [min_factor, max_factor] times the median pairwise distance.
  double min_length_scale_factor = 1e-3;
  double max_length_scale_factor = 1e3;
  LbfgsOptions lbfgs = [] {
    LbfgsOptions o;
    o.max_iterations = 40;
    o.gradient_tolerance = 1e-4;
    o.relative_tolerance = 1e-9;
    o.initial_step = 0.5;
    return o;
  }();
};

struct HyperparameterProgress {
  int restart = 0;    // 0-based starting point
  int iteration = 0;  // L-BFGS iteration within that restart (0 = the screened starting point)
  RbfHyperparameters theta;
  double log_marginal_likelihood = 0.0;
};
using HyperparameterProgressCallback = std::function<void(const HyperparameterProgress&)>;

struct HyperparameterSearchResult {
  RbfHyperparameters theta;
  double log_marginal_likelihood = 0.0;
  int evaluations = 0;  // marginal likelihood evaluations in all (screening, L-BFGS and the final mode)
  int gradient_evaluations = 0;  // those of them that also computed the gradient
  std::vector<RbfHyperparameters> starts;
  std::vector<double> start_values;    // screened log marginal likelihood of each start (-inf if it failed)
  std::vector<double> restart_values;  // best value reached from each start (its screened value if not optimised)
};

// Box in (log a^2, log b): lower bounds in .first, upper in .second.
std::pair<Eigen::Vector2d, Eigen::Vector2d> hyperparameter_bounds(double median_distance,
                                                                   const HyperparameterSearchOptions& options);

// `count` deterministic starting points inside the bounds around (log a^2 = 0, b = median distance).
std::vector<RbfHyperparameters> hyperparameter_starts(double median_distance, int count,
                                                      const HyperparameterSearchOptions& options);

// Maximises the approximate log marginal likelihood over theta: screens every start, then runs bounded
// L-BFGS from the best `optimised_starts` of them. Starts that fail numerically are skipped; throws
// NumericalError if all of them fail. On return `objective` holds the mode at the best theta.
HyperparameterSearchResult optimise_hyperparameters(LaplaceMarginalLikelihood& objective,
                                                    const HyperparameterSearchOptions& options = {},
                                                    const HyperparameterProgressCallback& progress = {});

}  // namespace gpipm::learning
