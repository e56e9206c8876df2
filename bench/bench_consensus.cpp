// One ADMM iteration against one centralised SQP step, in one run (issue: consensus
// engine). All at a converged, warm state of the shipped trot problems:
//   - BM_CentralRti:   one real-time iteration of the whole-body problem (sqp backend);
//   - BM_LocalRti:     one subsystem's real-time iteration with its consensus terms (the
//                      paper's metric is the slowest subsystem's);
//   - BM_AdmmIteration: the whole ADMM iteration, wall time: local steps on the worker
//                      threads (or one after another), exchange, dual update.
// Run with
//   build/bench/bench_consensus --benchmark_repetitions=15 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <dwmpc/config/problem_config.hpp>
#include <dwmpc/subsystems/distributed_problem.hpp>
#include <map>
#include <sqp_solver.hpp>

namespace {

using namespace dwmpc;

/// A problem, its centralised solution and a converged distributed state, built once.
struct Fixture {
  Fixture(const std::string& problem, const std::string& split_name, bool parallel) {
    const std::string dir = DWMPC_CONFIG_DIR;
    config = loadProblemConfig(dir + "/problems/" + problem + ".toml");
    built = buildProblem(config);
    split = loadSplitConfig(dir + "/splits/" + split_name + ".toml");
    resolveSplit(split, *built.model, config.contacts);
    split.consensus.parallel = parallel;
    // The centralised step with the centralised split's options (the same Newton step
    // as the splits' local solvers).
    SplitConfig centralized = loadSplitConfig(dir + "/splits/centralized.toml");
    central.setOptions(centralized.subsystems.front().options);
    central.setup(*built.ocp);
    solution = built.initial_guess;
    central.solve(solution);
    dist = makeDistributed(*built.ocp, split, registry);
    dist.engine->setTrajectory(solution);
    for (int i = 0; i < 60; ++i) dist.engine->iterate();
  }
  ProblemConfig config;
  BuiltProblem built;
  SplitConfig split;
  sqp::SqpSolver central;
  OcpTrajectory solution;
  SolverRegistry registry;
  DistributedProblem dist;
};

Fixture& fixture(const std::string& problem, const std::string& split, bool parallel = true) {
  static std::map<std::string, std::unique_ptr<Fixture>> cache;
  auto& f = cache[problem + split + (parallel ? "+threads" : "")];
  if (!f) f = std::make_unique<Fixture>(problem, split, parallel);
  return *f;
}

void BM_CentralRti(benchmark::State& state, const char* problem, const char* split) {
  Fixture& f = fixture(problem, split);
  for (auto _ : state) {
    OcpTrajectory w = f.solution;
    f.central.rtiStep(w);
    benchmark::DoNotOptimize(w.q.back().data());
  }
  state.counters["nz"] = f.built.ocp->nx() + f.built.ocp->nu();
}

void BM_LocalRti(benchmark::State& state, const char* problem, const char* split, int subsystem) {
  Fixture& f = fixture(problem, split);
  SubsystemSolver& solver = *f.dist.solvers[subsystem];
  const OcpTrajectory start = f.dist.engine->localTrajectory(subsystem);
  for (auto _ : state) {
    OcpTrajectory w = start;
    solver.rtiStep(w);
    benchmark::DoNotOptimize(w.q.back().data());
  }
  state.counters["nz"] = f.dist.problems[subsystem]->nx() + f.dist.problems[subsystem]->nu();
  state.SetLabel(f.split.subsystems[subsystem].name);
}

void BM_AdmmIteration(benchmark::State& state, const char* problem, const char* split, bool parallel) {
  Fixture& f = fixture(problem, split, parallel);
  for (auto _ : state) benchmark::DoNotOptimize(f.dist.engine->iterate().history.front().residual);
  state.SetLabel(parallel ? "one thread per subsystem" : "subsystems one after another");
}

}  // namespace

BENCHMARK_CAPTURE(BM_CentralRti, quadruped, "quadruped_trot", "quadruped_front_back")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_LocalRti, quadruped_front, "quadruped_trot", "quadruped_front_back", 0)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_LocalRti, quadruped_hind, "quadruped_trot", "quadruped_front_back", 1)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_AdmmIteration, quadruped_threads, "quadruped_trot", "quadruped_front_back", true)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_AdmmIteration, quadruped_sequential, "quadruped_trot", "quadruped_front_back", false)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_CentralRti, arm, "quadruped_arm_trot", "quadruped_arm_three")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_LocalRti, arm_arm, "quadruped_arm_trot", "quadruped_arm_three", 0)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_LocalRti, arm_front, "quadruped_arm_trot", "quadruped_arm_three", 1)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_LocalRti, arm_hind, "quadruped_arm_trot", "quadruped_arm_three", 2)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_AdmmIteration, arm_threads, "quadruped_arm_trot", "quadruped_arm_three", true)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_AdmmIteration, arm_sequential, "quadruped_arm_trot", "quadruped_arm_three", false)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

BENCHMARK_MAIN();
