// The per-tick hot path allocates nothing after warm-up: the step with its derivatives
// (whole body and subsystem), the OCP's evaluation, the sqp backend's real-time step and
// its re-solve, and a consensus iteration but for its report. malloc is interposed
// (glibc) to count every allocation, including Eigen's.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <dwmpc/algorithms/euler_step.hpp>
#include <dwmpc/config/problem_config.hpp>
#include <dwmpc/subsystems/distributed_problem.hpp>
#include <functional>
#include <sqp_solver.hpp>

#include "test_helpers.hpp"

extern "C" void* __libc_malloc(std::size_t);
extern "C" void* __libc_calloc(std::size_t, std::size_t);
extern "C" void* __libc_realloc(void*, std::size_t);

namespace {
std::atomic<long> g_allocations{0};
}

extern "C" void* malloc(std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(n);
}
extern "C" void* calloc(std::size_t a, std::size_t b) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_calloc(a, b);
}
extern "C" void* realloc(void* p, std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_realloc(p, n);
}

using namespace dwmpc;

namespace {
long allocationsDuring(const std::function<void()>& f) {
  const long before = g_allocations.load();
  f();
  return g_allocations.load() - before;
}

BuiltProblem shippedProblem(const std::string& name) {
  return buildProblem(loadProblemConfig(std::string(DWMPC_CONFIG_DIR) + "/problems/" + name + ".toml"));
}
}  // namespace

TEST(NoAllocation, EulerStepAfterWarmUp) {
  const RobotModel model = loadUrdf(test::robotPath("quadruped_arm"));
  RobotData data(model);
  std::vector<int> feet;
  for (const char* f : {"FL_foot", "FR_foot", "RL_foot", "RR_foot"}) feet.push_back(model.frameId(f));
  std::vector<int> front;
  for (int j = 0; j < model.nj; ++j)
    if (model.bodies[j + 1].joint_name.rfind("F", 0) == 0) front.push_back(j);
  EulerStep whole(model, feet);
  EulerStep sub(model, feet, front, {0, 1});
  std::mt19937 rng(31);
  const VecX q = model.randomConfiguration(rng), v = test::randomVector(rng, model.nv);
  const VecX tau = test::randomVector(rng, model.nj), tau_front = test::randomVector(rng, 6);
  const VecX lambda = test::randomVector(rng, 12, 30.0), a_other = test::randomVector(rng, model.nv);
  ASSERT_TRUE(whole.compute(data, q, v, tau, lambda, VecX(), 0.01, true));  // warm-up
  ASSERT_TRUE(sub.compute(data, q, v, tau_front, lambda, a_other, 0.01, true));
  const VecX none;
  const long before = g_allocations.load();
  for (int i = 0; i < 10; ++i) {
    whole.compute(data, q, v, tau, lambda, none, 0.01, true);
    whole.compute(data, q, v, tau, lambda, none, 0.01, false);
    sub.compute(data, q, v, tau_front, lambda, a_other, 0.01, true);
  }
  EXPECT_EQ(g_allocations.load() - before, 0);
}

TEST(NoAllocation, CounterSeesAllocations) {
  // The interposed malloc must see Eigen's heap use, or the test above proves nothing.
  const long before = g_allocations.load();
  Eigen::VectorXd x = Eigen::VectorXd::Ones(1000);
  EXPECT_GT(g_allocations.load() - before, 0);
  EXPECT_EQ(x.sum(), 1000.0);
}

TEST(NoAllocation, SqpRealTimeStepAfterWarmUp) {
  // The centralised trot with the shipped splits' options: evaluation, step, re-solve.
  BuiltProblem built = shippedProblem("quadruped_trot");
  sqp::SqpSolver solver;
  solver.setOptions({{"mu_rti", 1e-2}, {"schur_factorization", std::string("block_tridiagonal")}});
  solver.setup(*built.ocp);
  OcpTrajectory w = built.initial_guess;
  OcpEvaluation evaluation;
  const std::vector<VecX> change = test::gradientChange(*built.ocp, 1.0);
  for (int i = 0; i < 5; ++i) {  // warm-up: every workspace reaches its size
    ASSERT_EQ(solver.rtiStep(w), SolverStatus::StepTaken);
    ASSERT_EQ(solver.resolveStep(w, change), SolverStatus::StepTaken);
    built.ocp->evaluate(w, evaluation);
  }
  EXPECT_EQ(allocationsDuring([&] { built.ocp->evaluate(w, evaluation); }), 0);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(allocationsDuring([&] { solver.rtiStep(w); }), 0) << "step " << i;
    EXPECT_EQ(allocationsDuring([&] { solver.resolveStep(w, change); }), 0) << "re-solve " << i;
  }
}

TEST(NoAllocation, ConsensusIterationAllocatesOnlyItsReport) {
  // The local steps, the exchange of sensitivities and the dual update allocate nothing;
  // the returned report holds a few vectors (per subsystem, per node), however long the
  // horizon: at most 8 allocations, where one per node and subsystem would be hundreds.
  for (const auto& [problem, split_name] : {std::pair{"quadruped_trot", "quadruped_front_back"},
                                            std::pair{"quadruped_arm_trot", "quadruped_arm_three"}}) {
    for (bool parallel : {false, true}) {
      const ProblemConfig config =
          loadProblemConfig(std::string(DWMPC_CONFIG_DIR) + "/problems/" + problem + ".toml");
      BuiltProblem built = buildProblem(config);
      SplitConfig split = loadSplitConfig(std::string(DWMPC_CONFIG_DIR) + "/splits/" + split_name + ".toml");
      resolveSplit(split, *built.model, config.contacts);
      split.consensus.parallel = parallel;
      SolverRegistry registry;
      DistributedProblem dist = makeDistributed(*built.ocp, split, registry);
      dist.engine->setTrajectory(built.initial_guess);
      for (int i = 0; i < 10; ++i) dist.engine->iterate();
      for (int i = 0; i < 3; ++i) {
        ConsensusReport report;
        const long count = allocationsDuring([&] { report = dist.engine->iterate(); });
        ASSERT_EQ(report.status, ConsensusStatus::IterationTaken) << split_name;
        EXPECT_LE(count, 8) << split_name << (parallel ? " on threads" : " one after another");
      }
    }
  }
}
