#pragma once
// What the commands share: a problem with a split, and the statistics of recorded times
// (median, quantiles); the configured backend is core's (configured_solver.hpp).
#include <dwmpc/config/problem_config.hpp>
#include <dwmpc/solver/configured_solver.hpp>
#include <dwmpc/solver/solver_registry.hpp>
#include <dwmpc/subsystems/distributed_problem.hpp>

namespace dwmpc::app {

/// A problem with a split, as `solve --split` and `study convergence` take them: the
/// registry (makeRegistry) and the distributed setup, with exchanged sensitivities when
/// `exchange_sensitivities` (--exchange-sensitivities), else as the split has them. The
/// registry is declared first: the setup's solvers go before the plugins they came from.
class SplitCommandSetup {
 public:
  SplitCommandSetup(const ProblemConfig& config, const std::string& split_file,
                    const std::vector<std::string>& plugin_path, bool exchange_sensitivities);
  const SolverRegistry registry;
  DistributedSetup setup;
};

/// q-th quantile (0..1) of values, linear interpolation, NaN entries left out; NaN when
/// none is left.
double quantile(std::vector<double> values, double q);
/// The 0.5 quantile; 0 when empty (a solve that failed before its first iteration).
double median(const std::vector<double>& values);

}  // namespace dwmpc::app
