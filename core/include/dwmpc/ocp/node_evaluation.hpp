#pragma once
// What the evaluation of one node holds, and the helpers every term uses to add itself:
// least-squares costs (a residual's cost, gradient and Gauss-Newton Hessian) and
// constraint rows written straight into the node's arrays.

#include <dwmpc/model/spatial.hpp>
#include <dwmpc/util/kept_storage.hpp>
#include <vector>

namespace dwmpc {

struct NodeEvaluation {
  double cost = 0.0;
  VecX gradient;     // nz
  MatX hessian;      // nz x nz, Gauss-Newton
  VecX defect;       // nx, k < N: x_{k+1} (-) f(x_k, u_k)
  MatX defect_z;     // nx x nz: d defect / d z_k
  MatX defect_next;  // nx x nx: d defect / d dx_{k+1}
  // Path constraints lower <= c <= upper: their count changes with the contacts, and
  // their storage is kept at the largest count seen.
  KeptVector c, lower, upper;
  KeptMatrix c_z;  // nc x nz
  bool dynamics_ok = true;
};

struct OcpEvaluation {
  std::vector<NodeEvaluation> nodes;  // N + 1
  VecX initial_defect;                // x_0 (-) x0_hat, own coordinates
  MatX initial_defect_z;              // nx x nx
  double cost = 0.0;
  /// Largest violation of the dynamics, the initial state and the path constraints.
  double violation() const;
  bool ok() const;
};

/// Writes constraint rows lower <= c <= upper straight into a node's evaluation; the
/// number of rows is known in advance (each term declares its count), so nothing is
/// allocated once sizes settle.
class ConstraintRows {
 public:
  ConstraintRows(NodeEvaluation& e, int rows, int nz) : e_(e) {
    e.c.resize(rows);
    e.lower.resize(rows);
    e.upper.resize(rows);
    e.c_z.setZero(rows, nz);
  }
  /// Adds a row and returns its Jacobian row to fill.
  auto add(double value, double lower, double upper) {
    e_.c[next_] = value;
    e_.lower[next_] = lower;
    e_.upper[next_] = upper;
    return e_.c_z.row(next_++);
  }
  int count() const { return next_; }

 private:
  NodeEvaluation& e_;
  int next_ = 0;
};

/// cost += 1/2 W r^2 for a residual r = z_i + const (a selection of one variable).
inline void addScalarResidual(NodeEvaluation& e, double r, double W, int i) {
  if (W == 0.0) return;
  e.cost += 0.5 * W * r * r;
  e.gradient[i] += W * r;
  e.hessian(i, i) += W;
}

/// cost += 1/2 r^T diag(W) r with dr/dz = J on the columns [offset, offset + J.cols()).
/// Every residual is a 3-vector: fixed sizes keep the evaluation free of allocations.
void addResidual(NodeEvaluation& e, const Vec3& r, const Eigen::Ref<const MatX>& J, const Vec3& W,
                 int offset);

}  // namespace dwmpc
