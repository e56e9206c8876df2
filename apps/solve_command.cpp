#include "solve_command.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <dwmpc/config/problem_config.hpp>
#include <dwmpc/config/toml_reader.hpp>
#include <dwmpc/ocp/trajectory_deviation.hpp>
#include <dwmpc/solver/solver_registry.hpp>
#include <dwmpc/subsystems/distributed_problem.hpp>
#include <memory>
#include <string>

#include "solver_setup.hpp"

namespace dwmpc::app {

namespace {

struct SolveArgs {
  std::string problem;
  std::string backend;
  std::vector<std::string> plugin_path;
  std::string split;
  bool json = false;
  bool rti = false;
  bool compare_centralized = false;
  bool from_centralized = false;
  bool exchange_sensitivities = false;  // over the split file's setting
};

int runCentralized(const SolveArgs& a);
int runDistributed(const SolveArgs& a);

int runSolve(const SolveArgs& a) { return a.split.empty() ? runCentralized(a) : runDistributed(a); }

int runCentralized(const SolveArgs& a) {
  const ProblemConfig config = loadProblemConfig(a.problem);
  BuiltProblem built = buildProblem(config);
  const SolverRegistry registry = makeRegistry(a.plugin_path, config);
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
        "\"total_s\": %.4f, \"nodes\": %d, \"nx\": %d, \"nu\": %d",
        a.problem.c_str(), backend.c_str(), toString(status), s.iterations, s.cost, s.violation,
        s.stationarity, s.complementarity, med_ms, s.total_seconds, built.ocp->horizon(), built.ocp->nx(),
        built.ocp->nu());
    // Every iterate's cost and violation, as the backend recorded them (the start first).
    std::printf(", \"cost_history\": [");
    for (std::size_t i = 0; i < s.cost_history.size(); ++i)
      std::printf("%s%.10e", i ? ", " : "", s.cost_history[i]);
    std::printf("], \"violation_history\": [");
    for (std::size_t i = 0; i < s.violation_history.size(); ++i)
      std::printf("%s%.3e", i ? ", " : "", s.violation_history[i]);
    std::printf("]}\n");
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

/// The centralised solution beside a distributed one: the reference for the deviation.
struct CentralisedReference {
  std::string status;
  double median_ms = std::nan("");
  double base_deviation = std::nan(""), joint_deviation = std::nan("");
};

/// Medians over the ADMM iterations.
struct IterationMedians {
  double slowest_ms = 0.0, wall_ms = 0.0;
};

IterationMedians iterationMedians(const ConsensusReport& report) {
  std::vector<double> slowest, wall;
  for (const auto& r : report.history) {
    slowest.push_back(r.slowest_seconds);
    wall.push_back(r.wall_seconds);
  }
  return {1e3 * median(slowest), 1e3 * median(wall)};
}

void printDistributedJson(const SolveArgs& a, const ConsensusReport& report, const CentralisedReference& c) {
  const IterationMedians t = iterationMedians(report);
  const double res = report.history.empty() ? std::nan("") : report.history.back().residual;
  std::printf(
      "{\"problem\": \"%s\", \"split\": \"%s\", \"status\": \"%s\", \"iterations\": %d, "
      "\"residual\": %.4e, \"median_slowest_subsystem_ms\": %.4f, \"median_wall_ms\": %.4f",
      a.problem.c_str(), a.split.c_str(), toString(report.status), report.iterations, res, t.slowest_ms,
      t.wall_ms);
  if (!report.failed_subsystem.empty())
    std::printf(", \"failed_subsystem\": \"%s\", \"failure\": \"%s\"", report.failed_subsystem.c_str(),
                report.failure.c_str());
  std::printf(", \"residual_history\": [");
  for (std::size_t i = 0; i < report.history.size(); ++i)
    std::printf("%s%.4e", i ? ", " : "", report.history[i].residual);
  std::printf("], \"force_residual_history\": [");
  for (std::size_t i = 0; i < report.history.size(); ++i)
    std::printf("%s%.4e", i ? ", " : "", report.history[i].force_residual);
  std::printf("]");
  if (a.compare_centralized)
    std::printf(
        ", \"centralized_status\": \"%s\", \"centralized_median_iteration_ms\": %.4f, "
        "\"max_base_position_deviation_m\": %.4e, \"max_joint_deviation_rad\": %.4e",
        c.status.c_str(), c.median_ms, c.base_deviation, c.joint_deviation);
  std::printf("}\n");
}

void printDistributedText(const SolveArgs& a, const DistributedSetup& setup, const ConsensusReport& report,
                          const CentralisedReference& c) {
  const SplitConfig& split = setup.split;
  const DistributedProblem& dist = setup.dist;
  const IterationMedians t = iterationMedians(report);
  std::printf("problem      %s (N = %d)\n", a.problem.c_str(), setup.built.ocp->horizon());
  std::printf("split        %s:", a.split.c_str());
  for (std::size_t i = 0; i < split.subsystems.size(); ++i)
    std::printf(" %s (%s, nx %d, nu %d)", split.subsystems[i].name.c_str(),
                split.subsystems[i].backend.c_str(), dist.problems[i]->nx(), dist.problems[i]->nu());
  std::printf("\n\n  iter   ||r||_2      ||r_force|| [N]   max local viol   slowest [ms]   wall [ms]\n");
  for (std::size_t i = 0; i < report.history.size(); ++i) {
    const ConsensusIteration& r = report.history[i];
    std::printf("  %4zu   %.4e   %.4e        %.3e        %9.3f   %9.3f\n", i + 1, r.residual,
                r.force_residual, r.worstViolation(), 1e3 * r.slowest_seconds, 1e3 * r.wall_seconds);
  }
  std::printf("\nstatus       %s after %d iterations\n", toString(report.status), report.iterations);
  if (!report.failed_subsystem.empty()) std::printf("failed       %s\n", report.failure.c_str());
  std::printf("time         %.3f ms median slowest subsystem, %.3f ms median wall per iteration\n",
              t.slowest_ms, t.wall_ms);
  if (a.compare_centralized) {
    std::printf("centralised  %s (%s), %.3f ms median per iteration\n", c.status.c_str(),
                setup.config.backend.c_str(), c.median_ms);
    std::printf("deviation    base position %.3e m, joints %.3e rad (max over the horizon)\n",
                c.base_deviation, c.joint_deviation);
  }
}

int runDistributed(const SolveArgs& a) {
  // Braces: the problem file is read before the split file, whose errors come second.
  RegisteredDistributedSetup command{loadProblemConfig(a.problem), loadSplitConfig(a.split), a.plugin_path,
                                     exchangeSensitivitiesWhenAsked(a.exchange_sensitivities)};
  DistributedSetup& setup = command.setup;
  const ProblemConfig& config = setup.config;
  BuiltProblem& built = setup.built;
  ConsensusEngine& engine = *setup.dist.engine;

  // The centralised solution of the same problem: the reference for the deviation, and the
  // start of the ADMM with --from-centralized.
  CentralisedReference central;
  OcpTrajectory wc = built.initial_guess;
  if (a.compare_centralized || a.from_centralized) {
    SolverHandle solver = makeSolver(command.registry, config.backend, config);
    solver->setup(*built.ocp);
    central.status = toString(solver->solve(wc));
    central.median_ms = 1e3 * median(solver->statistics().iteration_seconds);
  }
  engine.setTrajectory(a.from_centralized ? wc : built.initial_guess);
  const ConsensusReport report = a.rti ? engine.iterate() : engine.solve();
  if (a.compare_centralized) {
    const TrajectoryDeviation d = maxDeviation(*built.model, engine.trajectory(), wc);
    central.base_deviation = d.base_position;
    central.joint_deviation = d.joints;
  }
  if (a.json)
    printDistributedJson(a, report, central);
  else
    printDistributedText(a, setup, report, central);
  return report.status == ConsensusStatus::SubsystemFailed ? 1 : 0;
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
  cmd->add_option("--split", args->split,
                  "Split definition (configs/splits/*.toml): solve distributed with consensus ADMM")
      ->check(CLI::ExistingFile);
  cmd->add_flag("--from-centralized", args->from_centralized,
                "With --split: start the ADMM from the centralised solution (where a receding-horizon "
                "MPC starts each tick: near a solution), not from the problem's standing guess");
  cmd->add_flag("--compare-centralized", args->compare_centralized,
                "With --split: also solve centralised and report the deviation");
  cmd->add_flag("--rti", args->rti, "One real-time iteration (with --split: one ADMM iteration)");
  cmd->add_flag("--json", args->json, "Print one JSON object");
  cmd->add_flag("--exchange-sensitivities", args->exchange_sensitivities,
                "With --split: price each subsystem's effect on the others' dynamics ([consensus] "
                "exchange_sensitivities)");
  cmd->callback([args] {
    const int code = runSolve(*args);
    if (code != 0) throw CLI::RuntimeError(code);
  });
}

}  // namespace dwmpc::app
