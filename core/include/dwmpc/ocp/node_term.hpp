#pragma once
// A term that a layer above the OCP adds to a node's evaluation: costs, and constraint
// rows that it declares in advance. Each part has its place among the problem's own terms
// (a fixed order of the sums, so an evaluation is the same to the last bit every time). The consensus ADMM
// terms of a subsystem are one (subsystems/consensus_node_term.hpp); core knows none of them.

#include <dwmpc/ocp/node_evaluation.hpp>
#include <dwmpc/ocp/ocp_types.hpp>
#include <string>

namespace dwmpc {

class OcpProblem;

class NodeTerm {
 public:
  virtual ~NodeTerm() = default;
  /// Names the term in errors.
  virtual std::string name() const = 0;
  /// Adds costs (value, gradient and Gauss-Newton Hessian in the problem's z_k layout) to
  /// node k, after the problem's state costs, with the node's kinematics computed.
  virtual void addCosts(const OcpProblem& problem, int k, const OcpTrajectory& w, NodeEvaluation& e) {
    (void)problem, (void)k, (void)w, (void)e;
  }
  /// The same after the problem's control and force costs, at nodes k < N.
  virtual void addControlCosts(const OcpProblem& problem, int k, const OcpTrajectory& w, NodeEvaluation& e) {
    (void)problem, (void)k, (void)w, (void)e;
  }
  /// The constraint rows the term adds at node k (none by default) ...
  virtual int rowCount(const OcpProblem& problem, int k) const {
    (void)problem, (void)k;
    return 0;
  }
  /// ... and adding them, after the problem's own rows.
  virtual void addRows(const OcpProblem& problem, int k, const OcpTrajectory& w, NodeEvaluation& e,
                       ConstraintRows& rows) {
    (void)problem, (void)k, (void)w, (void)e, (void)rows;
  }
};

}  // namespace dwmpc
