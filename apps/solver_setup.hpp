#pragma once
// What `dwmpc solve` and `dwmpc compare` share: making a configured backend for a problem
// file, and the median of per-iteration times.
#include <dwmpc/config/problem_config.hpp>
#include <dwmpc/solver/solver_registry.hpp>

namespace dwmpc::app {

/// The backend from the registry, given the problem's [solver.options] when it is the
/// problem's own backend, then `extra` (from `extra_where`, e.g. a suite's case table).
/// Option errors are ConfigErrors naming the file and table they came from.
SolverHandle makeSolver(const SolverRegistry& registry, const std::string& backend,
                        const ProblemConfig& config, const SolverOptions* extra = nullptr,
                        const std::string& extra_where = "");

double median(std::vector<double> values);

}  // namespace dwmpc::app
