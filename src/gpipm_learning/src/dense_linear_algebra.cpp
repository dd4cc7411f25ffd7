#include "dense_linear_algebra.hpp"

#include "gpipm_learning/errors.hpp"

#include <algorithm>
#include <limits>
#include <string>

// Fortran BLAS/LAPACK (32-bit integers, as Debian's libblas/liblapack/OpenBLAS are built).
extern "C" {
void dpotrf_(const char* uplo, const int* n, double* a, const int* lda, int* info);
void dpotri_(const char* uplo, const int* n, double* a, const int* lda, int* info);
void dtrsm_(const char* side, const char* uplo, const char* transa, const char* diag, const int* m, const int* n,
            const double* alpha, const double* a, const int* lda, double* b, const int* ldb);
void dsyrk_(const char* uplo, const char* trans, const int* n, const int* k, const double* alpha, const double* a,
            const int* lda, const double* beta, double* c, const int* ldc);
void dsymm_(const char* side, const char* uplo, const int* m, const int* n, const double* alpha, const double* a,
            const int* lda, const double* b, const int* ldb, const double* beta, double* c, const int* ldc);
void dgemm_(const char* transa, const char* transb, const int* m, const int* n, const int* k, const double* alpha,
            const double* a, const int* lda, const double* b, const int* ldb, const double* beta, double* c,
            const int* ldc);
void dsymv_(const char* uplo, const int* n, const double* alpha, const double* a, const int* lda, const double* x,
            const int* incx, const double* beta, double* y, const int* incy);
}

