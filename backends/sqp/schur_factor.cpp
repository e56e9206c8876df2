#include "schur_factor.hpp"

#include <cholmod.h>

#include "block_tridiagonal_cholesky.hpp"

namespace dwmpc::sqp {

namespace {

/// Offsets of the blocks in the stacked vector; returns the total size.
int blockOffsets(const SchurBlocks& y, std::vector<int>& offsets) {
  offsets.resize(y.count());
  int total = 0;
  for (int k = 0; k < y.count(); ++k) {
    offsets[k] = total;
    total += y.size(k);
  }
  return total;
}

class CholmodSchurFactor final : public SchurFactor {
 public:
  CholmodSchurFactor() {
    cholmod_start(&cc_);
    cc_.nmethods = 1;
    cc_.method[0].ordering = CHOLMOD_NATURAL;  // the block-tridiagonal order is already banded
    cc_.postorder = 0;
    cc_.supernodal = CHOLMOD_SUPERNODAL;
    cc_.print = 0;
  }
  ~CholmodSchurFactor() override {
    release();
    cholmod_finish(&cc_);
  }

  bool factorize(const SchurBlocks& y) override {
    const int n = blockOffsets(y, offsets_);
    sizes_now_.clear();
    for (int k = 0; k < y.count(); ++k) sizes_now_.push_back(y.size(k));
    if (!L_ || sizes_now_ != structure_) analyse(y, n);
    auto* x = static_cast<double*>(Y_->x);
    const int c = y.coupling(), last = y.count() - 1;
    std::size_t pos = 0;
    for (int k = 0; k <= last; ++k) {
      const int m = y.size(k);
      y.fill(k, diagonal_, below_);
      for (int a = 0; a < m; ++a) {
        for (int b = a; b < m; ++b) x[pos++] = diagonal_(b, a);
        if (k < last && a >= m - c)
          for (int b = 0; b < y.size(k + 1); ++b) x[pos++] = below_(b, a - (m - c));
      }
    }
    cholmod_factorize(Y_, L_, &cc_);
    return cc_.status == CHOLMOD_OK;
  }

  bool solve(std::vector<KeptVector>& rhs, KeptVector& solution) override {
    const auto n = static_cast<Eigen::Index>(B_->nrow);
    solution.resize(n);
    auto* bx = static_cast<double*>(B_->x);
    for (std::size_t k = 0; k < rhs.size(); ++k) Eigen::Map<VecX>(bx + offsets_[k], rhs[k].size()) = rhs[k];
    if (!cholmod_solve2(CHOLMOD_A, L_, B_, nullptr, &X_, nullptr, &Ywork_, &Ework_, &cc_)) return false;
    solution = Eigen::Map<VecX>(static_cast<double*>(X_->x), n);
    return solution.allFinite();
  }

 private:
  /// The CSC pattern of Y's lower triangle and its symbolic factorisation.
  void analyse(const SchurBlocks& y, int n) {
    release();
    const int c = y.coupling(), last = y.count() - 1;
    std::size_t nnz = 0;
    for (int k = 0; k <= last; ++k) {
      const int m = y.size(k);
      nnz += static_cast<std::size_t>(m) * (m + 1) / 2;
      if (k < last) nnz += static_cast<std::size_t>(c) * y.size(k + 1);
    }
    Y_ = cholmod_allocate_sparse(n, n, nnz, 1, 1, -1, CHOLMOD_REAL, &cc_);
    auto* p = static_cast<int*>(Y_->p);
    auto* i = static_cast<int*>(Y_->i);
    std::size_t pos = 0;
    int col = 0;
    for (int k = 0; k <= last; ++k) {
      const int m = y.size(k);
      for (int a = 0; a < m; ++a, ++col) {
        p[col] = static_cast<int>(pos);
        for (int b = a; b < m; ++b) i[pos++] = offsets_[k] + b;
        if (k < last && a >= m - c)
          for (int b = 0; b < y.size(k + 1); ++b) i[pos++] = offsets_[k + 1] + b;
      }
    }
    p[col] = static_cast<int>(pos);
    L_ = cholmod_analyze(Y_, &cc_);
    B_ = cholmod_zeros(n, 1, CHOLMOD_REAL, &cc_);
    structure_ = sizes_now_;
  }
  void release() {
    if (Y_) cholmod_free_sparse(&Y_, &cc_);
    if (L_) cholmod_free_factor(&L_, &cc_);
    if (B_) cholmod_free_dense(&B_, &cc_);
    if (X_) cholmod_free_dense(&X_, &cc_);
    if (Ywork_) cholmod_free_dense(&Ywork_, &cc_);
    if (Ework_) cholmod_free_dense(&Ework_, &cc_);
  }

  cholmod_common cc_;
  cholmod_sparse* Y_ = nullptr;
  cholmod_factor* L_ = nullptr;
  cholmod_dense *B_ = nullptr, *X_ = nullptr, *Ywork_ = nullptr, *Ework_ = nullptr;
  std::vector<int> structure_;  // block sizes the symbolic factorisation was made for
  std::vector<int> sizes_now_, offsets_;
  KeptMatrix diagonal_, below_;  // scratch: one block pair at a time
};

class BlockTridiagonalSchurFactor final : public SchurFactor {
 public:
  bool factorize(const SchurBlocks& y) override {
    total_ = blockOffsets(y, offsets_);
    const int n = y.count();
    diagonal_.resize(n);
    below_.resize(n - 1);
    for (int k = 0; k < n; ++k) y.fill(k, diagonal_[k], k + 1 < n ? below_[k] : unused_);
    return factor_.factorize(diagonal_, below_, y.coupling());
  }
  bool solve(std::vector<KeptVector>& rhs, KeptVector& solution) override {
    solution.resize(total_);
    factor_.solveInPlace(rhs);
    for (std::size_t k = 0; k < rhs.size(); ++k) solution.segment(offsets_[k], rhs[k].size()) = rhs[k];
    return solution.allFinite();
  }

 private:
  BlockTridiagonalCholesky factor_;
  std::vector<KeptMatrix> diagonal_, below_;
  KeptMatrix unused_;  // the last block has none below it
  std::vector<int> offsets_;
  int total_ = 0;
};

}  // namespace

std::unique_ptr<SchurFactor> makeSchurFactor(SchurFactorization kind) {
  if (kind == SchurFactorization::BlockTridiagonal) return std::make_unique<BlockTridiagonalSchurFactor>();
  return std::make_unique<CholmodSchurFactor>();
}

}  // namespace dwmpc::sqp
