#pragma once
// Private to the OCP's sources: how a node's evaluation receives its constraint rows and
// its least-squares costs.

#include <dwmpc/ocp/ocp_problem.hpp>
#include <limits>

namespace dwmpc::detail {

constexpr double kInf = std::numeric_limits<double>::infinity();

// A plain matrix, not the Identity() expression: a Ref<const MatX> binds to it in place,
// while an expression would be evaluated into a heap temporary at every call.
inline const Mat3 kIdentity3 = Mat3::Identity();

/// Writes constraint rows lower <= c <= upper straight into a node's evaluation; the
/// number of rows is known in advance (each term declares its count), so nothing is
/// allocated once sizes settle.
class ConstraintRows {
 public:
  ConstraintRows(NodeEvaluation& e, int rows, int nz) : e_(e) {
    e.c.resize(rows);
    e.lower.resize(rows);
    e.upper.resize(rows);
    if (e.c_z.rows() != rows || e.c_z.cols() != nz) e.c_z.resize(rows, nz);
    e.c_z.setZero();
  }
  /// Adds a row and returns its Jacobian row to fill.
  Eigen::Block<MatX, 1, Eigen::Dynamic, false> add(double value, double lower, double upper) {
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

}  // namespace dwmpc::detail
