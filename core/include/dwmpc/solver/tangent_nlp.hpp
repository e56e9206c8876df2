#pragma once
// The OCP as a fixed-structure NLP in plain arrays, for general-purpose backends (Ipopt,
// NLopt): variables are tangent offsets x from the trajectory a solve starts at, so the
// base orientation lives on SO(3) and the derivatives carry the right Jacobian of the
// offset (chain rule). Constraints lower <= g(x) <= upper in the order of flat_nlp.hpp:
// initial-state defect, then per node its path constraints and dynamics defects. The
// Jacobian comes as dense node blocks in a fixed order, so the sparsity structure holds
// for the whole solve (the contact schedule is fixed within one).

#include <dwmpc/solver/stage_nlp.hpp>
#include <functional>

namespace dwmpc {

class TangentNlp {
 public:
  TangentNlp(StageNlp& problem, const OcpTrajectory& start);

  int variables() const { return offset_.back(); }
  int constraints() const { return constraints_; }
  /// Bounds of g; infinite bounds are +-infinity.
  void bounds(double* lower, double* upper) const;

  /// Evaluates at x (nothing is done when x equals the last point).
  bool at(const double* x);
  double cost() const { return eval_.cost; }
  void gradient(double* grad) const;
  void values(double* g) const;
  /// Calls f(first row, first column, block) for every Jacobian block, in a fixed order;
  /// with values = false the blocks are only sized (for the structure).
  void forEachJacobianBlock(const std::function<void(int, int, const MatX&)>& f, bool values = true) const;
  /// The same for the diagonal blocks of the Gauss-Newton Hessian of the cost.
  void forEachHessianBlock(const std::function<void(int, const MatX&)>& f, bool values = true) const;

  /// Per node k < N, the first row of its dynamics defects in g.
  std::vector<int> defectRows() const;

  const OcpTrajectory& trajectory() const { return current_; }
  const OcpEvaluation& evaluation() const { return eval_; }

 private:
  MatX chain(int k) const;

  StageNlp& ocp_;
  OcpTrajectory start_, current_;
  OcpEvaluation eval_;
  std::vector<int> offset_, rows_;
  std::vector<VecX> dz_;
  VecX last_x_;
  int constraints_ = 0;
};

}  // namespace dwmpc
