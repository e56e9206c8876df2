#pragma once
// What the commands share: the statistics of recorded times (median, quantiles). The
// configured backend is core's (configured_solver.hpp), a problem with a split and its
// registry the subsystems layer's (RegisteredDistributedSetup).
#include <dwmpc/config/problem_config.hpp>
#include <dwmpc/solver/configured_solver.hpp>
#include <dwmpc/solver/solver_registry.hpp>
#include <dwmpc/subsystems/distributed_problem.hpp>

namespace dwmpc::app {

/// q-th quantile (0..1) of values, linear interpolation, NaN entries left out; NaN when
/// none is left.
double quantile(std::vector<double> values, double q);
/// The 0.5 quantile; 0 when empty (a solve that failed before its first iteration).
double median(const std::vector<double>& values);

}  // namespace dwmpc::app
