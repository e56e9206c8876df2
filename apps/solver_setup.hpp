#pragma once
// What the commands share: making a configured backend for a problem file, and the
// statistics of recorded times (median, quantiles).
#include <dwmpc/config/problem_config.hpp>
#include <dwmpc/solver/solver_registry.hpp>
#include <dwmpc/subsystems/distributed_problem.hpp>

namespace dwmpc::app {

/// The backend from the registry, given the problem's [solver.options] when it is the
/// problem's own backend, then `extra` (from `extra_where`, e.g. a suite's case table).
/// Option errors are ConfigErrors naming the file and table they came from.
SolverHandle makeSolver(const SolverRegistry& registry, const std::string& backend,
                        const ProblemConfig& config, const SolverOptions* extra = nullptr,
                        const std::string& extra_where = "");

/// The registry searching the command line's plugin directories, then the problem's.
SolverRegistry makeRegistry(const std::vector<std::string>& plugin_path, const ProblemConfig& config);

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
