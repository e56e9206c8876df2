// One ADMM iteration against one centralised SQP step, in one run (issue: consensus
// engine), on the shipped trot problems. Each side runs as in the closed loop: the
// centralised MPC is the consensus engine on the centralised split (one subsystem), so
// both are real-time iterations of the sqp backend through its plugin, with the same
// options and barrier (mu_rti), from states settled by 60 iterations. Every benchmark
// iteration is a tick: the measured state is off the plan, here the base's forward
// velocity by +-kMeasurementOffset in turns (the trot's rms velocity error is 0.03 m/s),
// and the trajectory and the solver's warm start move on together.
//   - BM_CentralRti:    one real-time iteration of the whole-body problem;
//   - BM_LocalRti:      one subsystem's real-time iteration with its consensus terms (the
//                       paper's metric is the slowest subsystem's), as the split files
//                       ship (exchanged sensitivities); BM_LocalRtiNoExchange without them;
//   - BM_LocalRtiInterleaved: BM_LocalRti's step with the other subsystems' steps run
//                       between two of its own, as in the engine (its caches then hold
//                       the others' data);
//   - BM_AdmmIteration: the whole ADMM iteration, wall time: local steps on the worker
//                       threads (or one after another), exchange, dual update.
//   - BM_AdmmSlowest:   the engine's own record of one ADMM iteration on the worker
//                       threads: the slowest subsystem's CPU time, with one update per
//                       linearisation or two (inner_iterations: the second re-solves the
//                       linearisation), as the closed loop reports it; and the same
//                       engine running the subsystems one after another on one thread
//                       (what running them side by side costs each of them).
// Each benchmark has a fixture of its own: a step changes its solver's warm start.
// Run with
//   build/bench/bench_consensus --benchmark_repetitions=15 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <chrono>
#include <dwmpc/config/problem_config.hpp>
#include <dwmpc/subsystems/distributed_problem.hpp>
#include <map>
#include <sqp_solver.hpp>

