#pragma once
// A real-time step's linearisation kept for a re-solve: when only the consensus targets'
// gradient changes between ADMM iterations, the step costs back-solves.

#include "sqp_workspace.hpp"

namespace dwmpc::sqp {

/// Keeps w and the nodes' slacks, duals and multipliers as ws.last_rti, with the
/// consensus targets' gradient there.
void keepLinearisation(SqpWorkspace& ws, const OcpTrajectory& w);

/// Back at the kept linearisation point with the consensus targets' new gradient: the
/// warm start restored, the gradients moved by the change (the Hessian does not change);
/// delta_gp is that change per node in the factor's variable order.
void restoreLinearisation(SqpWorkspace& ws, std::vector<VecX>& delta_gp);

}  // namespace dwmpc::sqp
