// One MPC tick of a shipped scenario as the closed loop makes it (ScenarioMpc::update, then
// the command at the tick's time), wall time: the subsystems' solves run on the engine's
// worker threads. It starts from the first plan at rest at the standing pose, and the
// measured state is that pose at rest at every tick while the gait moves on. The C++ side
// of the Python module's overhead: bench/python_tick_overhead.py runs the same ticks
// through dwmpc.Mpc.step and alternates the two.
//   build/bench/bench_mpc_tick --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <dwmpc/subsystems/scenario_mpc.hpp>
#include <string>

namespace {

using namespace dwmpc;

// Ticks per repetition, each repetition from a fresh MPC: the Python side runs the same.
constexpr int kTicks = 300;

void BM_MpcTick(benchmark::State& state, const char* scenario) {
  ScenarioMpc mpc(loadScenarioConfig(std::string(DWMPC_CONFIG_DIR) + "/" + scenario));
  mpc.start();
  const VecX q = mpc.nominalConfiguration();
  const VecX v = VecX::Zero(mpc.model().nv);
  int tick = 0;
  for (auto _ : state) {
    const double t = ++tick * mpc.period();
    mpc.update(t, q, v);
    benchmark::DoNotOptimize(mpc.commandAt(t).tau_ff.data());
  }
}

BENCHMARK_CAPTURE(BM_MpcTick, trot, "scenarios/quadruped_trot_push.toml")
    ->Iterations(kTicks)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_MpcTick, arm, "scenarios/quadruped_arm_spiral.toml")
    ->Iterations(kTicks)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
