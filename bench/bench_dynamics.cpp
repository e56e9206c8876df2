// Rigid-body dynamics timings: the semi-implicit Euler step's exact derivatives against
// central finite differences, whole body against one subsystem. Run with
//   build/bench/bench_dynamics --benchmark_repetitions=20 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <dwmpc/algorithms/euler_step.hpp>
#include <dwmpc/algorithms/rnea_derivatives.hpp>
#include <dwmpc/model/urdf_loader.hpp>

namespace {

using namespace dwmpc;

struct Fixture {
  explicit Fixture(const std::string& robot)
      : model(loadUrdf(std::string(DWMPC_CONFIG_DIR) + "/robots/" + robot + ".urdf")), data(model) {
    for (const char* f : {"FL_foot", "FR_foot", "RL_foot", "RR_foot"}) feet.push_back(model.frameId(f));
    std::mt19937 rng(7);
    std::normal_distribution<double> n(0.0, 1.0);
    q = model.randomConfiguration(rng);
    v = VecX::Zero(model.nv);
    for (int k = 0; k < model.nv; ++k) v[k] = n(rng);
    tau = VecX::Zero(model.nj);
    for (int k = 0; k < model.nj; ++k) tau[k] = 5.0 * n(rng);
    lambda = VecX::Constant(3 * feet.size(), 60.0);
  }
  RobotModel model;
  RobotData data;
  std::vector<int> feet;
  VecX q, v, tau, lambda;
};

void BM_StepDerivatives(benchmark::State& state, const char* robot) {
  Fixture fx(robot);
  EulerStep step(fx.model, fx.feet);
  for (auto _ : state) {
    step.compute(fx.data, fx.q, fx.v, fx.tau, fx.lambda, VecX(), 0.01, true);
    benchmark::DoNotOptimize(step.Fx().data());
  }
}

void BM_StepDerivativesFiniteDifferences(benchmark::State& state, const char* robot) {
  Fixture fx(robot);
  EulerStep step(fx.model, fx.feet);
  const int nv = fx.model.nv;
  const double h = 1e-6;
  MatX Fx(2 * nv, 2 * nv), Fu(2 * nv, step.nu());
  VecX e = VecX::Zero(nv);
  for (auto _ : state) {
    const VecX none;
    for (int i = 0; i < 2 * nv; ++i) {
      e.setZero();
      e[i % nv] = h;
      const VecX qp = i < nv ? fx.model.integrate(fx.q, e) : fx.q;
      const VecX qm = i < nv ? fx.model.integrate(fx.q, -e) : fx.q;
      const VecX vp = i < nv ? fx.v : VecX(fx.v + e);
      const VecX vm = i < nv ? fx.v : VecX(fx.v - e);
      step.compute(fx.data, qp, vp, fx.tau, fx.lambda, none, 0.01, false);
      const VecX q1 = step.qNext(), v1 = step.vNext();
      step.compute(fx.data, qm, vm, fx.tau, fx.lambda, none, 0.01, false);
      Fx.col(i) << fx.model.difference(step.qNext(), q1) / (2 * h), (v1 - step.vNext()) / (2 * h);
    }
    for (int i = 0; i < step.nu(); ++i) {
      VecX tp = fx.tau, tm = fx.tau, lp = fx.lambda, lm = fx.lambda;
      if (i < fx.tau.size()) {
        tp[i] += h;
        tm[i] -= h;
      } else {
        lp[i - fx.tau.size()] += h;
        lm[i - fx.tau.size()] -= h;
      }
      step.compute(fx.data, fx.q, fx.v, tp, lp, none, 0.01, false);
      const VecX q1 = step.qNext(), v1 = step.vNext();
      step.compute(fx.data, fx.q, fx.v, tm, lm, none, 0.01, false);
      Fu.col(i) << fx.model.difference(step.qNext(), q1) / (2 * h), (v1 - step.vNext()) / (2 * h);
    }
    benchmark::DoNotOptimize(Fx.data());
    benchmark::DoNotOptimize(Fu.data());
  }
}

/// One subsystem of the paper's split: the base plus the given limbs, own contacts only.
void BM_SubsystemStepDerivatives(benchmark::State& state, const char* robot, bool front) {
  Fixture fx(robot);
  const auto own = front ? fx.model.jointsWithPrefix({"FL_", "FR_"}) : fx.model.jointsWithPrefix({"arm_"});
  const std::vector<int> own_contacts = front ? std::vector<int>{0, 1} : std::vector<int>{};
  EulerStep step(fx.model, fx.feet, own, own_contacts);
  const VecX tau = VecX::Constant(static_cast<int>(own.size()), 2.0);
  const VecX a_other = VecX::Zero(fx.model.nv);
  for (auto _ : state) {
    step.compute(fx.data, fx.q, fx.v, tau, fx.lambda, a_other, 0.01, true);
    benchmark::DoNotOptimize(step.Fx().data());
  }
  state.counters["ndof"] = step.ndof();
}

void BM_RneaDerivatives(benchmark::State& state, const char* robot) {
  Fixture fx(robot);
  const VecX a = VecX::Zero(fx.model.nv);
  for (auto _ : state) {
    rneaDerivatives(fx.model, fx.data, fx.q, fx.v, a, fx.feet, fx.lambda);
    benchmark::DoNotOptimize(fx.data.dtau_dq.data());
  }
}

}  // namespace

BENCHMARK_CAPTURE(BM_StepDerivatives, quadruped, "quadruped")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_StepDerivativesFiniteDifferences, quadruped, "quadruped")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_SubsystemStepDerivatives, quadruped_front, "quadruped", true)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_RneaDerivatives, quadruped, "quadruped")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_StepDerivatives, quadruped_arm, "quadruped_arm")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_SubsystemStepDerivatives, quadruped_arm_front, "quadruped_arm", true)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_SubsystemStepDerivatives, quadruped_arm_arm, "quadruped_arm", false)
    ->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
