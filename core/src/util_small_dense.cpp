#include <cmath>
#include <dwmpc/util/small_dense.hpp>

namespace dwmpc {

bool choleskyInverse(const Eigen::MatrixXd& A, Eigen::MatrixXd& L, Eigen::MatrixXd& Ainv) {
  const Eigen::Index n = A.rows();
  // A = L L^T, column by column.
  for (Eigen::Index j = 0; j < n; ++j) {
    double d = A(j, j);
    for (Eigen::Index k = 0; k < j; ++k) d -= L(j, k) * L(j, k);
    if (!(d > 0.0)) return false;
    const double ljj = std::sqrt(d);
    L(j, j) = ljj;
    for (Eigen::Index i = j + 1; i < n; ++i) {
      double s = A(i, j);
      for (Eigen::Index k = 0; k < j; ++k) s -= L(i, k) * L(j, k);
      L(i, j) = s / ljj;
    }
  }
  // W = L^-1 (lower triangular), stored in the upper part of Ainv transposed as scratch:
  // use Ainv itself for W, then form W^T W in place from the bottom right.
  Ainv.setZero();
  for (Eigen::Index j = 0; j < n; ++j) {
    Ainv(j, j) = 1.0 / L(j, j);
    for (Eigen::Index i = j + 1; i < n; ++i) {
      double s = 0.0;
      for (Eigen::Index k = j; k < i; ++k) s -= L(i, k) * Ainv(k, j);
      Ainv(i, j) = s / L(i, i);
    }
  }
  // A^-1 = W^T W; entry (i, j) with i <= j needs rows k >= j of W, so filling the upper
  // triangle row by row from the top never overwrites a W entry still needed.
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = i; j < n; ++j) {
      double s = 0.0;
      for (Eigen::Index k = j; k < n; ++k) s += Ainv(k, i) * Ainv(k, j);
      Ainv(i, j) = s;
    }
  }
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = i + 1; j < n; ++j) Ainv(j, i) = Ainv(i, j);
  return true;
}

}  // namespace dwmpc