namespace {

using namespace dwmpc;

constexpr double kMeasurementOffset = 0.02;  // [m/s]

/// A problem and a settled consensus engine on a split, built once per benchmark.
struct Fixture {
  Fixture(const std::string& problem, const std::string& split_name, bool parallel, int inner_iterations,
          bool exchange, int nodes) {
    const std::string dir = DWMPC_CONFIG_DIR;
    ProblemConfig config = loadProblemConfig(dir + "/problems/" + problem + ".toml");
    if (nodes > 0) config.dt.assign(nodes, config.dt.front());  // a shorter horizon, same dt
    setup = makeDistributedSetup(config, dir + "/splits/" + split_name + ".toml", registry,
                                 [&](ConsensusSettings& c) {
                                   c.parallel = parallel;
                                   c.inner_iterations = inner_iterations;
                                   c.exchange_sensitivities = c.exchange_sensitivities && exchange;
                                 });
    // Start from the centralised optimum (a full solve), then settle the engine's real-time
    // iterations there.
    SplitConfig centralized = loadSplitConfig(dir + "/splits/centralized.toml");
    sqp::SqpSolver solver;
    solver.setOptions(centralized.subsystems.front().options);
    solver.setup(*setup.built.ocp);
    OcpTrajectory solution = setup.built.initial_guess;
    solver.solve(solution);
    setup.dist.engine->setTrajectory(solution);
    for (int i = 0; i < 60; ++i) setup.dist.engine->iterate();
    q0 = solution.q[0];
    v0 = solution.v[0];
  }
  /// The measured velocity of the next tick: the base's forward velocity off by
  /// +-kMeasurementOffset, the sign alternating.
  const VecX& nextMeasuredVelocity() {
    measured_v = v0;
    measured_v[0] += (ticks++ % 2 == 0 ? 1.0 : -1.0) * kMeasurementOffset;
    return measured_v;
  }
  SolverRegistry registry;
  DistributedSetup setup;
  DistributedProblem& dist = setup.dist;
  VecX q0, v0, measured_v;
  long ticks = 0;
};

Fixture& fixture(const std::string& key, const std::string& problem, const std::string& split,
                 bool parallel = true, int inner_iterations = 1, bool exchange = true, int nodes = 0) {
  static std::map<std::string, std::unique_ptr<Fixture>> cache;
  auto& f = cache[key];
  if (!f) f = std::make_unique<Fixture>(problem, split, parallel, inner_iterations, exchange, nodes);
  return *f;
}

/// One real-time iteration of subsystem i from the measured velocity v; false on failure.
bool localStep(Fixture& f, int i, OcpTrajectory& w, const VecX& v) {
  w.v[0] = v;
  f.dist.problems[i]->setInitialState(f.q0, v);
  return f.dist.solvers[i]->rtiStep(w) == SolverStatus::StepTaken;
}

/// The label's note of a horizon override.
std::string horizonNote(int nodes) { return nodes ? ", N = " + std::to_string(nodes) : ""; }

/// Real-time iterations of one subsystem of the fixture's engine, one per tick.
void localTicks(benchmark::State& state, Fixture& f, int subsystem) {
  OcpProblem& local = *f.dist.problems[subsystem];
  OcpTrajectory w = f.dist.engine->localTrajectory(subsystem);
  long failed = 0;
  for (auto _ : state) {
    failed += !localStep(f, subsystem, w, f.nextMeasuredVelocity());
    benchmark::DoNotOptimize(w.q.back().data());
  }
  state.counters["failed"] = static_cast<double>(failed);  // steps that returned a failure
  state.counters["nz"] = local.nx() + local.nu();
}

void BM_CentralRti(benchmark::State& state, const char* problem) {
  localTicks(state, fixture(std::string("central ") + problem, problem, "centralized"), 0);
}

void BM_LocalRti(benchmark::State& state, const char* problem, const char* split, int subsystem,
                 int nodes = 0) {
  Fixture& f = fixture("local " + std::to_string(subsystem) + problem + split + std::to_string(nodes),
                       problem, split, true, 1, true, nodes);
  localTicks(state, f, subsystem);
  state.SetLabel(f.setup.split.subsystems[subsystem].name + horizonNote(nodes));
}

/// BM_LocalRti's step of one subsystem with the other subsystems' steps run between two of
/// its own (untimed), as the engine runs them one after another: each step then finds its
/// data pushed out of the caches by the others'. The consensus targets stay fixed, as in
/// BM_LocalRti, so the difference between the two is what the interleaving costs.
void BM_LocalRtiInterleaved(benchmark::State& state, const char* problem, const char* split, int subsystem,
                            int nodes = 0) {
  Fixture& f = fixture("interleaved " + std::to_string(subsystem) + problem + split + std::to_string(nodes),
                       problem, split, true, 1, true, nodes);
  const int n = static_cast<int>(f.dist.solvers.size());
  std::vector<OcpTrajectory> w;
  for (int i = 0; i < n; ++i) w.push_back(f.dist.engine->localTrajectory(i));
  long failed = 0;
  for (auto _ : state) {
    const VecX& v = f.nextMeasuredVelocity();
    for (int i = 0; i < n; ++i) {
      const auto t0 = std::chrono::steady_clock::now();
      const bool ok = localStep(f, i, w[i], v);
      if (i == subsystem) {
        state.SetIterationTime(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
        failed += !ok;
      }
    }
  }
  state.counters["failed"] = static_cast<double>(failed);
  state.SetLabel(f.setup.split.subsystems[subsystem].name + ", the other subsystems' steps between" +
                 horizonNote(nodes));
}

/// BM_LocalRti without the exchanged sensitivities: what their parameter Jacobians cost.
void BM_LocalRtiNoExchange(benchmark::State& state, const char* problem, const char* split, int subsystem) {
  Fixture& f = fixture("local no exchange " + std::to_string(subsystem) + problem + split, problem, split,
                       true, 1, false);
  localTicks(state, f, subsystem);
  state.SetLabel(f.setup.split.subsystems[subsystem].name + ", sensitivities not exchanged");
}

void BM_AdmmIteration(benchmark::State& state, const char* problem, const char* split, bool parallel) {
  Fixture& f =
      fixture(std::string(parallel ? "threads " : "sequential ") + problem + split, problem, split, parallel);
  for (auto _ : state) {
    f.dist.engine->setInitialState(f.q0, f.nextMeasuredVelocity());
    benchmark::DoNotOptimize(f.dist.engine->iterate().history.front().residual);
  }
  state.SetLabel(parallel ? "worker threads, at most one per CPU" : "subsystems one after another");
}

void BM_AdmmSlowest(benchmark::State& state, const char* problem, const char* split, int inner_iterations,
                    bool parallel = true) {
  Fixture& f =
      fixture("slowest " + std::to_string(inner_iterations) + problem + split + (parallel ? "" : "seq"),
              problem, split, parallel, inner_iterations);
  for (auto _ : state) {
    f.dist.engine->setInitialState(f.q0, f.nextMeasuredVelocity());
    state.SetIterationTime(f.dist.engine->iterate().history.front().slowest_seconds);
  }
  state.SetLabel(std::to_string(inner_iterations) + (inner_iterations == 1 ? " update" : " updates") +
                 " per linearisation, slowest subsystem (CPU)" +
                 (parallel ? "" : ", subsystems one after another on one thread"));
}

}  // namespace

BENCHMARK_CAPTURE(BM_CentralRti, quadruped, "quadruped_trot")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_LocalRti, quadruped_front, "quadruped_trot", "quadruped_front_back", 0)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_LocalRtiNoExchange, quadruped_front, "quadruped_trot", "quadruped_front_back", 0)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_LocalRti, quadruped_hind, "quadruped_trot", "quadruped_front_back", 1)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_LocalRtiInterleaved, quadruped_front, "quadruped_trot", "quadruped_front_back", 0)
    ->Unit(benchmark::kMillisecond)
    ->UseManualTime();
