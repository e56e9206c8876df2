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
// consensus fixed point is then the centralised optimum up to the parameters' coupling.

#include <dwmpc/model/spatial.hpp>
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
  double base_share = 1.0;                   // of the base tracking cost
  std::vector<double> force_share;           // per contact frame, of the force regularisation
  // Prices of the own motion in the other subsystems' dynamics: N + 1 entries, each over the
  // own (dq, dv) and then, optionally, 3 per contact frame on the own forces; empty: none.
  std::vector<VecX> sensitivity_gradient;
  std::vector<VecX> sensitivity_q, sensitivity_v;  // N + 1 full states: where g was taken
  std::vector<VecX> sensitivity_lambda;            // N full force vectors: where g was taken
};

}  // namespace dwmpc
