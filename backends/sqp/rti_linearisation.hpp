#pragma once
// A real-time step's linearisation kept for a re-solve: when only the cost's linear terms
// change between calls (an ADMM iteration's duals and consensus), the step costs back-solves.

#include "sqp_workspace.hpp"

namespace dwmpc::sqp {

/// Keeps w and the nodes' slacks, duals and multipliers as ws.last_rti.
void keepLinearisation(SqpWorkspace& ws, const OcpTrajectory& w);

/// Back at the kept linearisation point with the gradient changed by gradient_change (per
/// node): the warm start restored, the gradients moved (the Hessian does not change);
/// delta_gp is that change per node in the factor's variable order.
void restoreLinearisation(SqpWorkspace& ws, const std::vector<VecX>& gradient_change,
                          std::vector<KeptVector>& delta_gp);

}  // namespace dwmpc::sqp
