#pragma once

#include <Eigen/Core>

#include <vector>

namespace gpipm::learning {

// Settings of the Newton search for the posterior mode (GPML algorithm 3.3).
struct LaplaceOptions {
  double jitter = 1e-8;               // added to the kernel diagonal
  double gradient_tolerance = 1e-9;   // converged when max |dPsi/df| = max |y - pi - a| is below this
  int max_iterations = 100;           // Newton steps before giving up with NumericalError
  int max_step_halvings = 40;         // halvings of a step that does not increase Psi
  // A factorisation costs about C n^3 flops, a Newton step with given factors about 8 C n^2. So steps reuse
  // the factors of an earlier iterate (a chord step: same search, slightly stale Hessian) as long as each
  // such step shrinks max |dPsi/df| at least by this factor; otherwise the factors are recomputed at the
  // current point. 0 recomputes them at every iterate (plain Newton).
  double reuse_factors_ratio = 0.5;
};

// The factors of algorithm 3.3 at one latent value f (n x C, column c is class c's latent function).
// With D_c = diag(pi_c): L_c = chol(I + D_c^1/2 K D_c^1/2), E_c = D_c^1/2 L_c^-T L_c^-1 D_c^1/2 and
// M = chol(sum_c E_c). W = diag(pi) - Pi Pi' is singular, so nothing here inverts it.
struct LaplaceFactors {
  Eigen::MatrixXd pi;               // n x C softmax probabilities
  std::vector<Eigen::MatrixXd> E;   // C matrices n x n
  Eigen::MatrixXd M_lower;          // lower Cholesky factor of sum_c E_c (strictly upper part zero)
  Eigen::MatrixXd inverse_diagonal; // n x C, column c is diag(L_c^-T L_c^-1), i.e. of (I + D_c^1/2 K D_c^1/2)^-1
  // 1/2 log|I + K W| = sum_c sum_i log L_c,ii + sum_i log M_ii (the second sum is what GPML's listing omits)
  double half_log_det = 0.0;
};

// Result of the mode search: f = K a maximises Psi(f) = -1/2 a'f + y'f - sum_i log sum_c exp f_ic, and
// `factors` are evaluated at that f.
struct LaplaceMode {
  Eigen::MatrixXd f;  // n x C
  Eigen::MatrixXd a;  // n x C, K^-1 f obtained without inverting K
  LaplaceFactors factors;
  double psi = 0.0;
  int iterations = 0;      // Newton steps taken
  int factorizations = 0;  // factorize_laplace calls the search needed (including the one at the mode)

  // Approximate log marginal likelihood log q(y|X,theta) = Psi(f) - 1/2 log|I + K W|.
  double log_marginal_likelihood() const { return psi - factors.half_log_det; }
};

// n x C indicator matrix of the labels (each in [0, num_classes)).
Eigen::MatrixXd one_hot(const std::vector<int>& labels, int num_classes);

// Row-wise softmax of f, stable for large latent values (the row maximum is subtracted first).
Eigen::MatrixXd softmax_rows(const Eigen::MatrixXd& f);

// Psi(f) for f = K a and targets y (n x C).
double laplace_objective(const Eigen::MatrixXd& f, const Eigen::MatrixXd& a, const Eigen::MatrixXd& y);

// Factors at f for kernel matrix K (n x n, jitter already on the diagonal). The C class factorisations
// run in parallel. Throws NumericalError if a Cholesky factorisation fails.
LaplaceFactors factorize_laplace(const Eigen::MatrixXd& K, const Eigen::MatrixXd& f);

// (I + W K)^-1 g for the W at which `factors` were computed (g is n x C, one column per class), through the
// factors: about 8 C n^2 flops. With g = dPsi/df at that point, f + K (result) is the Newton step.
// (W^-1 + K)^-1 b for b n x C, from the factors (never forming W^-1, which is singular in the multi-class case).
Eigen::MatrixXd apply_inverse_w_plus_k(const LaplaceFactors& factors, const Eigen::MatrixXd& b);

Eigen::MatrixXd solve_laplace_newton_system(const Eigen::MatrixXd& K, const LaplaceFactors& factors,
                                            const Eigen::MatrixXd& g);

// Newton iterations with step halving from f = K initial_a (if given and not worse than f = 0), else from
// f = 0; see LaplaceOptions::reuse_factors_ratio for when the factors are recomputed. `initial_factors`
// (used only together with an accepted initial_a) are factors of a nearby problem, e.g. the mode of
// slightly different hyper-parameters: the first steps use them instead of factorising at the start, and
// they are replaced as soon as they stop converging fast. `workspace`, if given, lends its matrices'
// storage to the factorisations (it is left empty; it must not be `initial_factors`). Throws
// NumericalError (with the iteration count and the remaining gradient) if it does not converge.
LaplaceMode find_laplace_mode(const Eigen::MatrixXd& K, const Eigen::MatrixXd& y, const LaplaceOptions& options,
                              const Eigen::MatrixXd* initial_a = nullptr,
                              const LaplaceFactors* initial_factors = nullptr, LaplaceFactors* workspace = nullptr);

}  // namespace gpipm::learning
