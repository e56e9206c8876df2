#include <dwmpc/config/toml_reader.hpp>
#include <dwmpc/solver/configured_solver.hpp>

namespace dwmpc {

SolverHandle makeSolver(const SolverRegistry& registry, const std::string& backend,
                        const ProblemConfig& config, const SolverOptions* extra,
                        const std::string& extra_where) {
  SolverHandle solver;
  try {
    solver = registry.create(backend);
  } catch (const PluginError& e) {
    // The problem file's key that asked for it (a backend from the command line or a suite
    // is named by its caller).
    if (backend != config.backend) throw;
    throw ConfigError(config.file + ": solver.backend: " + e.what());
  }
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

SolverRegistry makeRegistry(const std::vector<std::string>& plugin_path, const ProblemConfig& config) {
  SolverRegistry registry;
  for (const auto& d : plugin_path) registry.addSearchPath(d);
  for (const auto& d : config.plugin_path) registry.addSearchPath(d);
  return registry;
}

}  // namespace dwmpc