// Half the horizon: the two legs' data together (2 x 3.2 MB) then stay in this machine's
// caches, and the interleaving costs (almost) nothing (docs/benchmarks.md).
BENCHMARK_CAPTURE(BM_LocalRti, quadruped_front_N25, "quadruped_trot", "quadruped_front_back", 0, 25)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_LocalRtiInterleaved, quadruped_front_N25, "quadruped_trot", "quadruped_front_back", 0,
                  25)
    ->Unit(benchmark::kMillisecond)
    ->UseManualTime();
BENCHMARK_CAPTURE(BM_AdmmIteration, quadruped_threads, "quadruped_trot", "quadruped_front_back", true)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_AdmmIteration, quadruped_sequential, "quadruped_trot", "quadruped_front_back", false)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_AdmmSlowest, quadruped_1update, "quadruped_trot", "quadruped_front_back", 1)
    ->Unit(benchmark::kMillisecond)
    ->UseManualTime();
BENCHMARK_CAPTURE(BM_AdmmSlowest, quadruped_2updates, "quadruped_trot", "quadruped_front_back", 2)
    ->Unit(benchmark::kMillisecond)
    ->UseManualTime();
BENCHMARK_CAPTURE(BM_AdmmSlowest, quadruped_1update_sequential, "quadruped_trot", "quadruped_front_back", 1,
                  false)
    ->Unit(benchmark::kMillisecond)
    ->UseManualTime();
BENCHMARK_CAPTURE(BM_AdmmSlowest, quadruped_2updates_sequential, "quadruped_trot", "quadruped_front_back", 2,
                  false)
    ->Unit(benchmark::kMillisecond)
    ->UseManualTime();
BENCHMARK_CAPTURE(BM_CentralRti, arm, "quadruped_arm_trot")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_LocalRti, arm_arm, "quadruped_arm_trot", "quadruped_arm_three", 0)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_LocalRti, arm_front, "quadruped_arm_trot", "quadruped_arm_three", 1)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_LocalRtiNoExchange, arm_front, "quadruped_arm_trot", "quadruped_arm_three", 1)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_LocalRti, arm_hind, "quadruped_arm_trot", "quadruped_arm_three", 2)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_AdmmSlowest, arm_1update, "quadruped_arm_trot", "quadruped_arm_three", 1)
    ->Unit(benchmark::kMillisecond)
    ->UseManualTime();
BENCHMARK_CAPTURE(BM_LocalRtiInterleaved, arm_front, "quadruped_arm_trot", "quadruped_arm_three", 1)
    ->Unit(benchmark::kMillisecond)
    ->UseManualTime();
BENCHMARK_CAPTURE(BM_AdmmSlowest, arm_1update_sequential, "quadruped_arm_trot", "quadruped_arm_three", 1,
                  false)
    ->Unit(benchmark::kMillisecond)
    ->UseManualTime();
BENCHMARK_CAPTURE(BM_AdmmIteration, arm_threads, "quadruped_arm_trot", "quadruped_arm_three", true)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_AdmmIteration, arm_sequential, "quadruped_arm_trot", "quadruped_arm_three", false)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

BENCHMARK_MAIN();
