#include "solve_command.hpp"

#include <algorithm>
#include <cstdio>
#include <dwmpc/config/problem_config.hpp>
#include <dwmpc/config/toml_reader.hpp>
#include <dwmpc/solver/solver_registry.hpp>
#include <memory>

#include "solver_setup.hpp"

namespace dwmpc::app {

namespace {

struct SolveArgs {
  std::string problem;
  std::string backend;
  std::vector<std::string> plugin_path;
  bool json = false;
  bool rti = false;
};

int runSolve(const SolveArgs& a) {
  const ProblemConfig config = loadProblemConfig(a.problem);
  BuiltProblem built = buildProblem(config);
  SolverRegistry registry;
  for (const auto& d : a.plugin_path) registry.addSearchPath(d);
  for (const auto& d : config.plugin_path) registry.addSearchPath(d);
  const std::string backend = a.backend.empty() ? config.backend : a.backend;
  SolverHandle solver = makeSolver(registry, backend, config);
  solver->setup(*built.ocp);
  OcpTrajectory w = built.initial_guess;
  const SolverStatus status = a.rti ? solver->rtiStep(w) : solver->solve(w);
  const SolverStatistics& s = solver->statistics();
  const double med_ms = 1e3 * median(s.iteration_seconds);
  if (a.json) {
    std::printf(
        "{\"problem\": \"%s\", \"backend\": \"%s\", \"status\": \"%s\", \"iterations\": %d, \"cost\": %.10e, "
        "\"violation\": %.3e, \"stationarity\": %.3e, \"complementarity\": %.3e, \"median_iteration_ms\": "
        "%.4f, "
        "\"total_s\": %.4f, \"nodes\": %d, \"nx\": %d, \"nu\": %d}\n",
        a.problem.c_str(), backend.c_str(), toString(status), s.iterations, s.cost, s.violation,
        s.stationarity, s.complementarity, med_ms, s.total_seconds, built.ocp->horizon(), built.ocp->nx(),
        built.ocp->nu());
  } else {
    std::printf("problem      %s (N = %d, nx = %d, nu = %d per node)\n", a.problem.c_str(),
                built.ocp->horizon(), built.ocp->nx(), built.ocp->nu());
    std::printf("backend      %s\n", backend.c_str());
    std::printf("status       %s\n", toString(status));
    std::printf("iterations   %d\n", s.iterations);
    std::printf("cost         %.10e\n", s.cost);
    std::printf("violation    %.3e\n", s.violation);
    if (s.stationarity >= 0)
      std::printf("stationarity %.3e (scaled)\n", s.stationarity);
    else
      std::printf("stationarity n/a (not reported by this backend)\n");
    std::printf("time         %.3f ms median per iteration, %.3f s total\n", med_ms, s.total_seconds);
  }
  return isFailure(status) ? 1 : 0;
}

}  // namespace

void addSolveCommand(CLI::App& app) {
  auto args = std::make_shared<SolveArgs>();
  CLI::App* cmd = app.add_subcommand("solve",
                                     "Solve an optimal control problem from a TOML file; exits 1 when the "
                                     "backend reports a failure");
  cmd->add_option("--problem", args->problem, "Problem file (configs/problems/*.toml)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--backend", args->backend, "Backend name (default: the problem's solver.backend)");
  cmd->add_option("--plugin-path", args->plugin_path, "Extra directories to search for backend plugins");
  cmd->add_flag("--rti", args->rti, "One real-time iteration instead of a full solve");
  cmd->add_flag("--json", args->json, "Print one JSON object");
  cmd->callback([args] {
    const int code = runSolve(*args);
    if (code != 0) throw CLI::RuntimeError(code);
  });
}

}  // namespace dwmpc::app
