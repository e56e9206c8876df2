#pragma once
// The convergence measures of an iterate, as Ipopt defines them.

#include "sqp_workspace.hpp"

namespace dwmpc::sqp {

/// Max |dL/dz| with the current multipliers, scaled by the multipliers' mean size as
/// Ipopt does (s_max = 100).
double stationarity(const SqpWorkspace& ws, const OcpEvaluation& e);

/// Largest product of a bound dual and its gap.
double complementarity(const SqpWorkspace& ws, const OcpEvaluation& e);

}  // namespace dwmpc::sqp
