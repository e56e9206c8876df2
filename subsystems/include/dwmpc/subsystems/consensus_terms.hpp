#pragma once
// The terms consensus ADMM adds to a subsystem's cost (design-notes section 1):
//
//   sum_k 1/2 ||v_base,k - (vbar_k - y_k)||^2_rho  +  sum_k 1/2 ||x_k (-) x^n_k||^2_sigma
//
// The first pulls the subsystem's base twist towards the consensus (the average over
// subsystems) shifted by its scaled dual y; the second is the proximal term towards the
// subsystem's last iterate, which the paper found necessary for stability. Both start at
// node 1: node 0 is fixed by the measured state.
//
// With shared contact forces a subsystem also optimises local copies of the other
// subsystems' contact forces (they act on its base), and every copy, the owner's too, is
// pulled towards the average of the copies in the same way:
//
//   sum_k 1/2 rho_force ||lambda_k - (lambda_bar_k - y_lambda,k)||^2      (k = 0 .. N-1)
//
// With exchanged sensitivities (ConsensusSettings::exchange_sensitivities) a subsystem's
// cost also has a linear term per node, g_k^T (x_k (-) x^s_k) on its own state: what its
// motion does to the other subsystems' dynamics, priced by their multipliers (their
// Lagrangian's gradient with respect to the parameters it supplies them). It is what the
// other subsystems' dynamics would add to its stationarity in the centralised problem.
//
// The shares split the terms that several subsystems carry (the base tracking cost, the
// force regularisation) so that the local costs add up to the centralised cost: the
// consensus fixed point is then the centralised optimum up to the parameters' coupling
// (OcpProblem::setCostShares).

#include <dwmpc/ocp/node_term.hpp>
#include <vector>

namespace dwmpc {

struct ConsensusTerms {
  bool active = false;
  Vec6 rho = Vec6::Constant(2.0);            // per base twist entry (world linear, body angular)
  double sigma = 0.0;                        // per state entry (tangent space)
  std::vector<Vec6> base_twist_target;       // N + 1 entries: vbar_k - y_k
  std::vector<VecX> proximal_q, proximal_v;  // N + 1 full states; empty: no proximal term
  double rho_force = 0.0;                    // per force entry [1/N^2]
  std::vector<VecX> force_target;            // N entries, 3 per contact frame: lambda_bar - y
  // Prices of the own motion in the other subsystems' dynamics: N + 1 entries, each over the
  // own (dq, dv) and then, optionally, 3 per contact frame on the own forces; empty: none.
  std::vector<VecX> sensitivity_gradient;
  std::vector<VecX> sensitivity_q, sensitivity_v;  // N + 1 full states: where g was taken
  std::vector<VecX> sensitivity_lambda;            // N full force vectors: where g was taken
};

/// The terms above, added to each node of a subsystem's problem. The engine sets the
/// weights once and rewrites the targets in place every iteration, so nothing is allocated
/// once sizes settle.
class ConsensusNodeTerm final : public NodeTerm {
 public:
  ConsensusTerms terms;

  std::string name() const override { return "consensus"; }
  /// The base twist, proximal and sensitivity terms.
  void addCosts(const OcpProblem& problem, int k, const OcpTrajectory& w, NodeEvaluation& e) override;
  /// The shared forces' consensus.
  void addControlCosts(const OcpProblem& problem, int k, const OcpTrajectory& w, NodeEvaluation& e) override;
  /// g (nz(k)) <- the gradient at node k of the terms whose targets the engine rewrites
  /// every iteration (base twist and shared forces; not the proximal term, whose anchor
  /// it keeps): a re-solve of one linearisation with new targets changes the gradient by
  /// the change of this, the Hessian stays as it is.
  void targetGradient(const OcpProblem& problem, int k, const OcpTrajectory& w, VecX& g) const;

 private:
  /// The terms whose targets move, as f(z, residual, weight) with z the index in z_k: the
  /// base twist from node 1 on (twist), the shared forces at k < N (forces).
  template <class F>
  void forEachTargetTerm(const OcpProblem& problem, int k, const OcpTrajectory& w, bool twist, bool forces,
                         F&& f) const;
  /// The own state's tangent offset at node k from an anchor state (q_anchor, v_anchor):
  /// scalar(z, offset) for each velocity entry and each position entry but the base
  /// rotation's, then rotation(r) with the base rotation's offset (d r / d dq_rotation =
  /// J_r^-1(r)) when the base is own.
  template <class Scalar, class Rotation>
  void forEachStateOffset(const OcpProblem& problem, int k, const OcpTrajectory& w, const VecX& q_anchor,
                          const VecX& v_anchor, Scalar&& scalar, Rotation&& rotation) const;
  void addTargetCosts(const OcpProblem& problem, int k, const OcpTrajectory& w, NodeEvaluation& e, bool twist,
                      bool forces) const;
  void addProximalCost(const OcpProblem& problem, int k, const OcpTrajectory& w, NodeEvaluation& e) const;
  void addSensitivityCost(const OcpProblem& problem, int k, const OcpTrajectory& w, NodeEvaluation& e) const;
};

/// The linear terms a re-solve of one linearisation needs (SubsystemSolver::resolveStep):
/// the change of the targets' gradient at the linearisation point since the last solve.
class TargetGradientChange {
 public:
  /// Before a real-time step from w: the targets' gradient there.
  void keep(const ConsensusNodeTerm& term, const OcpProblem& problem, const OcpTrajectory& w);
  /// The change since the last keep() or change(), at the kept point (keep() first).
  const std::vector<VecX>& change(const ConsensusNodeTerm& term, const OcpProblem& problem);

 private:
  OcpTrajectory point_;
  std::vector<VecX> gradient_, change_;
};

}  // namespace dwmpc
