#include "gpipm_learning/hyperparameter_search.hpp"

#include "gpipm_learning/errors.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace gpipm::learning {

std::pair<Eigen::Vector2d, Eigen::Vector2d> hyperparameter_bounds(double median_distance,
                                                                   const HyperparameterSearchOptions& options) {
  // All points identical gives no scale; fall back to unit distances rather than log(0).
  const double scale = median_distance > 0.0 && std::isfinite(median_distance) ? median_distance : 1.0;
  const Eigen::Vector2d lower(options.min_log_signal_variance, std::log(options.min_length_scale_factor * scale));
  const Eigen::Vector2d upper(options.max_log_signal_variance, std::log(options.max_length_scale_factor * scale));
  return {lower, upper};
}

std::vector<RbfHyperparameters> hyperparameter_starts(double median_distance, int count,
                                                      const HyperparameterSearchOptions& options) {
  const auto [lower, upper] = hyperparameter_bounds(median_distance, options);
  const double log_median = 0.5 * (lower(1) + upper(1));  // centre of the box: log of the median distance
  // Signal variances 1, e^2, e^-1, e^4, ...; length scales the median, half, twice, a quarter, ...
  const double offsets_a[] = {0.0, 2.0, -1.0, 4.0, 1.0, 3.0};
  const double offsets_b[] = {0.0, -std::log(2.0), std::log(2.0), -std::log(4.0), std::log(4.0), 0.0};
  std::vector<RbfHyperparameters> starts;
  for (int k = 0; k < count; ++k) {
    const int i = k % 6;
    const double spread = 1.0 + k / 6;
    RbfHyperparameters t{offsets_a[i] * spread, log_median + offsets_b[i] * spread};
    t.log_signal_variance = std::clamp(t.log_signal_variance, lower(0), upper(0));
    t.log_length_scale = std::clamp(t.log_length_scale, lower(1), upper(1));
    starts.push_back(t);
  }
  return starts;
}

HyperparameterSearchResult optimise_hyperparameters(LaplaceMarginalLikelihood& objective,
                                                    const HyperparameterSearchOptions& options,
                                                    const HyperparameterProgressCallback& progress) {
  if (options.restarts < 1) throw NumericalError("optimise_hyperparameters: restarts must be >= 1");
  if (options.optimised_starts < 1) throw NumericalError("optimise_hyperparameters: optimised_starts must be >= 1");
  const double median = median_distance(objective.squared_distances());
  const auto [lower, upper] = hyperparameter_bounds(median, options);
  HyperparameterSearchResult result;
  result.starts = hyperparameter_starts(median, options.restarts, options);
  const double minus_infinity = -std::numeric_limits<double>::infinity();
  result.log_marginal_likelihood = minus_infinity;
  result.start_values.assign(result.starts.size(), minus_infinity);
  std::string last_error;

  // Screening: the value alone at every start, each search warm-started from the previous start's mode.
  std::vector<Eigen::MatrixXd> start_modes(result.starts.size());
  for (std::size_t k = 0; k < result.starts.size(); ++k) {
    try {
      const MarginalLikelihoodValue v = objective.evaluate(result.starts[k], false);
      ++result.evaluations;
      result.start_values[k] = v.log_marginal_likelihood;
      start_modes[k] = objective.mode().a;
      if (progress) progress({static_cast<int>(k), 0, result.starts[k], v.log_marginal_likelihood});
      if (v.log_marginal_likelihood > result.log_marginal_likelihood) {
        result.log_marginal_likelihood = v.log_marginal_likelihood;
        result.theta = result.starts[k];
      }
    } catch (const LearningError& e) {
      last_error = e.what();
    }
  }
  result.restart_values = result.start_values;
  if (!std::isfinite(result.log_marginal_likelihood)) {
    throw NumericalError("optimise_hyperparameters: every starting point failed; last error: " + last_error);
  }
  std::vector<std::size_t> order;
  for (std::size_t k = 0; k < result.starts.size(); ++k)
    if (std::isfinite(result.start_values[k])) order.push_back(k);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t i, std::size_t j) { return result.start_values[i] > result.start_values[j]; });
  if (order.size() > static_cast<std::size_t>(options.optimised_starts)) order.resize(static_cast<std::size_t>(options.optimised_starts));

  for (const std::size_t k : order) {
    const int restart = static_cast<int>(k);
    const RbfHyperparameters& start = result.starts[k];
    if (!(objective.has_mode() && objective.mode_theta().vector() == start.vector())) {
      objective.set_warm_start(start_modes[k]);  // its own mode: the first search converges at once
    }
    // Minimise -log q; the objective warm-starts each Newton search from the previous mode.
    auto negative_lml = [&](const Eigen::VectorXd& x, Eigen::VectorXd& gradient) {
      const MarginalLikelihoodValue v = objective.evaluate(RbfHyperparameters::from_vector(x), true);
      ++result.evaluations;
      ++result.gradient_evaluations;
      gradient = -v.gradient;
      return -v.log_marginal_likelihood;
    };
    auto report = [&](int iteration, const Eigen::VectorXd& x, double value) {
      if (progress) progress({restart, iteration, RbfHyperparameters::from_vector(x), -value});
    };
    try {
      const LbfgsResult r = minimize_lbfgs_bounded(negative_lml, start.vector(), lower, upper, options.lbfgs, report);
      result.restart_values[k] = std::max(result.restart_values[k], -r.value);
      if (-r.value > result.log_marginal_likelihood) {
        result.log_marginal_likelihood = -r.value;
        result.theta = RbfHyperparameters::from_vector(r.x);
      }
    } catch (const LearningError& e) {
      last_error = e.what();
    }
  }
  // Leave the objective at the best mode (the last evaluation may have been a rejected line-search step).
  if (!(objective.has_mode() && objective.mode_theta().vector() == result.theta.vector())) {
    objective.evaluate(result.theta, false);
    ++result.evaluations;
  }
  return result;
}

}  // namespace gpipm::learning
