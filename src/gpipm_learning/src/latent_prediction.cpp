#include "gpipm_learning/latent_prediction.hpp"

#include "gpipm_learning/errors.hpp"

#include "class_parallel.hpp"
#include "dense_linear_algebra.hpp"

#include <algorithm>
#include <string>

namespace gpipm::learning {

namespace {

// Test points per block, so the C n x block intermediate matrices stay within ~128 MB.
Eigen::Index block_size(Eigen::Index n, Eigen::Index C) {
  const Eigen::Index budget = Eigen::Index(1) << 24;  // doubles
  return std::max<Eigen::Index>(1, budget / std::max<Eigen::Index>(1, n * C));
}

}  // namespace

LatentPrediction predict_latent(const LaplaceFactors& factors, const Eigen::MatrixXd& targets,
                                const Eigen::MatrixXd& cross_kernel, const Eigen::VectorXd& self_variance) {
  const Eigen::Index n = targets.rows(), C = targets.cols(), m = cross_kernel.cols();
  if (cross_kernel.rows() != n || self_variance.size() != m || factors.pi.rows() != n || factors.pi.cols() != C ||
      static_cast<Eigen::Index>(factors.E.size()) != C || factors.M_lower.rows() != n) {
    throw DataError("predict_latent: inconsistent sizes (" + std::to_string(n) + " training examples, cross kernel " +
                    std::to_string(cross_kernel.rows()) + "x" + std::to_string(m) + ")");
  }
  const SingleThreadedBlas single_threaded_blas;
  LatentPrediction out;
  dense::multiply_transposed(cross_kernel, targets - factors.pi, out.mean);
  out.covariance.assign(static_cast<std::size_t>(m), Eigen::MatrixXd(C, C));
  // Sigma_cc'(x*) = delta_cc' (k** - k*' E_c k*) + (E_c k*)' (MM')^-1 (E_c' k*): with B_c = E_c K* and
  // V_c = M^-1 B_c, both terms are column-wise dot products over all test points.
  const Eigen::Index block = block_size(n, C);
  std::vector<Eigen::MatrixXd> v(static_cast<std::size_t>(C));
  Eigen::MatrixXd diag_terms;
  for (Eigen::Index first = 0; first < m; first += block) {
    const Eigen::Index count = std::min(block, m - first);
    const Eigen::MatrixXd k_star = cross_kernel.middleCols(first, count);
    diag_terms.resize(count, C);
    for_each_class(static_cast<int>(C), [&](int c, int) {
      Eigen::MatrixXd& b = v[static_cast<std::size_t>(c)];
      dense::symmetric_multiply(factors.E[static_cast<std::size_t>(c)], k_star, b);
      diag_terms.col(c) = self_variance.segment(first, count) - b.cwiseProduct(k_star).colwise().sum().transpose();
      dense::solve_lower(factors.M_lower, b, false);
    });
    for (Eigen::Index c = 0; c < C; ++c) {
      for (Eigen::Index d = c; d < C; ++d) {
        Eigen::VectorXd cov =
            v[static_cast<std::size_t>(c)].cwiseProduct(v[static_cast<std::size_t>(d)]).colwise().sum().transpose();
        if (c == d) cov += diag_terms.col(c);
        for (Eigen::Index j = 0; j < count; ++j) {
          Eigen::MatrixXd& s = out.covariance[static_cast<std::size_t>(first + j)];
          s(c, d) = cov(j);
          s(d, c) = cov(j);
        }
      }
    }
  }
  return out;
}

}  // namespace gpipm::learning
