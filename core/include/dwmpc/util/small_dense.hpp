#pragma once
// Dense kernels for the small matrices of one robot (tens of rows). Eigen's blocked
// triangular solves and GEMM are tuned for large matrices and cost several times more
// here; these plain loops allocate nothing.

#include <Eigen/Core>

namespace dwmpc {

/// Inverse of a symmetric positive-definite matrix through its Cholesky factor.
/// L is scratch (n x n). Returns false (and leaves Minv unspecified) when A is not
/// positive definite.
bool choleskyInverse(const Eigen::MatrixXd& A, Eigen::MatrixXd& L, Eigen::MatrixXd& Ainv);

}  // namespace dwmpc
