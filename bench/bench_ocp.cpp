// One real-time iteration (linearise the OCP + one condensed KKT solve) of the shipped
// problems with the sqp backend (both Schur complement factorisations), at the barrier of
// the shipped MPC (mu_rti 1e-2). Every benchmark iteration is a tick, as in
// bench_consensus: from a settled iterate, the measured base velocity is off the plan by
// +-kMeasurementOffset in turns, and the trajectory and the solver's warm start move on
// together (a trajectory reset to the same point while the warm start moves on would time
// a step that is not the closed loop's). Run with
//   build/bench/bench_ocp --benchmark_repetitions=10 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <dwmpc/config/problem_config.hpp>
#include <sqp_solver.hpp>

namespace {

using namespace dwmpc;

constexpr double kMeasurementOffset = 0.02;  // [m/s], the trot's rms velocity error is 0.03

void BM_RtiStep(benchmark::State& state, const char* problem, const char* schur_factorization) {
  const ProblemConfig config =
      loadProblemConfig(std::string(DWMPC_CONFIG_DIR) + "/problems/" + problem + ".toml");
  BuiltProblem built = buildProblem(config);
  sqp::SqpSolver solver;
  solver.setOptions({{"schur_factorization", std::string(schur_factorization)}, {"mu_rti", 1e-2}});
  solver.setup(*built.ocp);
  OcpTrajectory w = built.initial_guess;
  for (int i = 0; i < 30; ++i) solver.rtiStep(w);  // settle: symbolic analysis, allocations
  const VecX q0 = built.ocp->initialConfiguration(), v0 = built.ocp->initialVelocity();
  long ticks = 0, failed = 0;
  for (auto _ : state) {
    VecX v = v0;
    v[0] += (ticks++ % 2 == 0 ? 1.0 : -1.0) * kMeasurementOffset;
    built.ocp->setInitialState(q0, v);
    failed += solver.rtiStep(w) != SolverStatus::StepTaken;
    benchmark::DoNotOptimize(w.q.back().data());
  }
  state.counters["failed"] = static_cast<double>(failed);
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
