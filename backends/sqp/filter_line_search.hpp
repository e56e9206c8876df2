#pragma once
// Filter-type acceptance of a step (after Waechter and Biegler): a trial point must reduce
// the infeasibility or the barrier objective; near feasibility, where the step is a
// descent direction, the barrier objective must satisfy Armijo. Unlike an l1 merit with
// large multipliers, this accepts full Gauss-Newton steps near the solution.

#include "sqp_workspace.hpp"

namespace dwmpc::sqp {

/// Halves alpha from its value on entry until w retracted along dz by alpha is accepted
/// (then w is that point and true is returned), at most 25 times. Reads the nodes' slack
/// steps; evaluates trial points into ws.trial.
bool filterLineSearch(SqpWorkspace& ws, OcpTrajectory& w, const std::vector<VecX>& dz, double& alpha,
                      bool print);

}  // namespace dwmpc::sqp
