// One real-time iteration (linearise the OCP + one condensed KKT solve) of the shipped
// problems, warm started, with the sqp backend (both Schur complement factorisations). Run with
//   build/bench/bench_ocp --benchmark_repetitions=10 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <dwmpc/config/problem_config.hpp>
#include <sqp_solver.hpp>

namespace {

using namespace dwmpc;

void BM_RtiStep(benchmark::State& state, const char* problem, const char* schur_factorization) {
  const ProblemConfig config =
      loadProblemConfig(std::string(DWMPC_CONFIG_DIR) + "/problems/" + problem + ".toml");
  BuiltProblem built = buildProblem(config);
  sqp::SqpSolver solver;
  solver.setOptions({{"schur_factorization", std::string(schur_factorization)}});
  solver.setup(*built.ocp);
  OcpTrajectory w = built.initial_guess;
  for (int i = 0; i < 3; ++i) solver.rtiStep(w);  // warm-up: symbolic analysis, allocations
  for (auto _ : state) {
    OcpTrajectory trial = w;  // the same linearisation point every time
    solver.rtiStep(trial);
    benchmark::DoNotOptimize(trial.q.back().data());
  }
  state.counters["nodes"] = built.ocp->horizon();
  state.counters["nz"] = built.ocp->nx() + built.ocp->nu();
}

void BM_Evaluate(benchmark::State& state, const char* problem) {
  const ProblemConfig config =
      loadProblemConfig(std::string(DWMPC_CONFIG_DIR) + "/problems/" + problem + ".toml");
  BuiltProblem built = buildProblem(config);
  OcpEvaluation e;
  for (auto _ : state) {
    built.ocp->evaluate(built.initial_guess, e);
    benchmark::DoNotOptimize(e.cost);
  }
}

}  // namespace

BENCHMARK_CAPTURE(BM_RtiStep, quadruped_trot, "quadruped_trot", "cholmod")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_RtiStep, quadruped_trot_block, "quadruped_trot", "block_tridiagonal")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Evaluate, quadruped_trot, "quadruped_trot")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_RtiStep, quadruped_arm_trot, "quadruped_arm_trot", "cholmod")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_RtiStep, quadruped_arm_trot_block, "quadruped_arm_trot", "block_tridiagonal")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Evaluate, quadruped_arm_trot, "quadruped_arm_trot")->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
