#pragma once
// The Schur complement Y = A H^-1 A^T of the equality rows, behind one interface: SuiteSparse
// CHOLMOD (supernodal LL^T, natural ordering, symbolic analysis once per structure) or a
// dense block Cholesky that exploits the block-tridiagonal shape.

#include <dwmpc/solver/stage_nlp.hpp>  // and the linear algebra types
#include <memory>
#include <vector>

#include "sqp_settings.hpp"

namespace dwmpc::sqp {

/// What a SchurFactor factorises: a symmetric positive definite block-tridiagonal matrix
/// whose block (k+1, k) touches only the last coupling() columns of block k.
class SchurBlocks {
 public:
  virtual int count() const = 0;  // blocks on the diagonal
  virtual int size(int k) const = 0;
  virtual int coupling() const = 0;
  /// The lower triangle of diagonal block k, and (k < count() - 1) block (k+1, k)'s last
  /// coupling() columns.
  virtual void fill(int k, KeptMatrix& diagonal, KeptMatrix& below) const = 0;

 protected:
  ~SchurBlocks() = default;
};

class SchurFactor {
 public:
  virtual ~SchurFactor() = default;
  /// Factorises the matrix; false when it is not positive definite.
  virtual bool factorize(const SchurBlocks& y) = 0;
  /// The factorised matrix's inverse applied to rhs (one block per diagonal block; rhs is
  /// scratch), stacked into solution; false when the solve failed or is not finite.
  virtual bool solve(std::vector<KeptVector>& rhs, KeptVector& solution) = 0;
};

std::unique_ptr<SchurFactor> makeSchurFactor(SchurFactorization kind);

}  // namespace dwmpc::sqp
