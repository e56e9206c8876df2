#include "solver_setup.hpp"

#include <algorithm>
#include <dwmpc/config/toml_reader.hpp>

namespace dwmpc::app {

SolverHandle makeSolver(const SolverRegistry& registry, const std::string& backend,
                        const ProblemConfig& config, const SolverOptions* extra,
                        const std::string& extra_where) {
  SolverHandle solver = registry.create(backend);
  try {
    if (backend == config.backend) solver->setOptions(config.solver_options);
  } catch (const SolverError& e) {
    throw ConfigError(config.file + ": solver.options: " + e.what());
  }
  try {
    if (extra) solver->setOptions(*extra);
  } catch (const SolverError& e) {
    throw ConfigError(extra_where + ": " + e.what());
  }
  return solver;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace dwmpc::app
