#pragma once
// The terms consensus ADMM adds to a subsystem's cost (design-notes section 1):
//
//   sum_k 1/2 ||v_base,k - (vbar_k - y_k)||^2_rho  +  sum_k 1/2 ||x_k (-) x^n_k||^2_sigma
//
// The first pulls the subsystem's base twist towards the consensus (the average over
// subsystems) shifted by its scaled dual y; the second is the proximal term towards the
// subsystem's last iterate, which the paper found necessary for stability. Both start at
// node 1: node 0 is fixed by the measured state.

#include <dwmpc/model/spatial.hpp>
#include <vector>

namespace dwmpc {

struct ConsensusTerms {
  bool active = false;
  Vec6 rho = Vec6::Constant(2.0);            // per base twist entry (world linear, body angular)
  double sigma = 0.0;                        // per state entry (tangent space)
  std::vector<Vec6> base_twist_target;       // N + 1 entries: vbar_k - y_k
  std::vector<VecX> proximal_q, proximal_v;  // N + 1 full states; empty: no proximal term
};

}  // namespace dwmpc
