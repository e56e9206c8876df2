#pragma once
// A backend configured from a problem file: the registry that searches the caller's and
// the problem's plugin directories, and the backend with the problem's options. What the
// command line and the Python module share.
#include <dwmpc/config/problem_config.hpp>
#include <dwmpc/solver/solver_registry.hpp>
#include <string>
#include <vector>

namespace dwmpc {

/// The backend from the registry, given the problem's [solver.options] when it is the
/// problem's own backend, then `extra` (from `extra_where`, e.g. a suite's case table).
/// Option errors are ConfigErrors naming the file and table they came from.
SolverHandle makeSolver(const SolverRegistry& registry, const std::string& backend,
                        const ProblemConfig& config, const SolverOptions* extra = nullptr,
                        const std::string& extra_where = "");

/// The registry searching the caller's plugin directories, then the problem's.
SolverRegistry makeRegistry(const std::vector<std::string>& plugin_path, const ProblemConfig& config);

}  // namespace dwmpc
