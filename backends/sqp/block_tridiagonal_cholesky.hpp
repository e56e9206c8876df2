#pragma once
// Dense block Cholesky of a symmetric positive definite block-tridiagonal matrix whose
// off-diagonal block k+1,k touches only the last `coupling` columns of block k: the shape
// of the sqp backend's Schur complement (a node's dynamics rows couple it to the next
// node). The factor keeps that shape, so a factorisation costs O(sum m_k^3) with dense
// kernels on each block and no symbolic analysis; at the OCP's block sizes (20-50) this
// avoids the per-supernode overhead of a general sparse factorisation.

#include <Eigen/Cholesky>
#include <Eigen/Dense>
#include <dwmpc/util/kept_storage.hpp>
#include <vector>

namespace dwmpc::sqp {

class BlockTridiagonalCholesky {
 public:
  // The block sizes change with the rows of the nodes: storage is kept at the largest.
  using Mat = dwmpc::KeptMatrix;
  using Vec = dwmpc::KeptVector;

  /// Blocks of the matrix: diagonal[k] (m_k x m_k, lower triangle read) and below[k]
  /// (m_{k+1} x coupling: rows of block k+1 against the last `coupling` columns of block
  /// k). Returns false when a pivot block is not positive definite.
  bool factorize(const std::vector<Mat>& diagonal, const std::vector<Mat>& below, int coupling) {
    const std::size_t n = diagonal.size();
    coupling_ = coupling;
    factors_.resize(n);
    lower_.resize(n);  // lower_[k]: block k against block k-1's last columns (k >= 1)
    for (std::size_t k = 0; k < n; ++k) {
      // Each block factorised in place in its own storage (the sizes differ from node to
      // node: one scratch would be reallocated at every change).
      Mat& f = factors_[k];
      f = diagonal[k];
      // The factorisation reads the lower triangle only: a symmetric rank update.
      if (k > 0 && lower_[k].size()) f.selfadjointView<Eigen::Lower>().rankUpdate(lower_[k], -1.0);
      Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>> llt(f);
      if (llt.info() != Eigen::Success) return false;
      if (k + 1 < n) {
        const int m = static_cast<int>(diagonal[k].rows());
        if (coupling > m) return false;
        // L_{k+1,k} = Y_{k+1,k} L_kk^-T; only the last columns are nonzero, and there
        // L_kk^-T is the inverse transpose of L_kk's bottom-right corner.
        lower_[k + 1] = below[k];
        const auto corner = f.bottomRightCorner(coupling, coupling);
        if (lower_[k + 1].size())  // Eigen's kernels bind references to an empty block's null data
          corner.triangularView<Eigen::Lower>().transpose().template solveInPlace<Eigen::OnTheRight>(
              lower_[k + 1]);
      }
    }
    return true;
  }

  /// Solves the factorised system in place; rhs is split into blocks of the factor's sizes.
  void solveInPlace(std::vector<Vec>& rhs) const {
    const std::size_t n = factors_.size();
    for (std::size_t k = 0; k < n; ++k) {  // forward: L y = b
      // Empty blocks are skipped: Eigen's kernels bind references to their null data.
      if (rhs[k].size() == 0) continue;
      if (k > 0 && lower_[k].size()) rhs[k].noalias() -= lower_[k] * rhs[k - 1].tail(coupling_);
      factors_[k].triangularView<Eigen::Lower>().solveInPlace(rhs[k]);
    }
    for (std::size_t k = n; k-- > 0;) {  // backward: L^T x = y
      if (rhs[k].size() == 0) continue;
      if (k + 1 < n && lower_[k + 1].size())
        rhs[k].tail(coupling_).noalias() -= lower_[k + 1].transpose() * rhs[k + 1];
      factors_[k].triangularView<Eigen::Lower>().transpose().solveInPlace(rhs[k]);
    }
  }

 private:
  int coupling_ = 0;
  std::vector<Mat> factors_;  // L_kk in the lower triangles
  std::vector<Mat> lower_;
};

}  // namespace dwmpc::sqp
