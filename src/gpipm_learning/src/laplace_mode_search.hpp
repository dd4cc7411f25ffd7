#pragma once
// The Newton search of find_laplace_mode as named steps: the gradient at the current point, the convergence tests
// (polishing, the rounding stall), when to factorise, the Newton step and its backtracking.
#include "gpipm_learning/laplace_mode.hpp"

#include <limits>

namespace gpipm::learning {

// factorize_laplace into `out`, reusing its matrices' storage when the sizes match (a mode search factorises many
// times; fresh n x n allocations would be page-faulted in every time).
void factorize_laplace_into(const Eigen::MatrixXd& K, const Eigen::MatrixXd& f, LaplaceFactors& out);

// A candidate point of the search: f = K a and its Psi.
struct ModePoint {
  Eigen::MatrixXd a, f;
  double psi = 0.0;
};

// Step halving towards `from` until Psi(to) >= Psi(from) - slack or max_halvings are spent; returns the halvings
// made. `to` is left at the last point tried.
int backtrack(ModePoint& to, const ModePoint& from, const Eigen::MatrixXd& y, int max_halvings, double slack);

// Rounding puts a floor under the reachable gradient (ill-conditioned K); when the gradient is already small and
// has stopped halving for three plain (not stale-factor) Newton steps, the current point is the mode to working
// precision.
class StallTest {
 public:
  static constexpr double kTolerance = 1e-5;
  // The gradient of this iterate; true when the search has stalled at rounding level.
  bool stalled(double gradient, bool last_step_stale);

 private:
  double best_gradient_ = std::numeric_limits<double>::infinity();
  int steps_without_progress_ = 0;
};

class ModeSearch {
 public:
  // Throws DataError or NumericalError for a kernel matrix of the wrong size or with non-finite values.
  ModeSearch(const Eigen::MatrixXd& K, const Eigen::MatrixXd& y, const LaplaceOptions& options,
             LaplaceFactors* workspace);
  // From f = K initial_a when that is finite, of the right size and not worse than f = 0; `initial_factors`
  // (factors of a nearby problem) then stand in for the first factorisation. Returns whether it was taken.
  bool warm_start(const Eigen::MatrixXd* initial_a, const LaplaceFactors* initial_factors);
  LaplaceMode run();

 private:
  enum class Next { step, done };
  Next iterate(int iteration);
  bool keep_polishing(double gradient);
  void refresh_factors(bool polishing, double gradient);
  Next rejected(int iteration, double gradient, bool polishing, bool stale);
  void factorize_here();
  LaplaceMode finish(int iteration);

  const Eigen::MatrixXd& K_;
  const Eigen::MatrixXd& y_;
  const LaplaceOptions& options_;
  ModePoint point_;
  int factorizations_ = 0;
  StallTest stall_;
  // `factors_` belong to an earlier iterate (`factors_current_`: to this one); `previous_gradient_` is the
  // gradient before the last step and `last_step_stale_` says whether that step used older factors.
  LaplaceFactors factors_;
  const LaplaceFactors* active_ = nullptr;  // `factors_` or the warm start's factors
  bool have_factors_ = false, factors_current_ = false, last_step_stale_ = false, force_factorization_ = false;
  double previous_gradient_ = std::numeric_limits<double>::infinity();
  // The point before the latest polishing step, restored if that step made the gradient larger.
  int polish_steps_ = 0;
  ModePoint polished_;
  double polished_gradient_ = 0.0;
  bool polished_factors_current_ = false;
};

}  // namespace gpipm::learning
