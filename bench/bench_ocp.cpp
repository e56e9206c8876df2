// One real-time iteration (linearise the OCP + one condensed KKT solve) of the shipped
// problems with the sqp backend (both Schur complement factorisations), at the barrier of
// the shipped MPC (mu_rti 1e-2). Every benchmark iteration is a tick, as in
// bench_consensus: from a settled iterate, the measured base velocity is off the plan by
// +-kMeasurementOffset in turns, and the trajectory and the solver's warm start move on
// together (a trajectory reset to the same point while the warm start moves on would time
// a step that is not the closed loop's). Run with
//   build/bench/bench_ocp --benchmark_repetitions=10 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <Eigen/Cholesky>
#include <algorithm>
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
  sqp::StepProfile spent;  // summed over the ticks
  sqp::StepFlops flops;
  for (auto _ : state) {
    VecX v = v0;
    v[0] += (ticks++ % 2 == 0 ? 1.0 : -1.0) * kMeasurementOffset;
    built.ocp->setInitialState(q0, v);
    failed += solver.rtiStep(w) != SolverStatus::StepTaken;
    benchmark::DoNotOptimize(w.q.back().data());
    spent += solver.profile();
    flops += solver.stepFlops();
  }
  state.counters["failed"] = static_cast<double>(failed);
  state.counters["nodes"] = built.ocp->horizon();
  state.counters["nz"] = built.ocp->nx() + built.ocp->nu();
  // The roofline's figures (docs/benchmarks.md): per tick, each phase's milliseconds and,
  // for the linear algebra, its operations and their rate.
  const double n = std::max<double>(1.0, static_cast<double>(ticks));
  state.counters["evaluate_ms"] = 1e3 * spent.evaluate_seconds / n;
  state.counters["condense_ms"] = 1e3 * spent.condense_seconds / n;
  state.counters["factorize_ms"] = 1e3 * spent.factorize_seconds / n;
  state.counters["solve_ms"] = 1e3 * spent.solve_seconds / n;
  state.counters["la_Mflop"] = 1e-6 * flops.total() / n;
  auto rate = [](double f, double s) { return s > 0.0 ? 1e-9 * f / s : 0.0; };
  state.counters["condense_GFlops"] = rate(flops.condense, spent.condense_seconds);
  state.counters["factorize_GFlops"] = rate(flops.factorize, spent.factorize_seconds);
  state.counters["solve_GFlops"] = rate(flops.solve, spent.solve_seconds);
}

/// The rate Eigen's dense kernels reach on this machine: a product of n x n matrices (at
/// 256 close to the machine's peak for them, at the node sizes what small blocks get) and
/// a Cholesky factorisation in place.
void BM_DenseProduct(benchmark::State& state) {
  const auto n = static_cast<Eigen::Index>(state.range(0));
  const MatX a = MatX::Random(n, n), b = MatX::Random(n, n);
  MatX c = MatX::Zero(n, n);
  for (auto _ : state) {
    c.noalias() += a * b;
    benchmark::DoNotOptimize(c.data());
  }
  state.counters["GFlops"] =
      benchmark::Counter(2.0 * n * n * n * 1e-9, benchmark::Counter::kIsIterationInvariantRate);
}

void BM_DenseCholesky(benchmark::State& state) {
  const auto n = static_cast<Eigen::Index>(state.range(0));
  const MatX r = MatX::Random(n, n);
  const MatX spd = r * r.transpose() + static_cast<double>(n) * MatX::Identity(n, n);
  MatX f = spd;
  for (auto _ : state) {
    f = spd;
    Eigen::LLT<Eigen::Ref<MatX>> llt(f);
    benchmark::DoNotOptimize(f.data());
  }
  state.counters["GFlops"] =
      benchmark::Counter(n * n * n / 3.0 * 1e-9, benchmark::Counter::kIsIterationInvariantRate);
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

BENCHMARK(BM_DenseProduct)->Arg(24)->Arg(36)->Arg(48)->Arg(60)->Arg(256);
BENCHMARK(BM_DenseCholesky)->Arg(36)->Arg(48)->Arg(60);

BENCHMARK_MAIN();
