#pragma once
// What a backend sees of a problem: a stage-structured NLP over nodes 0..N. Node k has
// nz(k) variables, tangent offsets at the trajectory point, the state's nx first (the
// last node has the state only). An evaluation gives per node the cost with its gradient
// and Gauss-Newton Hessian, the dynamics defect x_{k+1} (-) f(x_k, u_k) with its two
// Jacobians, and path constraints lower <= c <= upper with their Jacobian; retract moves
// the point along a step. A backend treats the point (OcpTrajectory) as opaque, so it
// needs to know nothing of robots, contacts or the split. flat_nlp.hpp and tangent_nlp.hpp
// give the same NLP flattened, for general-purpose solvers.

#include <dwmpc/ocp/node_evaluation.hpp>
#include <dwmpc/ocp/ocp_types.hpp>

namespace dwmpc {

class StageNlp {
 public:
  virtual ~StageNlp() = default;
  virtual int horizon() const = 0;
  virtual int nx() const = 0;
  virtual int nz(int k) const = 0;
  /// The first of three state entries that are a rotation offset, retracted by the
  /// exponential on SO(3) (a chain rule for solvers that work on plain offsets); -1: none.
  virtual int rotationOffset() const = 0;
  /// Evaluates every node at w. Not thread-safe (uses the problem's workspaces).
  virtual void evaluate(const OcpTrajectory& w, OcpEvaluation& out) = 0;
  /// w <- w (+) alpha dz (dz: one vector per node, nz(k) each).
  virtual void retract(OcpTrajectory& w, const std::vector<VecX>& dz, double alpha) const = 0;
};

}  // namespace dwmpc