namespace gpipm::learning::dense {

namespace {

int to_int(Eigen::Index v, const char* what) {
  if (v > std::numeric_limits<int>::max()) {
    throw NumericalError(std::string(what) + ": dimension " + std::to_string(v) + " exceeds the BLAS integer range");
  }
  return static_cast<int>(v);
}

void require_square(const Eigen::MatrixXd& a, const char* what) {
  if (a.rows() != a.cols()) {
    throw NumericalError(std::string(what) + ": matrix is " + std::to_string(a.rows()) + "x" + std::to_string(a.cols()) +
                         ", expected square");
  }
}

}  // namespace

bool cholesky_lower(Eigen::MatrixXd& a) {
  require_square(a, "cholesky_lower");
  const int n = to_int(a.rows(), "cholesky_lower");
  if (n == 0) return true;
  int info = 0;
  dpotrf_("L", &n, a.data(), &n, &info);
  return info == 0;
}

void inverse_from_cholesky_lower(Eigen::MatrixXd& factor) {
  require_square(factor, "inverse_from_cholesky_lower");
  const int n = to_int(factor.rows(), "inverse_from_cholesky_lower");
  if (n == 0) return;
  int info = 0;
  dpotri_("L", &n, factor.data(), &n, &info);
  if (info != 0) {
    throw NumericalError("inverse_from_cholesky_lower: LAPACK dpotri failed (info " + std::to_string(info) + ")");
  }
}

void solve_lower(const Eigen::MatrixXd& lower, Eigen::MatrixXd& b, bool transpose) {
  require_square(lower, "solve_lower");
  if (lower.rows() != b.rows()) {
    throw NumericalError("solve_lower: factor is " + std::to_string(lower.rows()) + "x" + std::to_string(lower.cols()) +
                         ", right-hand side has " + std::to_string(b.rows()) + " rows");
  }
  const int m = to_int(b.rows(), "solve_lower"), n = to_int(b.cols(), "solve_lower");
  if (m == 0 || n == 0) return;
  const double one = 1.0;
  dtrsm_("L", "L", transpose ? "T" : "N", "N", &m, &n, &one, lower.data(), &m, b.data(), &m);
}

void gram_lower(const Eigen::MatrixXd& a, Eigen::MatrixXd& c) {
  const int n = to_int(a.cols(), "gram_lower"), k = to_int(a.rows(), "gram_lower");
  c.resize(n, n);
  if (n == 0) return;
  if (k == 0) {
    c.setZero();
    return;
  }
  const double one = 1.0, zero = 0.0;
  dsyrk_("L", "T", &n, &k, &one, a.data(), &k, &zero, c.data(), &n);
}

void symmetric_multiply(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, Eigen::MatrixXd& c) {
  require_square(a, "symmetric_multiply");
  if (a.cols() != b.rows()) throw NumericalError("symmetric_multiply: inner dimensions differ");
  const int m = to_int(b.rows(), "symmetric_multiply"), n = to_int(b.cols(), "symmetric_multiply");
  c.resize(m, n);
  if (m == 0 || n == 0) return;
  const double one = 1.0, zero = 0.0;
  dsymm_("L", "L", &m, &n, &one, a.data(), &m, b.data(), &m, &zero, c.data(), &m);
}

namespace {

// c = op(a) op(b) with op(x) = x or x' as `transpose_a` / `transpose_b` say; m x n result, inner dimension k.
void general_multiply(bool transpose_a, bool transpose_b, const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                      Eigen::MatrixXd& c, const char* what) {
  const Eigen::Index inner_a = transpose_a ? a.rows() : a.cols(), inner_b = transpose_b ? b.cols() : b.rows();
  if (inner_a != inner_b) throw NumericalError(std::string(what) + ": inner dimensions differ");
  const int m = to_int(transpose_a ? a.cols() : a.rows(), what), n = to_int(transpose_b ? b.rows() : b.cols(), what),
            k = to_int(inner_a, what);
  c.resize(m, n);
  if (m == 0 || n == 0) return;
  if (k == 0) {
    c.setZero();
    return;
  }
  const int lda = to_int(a.rows(), what), ldb = to_int(b.rows(), what);
  const double one = 1.0, zero = 0.0;
  dgemm_(transpose_a ? "T" : "N", transpose_b ? "T" : "N", &m, &n, &k, &one, a.data(), &lda, b.data(), &ldb, &zero,
         c.data(), &m);
}

}  // namespace

void multiply_by_transpose(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, Eigen::MatrixXd& c) {
  general_multiply(false, true, a, b, c, "multiply_by_transpose");
}

void multiply_transposed(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, Eigen::MatrixXd& c) {
  general_multiply(true, false, a, b, c, "multiply_transposed");
}

void symmetric_multiply_vector(const Eigen::MatrixXd& a, const double* x, double* y) {
  require_square(a, "symmetric_multiply_vector");
  const int n = to_int(a.rows(), "symmetric_multiply_vector");
  if (n == 0) return;
  const double one = 1.0, zero = 0.0;
  const int inc = 1;
  dsymv_("L", &n, &one, a.data(), &n, x, &inc, &zero, y, &inc);
}

double symmetric_inner_product_lower(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  const Eigen::Index n = a.rows();
  double off = 0.0, diagonal = 0.0;
  for (Eigen::Index j = 0; j < n; ++j) {
    diagonal += a(j, j) * b(j, j);
    off += a.col(j).tail(n - j - 1).dot(b.col(j).tail(n - j - 1));
  }
  return diagonal + 2.0 * off;
}

void copy_lower_to_upper(Eigen::MatrixXd& a) {
  require_square(a, "copy_lower_to_upper");
  const Eigen::Index n = a.rows(), tile = 64;
  for (Eigen::Index j0 = 0; j0 < n; j0 += tile) {
    const Eigen::Index j1 = std::min(n, j0 + tile);
    for (Eigen::Index i0 = j0; i0 < n; i0 += tile) {
      const Eigen::Index i1 = std::min(n, i0 + tile);
      for (Eigen::Index j = j0; j < j1; ++j)
        for (Eigen::Index i = std::max(i0, j + 1); i < i1; ++i) a(j, i) = a(i, j);
    }
  }
}

}  // namespace gpipm::learning::dense
