#pragma once

// Private to gpipm_learning (not installed): the n x n products and factorisations of the Laplace
// approximation go straight to BLAS/LAPACK (OpenBLAS on Debian), so the speed does not depend on the
// instruction set Eigen was compiled for and no Eigen configuration macro differs between libraries.
// All matrices are Eigen's default column-major MatrixXd.

#include <Eigen/Core>

namespace gpipm::learning::dense {

// Lower Cholesky factor of the symmetric matrix `a` in place (only the lower triangle is read; the
// strictly upper triangle is left as it was). False if `a` is not numerically positive definite.
bool cholesky_lower(Eigen::MatrixXd& a);

// `factor` holds a lower Cholesky factor L (as left by cholesky_lower); replaces its lower triangle by
// the lower triangle of (L L')^-1. Throws NumericalError if L is singular.
void inverse_from_cholesky_lower(Eigen::MatrixXd& factor);

// b := L^-1 b (transpose == false) or L^-T b (transpose == true) for the lower triangle L of `lower`.
void solve_lower(const Eigen::MatrixXd& lower, Eigen::MatrixXd& b, bool transpose = false);

// c := a' a (n x n from k x n `a`), lower triangle only; the strictly upper triangle of c is unspecified.
void gram_lower(const Eigen::MatrixXd& a, Eigen::MatrixXd& c);

// c := a b for a symmetric `a` of which only the lower triangle is read.
void symmetric_multiply(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, Eigen::MatrixXd& c);

// c := a b'.
void multiply_by_transpose(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, Eigen::MatrixXd& c);

// c := a' b.
void multiply_transposed(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, Eigen::MatrixXd& c);

// y := a x for a symmetric `a` of which only the lower triangle is read (x and y are n-vectors, may be
// columns of larger matrices).
void symmetric_multiply_vector(const Eigen::MatrixXd& a, const double* x, double* y);

// sum_ij a_ij b_ij for symmetric a, b, reading only their lower triangles.
double symmetric_inner_product_lower(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b);

// Copies the strictly lower triangle of the square matrix `a` onto its upper triangle (in cache-sized tiles).
void copy_lower_to_upper(Eigen::MatrixXd& a);

}  // namespace gpipm::learning::dense
