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
#include <dwmpc/subsystems/mpc_controller.hpp>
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

TEST(NoAllocation, KeptStorageReusesItsLargestSize) {
  KeptMatrix m;
  KeptVector v;
  const Eigen::MatrixXd large = Eigen::MatrixXd::Ones(40, 30);
  m = large;
  v.setZero(200);
  const long count = allocationsDuring([&] {
    for (int rows = 1; rows <= 40; ++rows) {
      m.setZero(rows, 30 - rows % 7);
      m.noalias() = large.topRows(rows) * large.transpose().leftCols(30 - rows % 7);
      v.setConstant(5 * rows, 1.0);
    }
  });
  EXPECT_EQ(count, 0);
  EXPECT_EQ(m.rows(), 40);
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

namespace {
struct TickCounts {
  std::vector<long> allocations;  // per counted tick
  int contact_switches = 0;       // changes of node 0's stance over the counted ticks
  bool all_taken = true;          // every tick's iterations taken
};

/// Closed-loop ticks of a shipped MPC problem on its own plan (each tick measures the plan's
/// node-1 state): the gait's contact switches change every node's row counts.
TickCounts tickAllocations(const std::string& problem, const std::string& split_file, int warm_ticks,
                           int counted_ticks) {
  const SolverRegistry registry;
  DistributedSetup setup = makeDistributedSetup(
      loadProblemConfig(std::string(DWMPC_CONFIG_DIR) + "/problems/" + problem + ".toml"),
      std::string(DWMPC_CONFIG_DIR) + "/splits/" + split_file + ".toml", registry);
  const BuiltProblem& built = setup.built;
  const RobotModel& model = *built.model;
  const ConsensusEngine& engine = *setup.dist.engine;
  const VecX q0 = built.ocp->initialConfiguration();
  MpcController mpc(model, *setup.dist.engine, setup.config.gait, built.command, q0.tail(model.nj),
                    referenceStartAt(model, built.contacts, q0), setup.config.dt, 2);
  if (built.end_effector >= 0) mpc.setEndEffectorPath(built.end_effector_path, built.end_effector_origin);
  mpc.start(q0, VecX::Zero(model.nv), built.initial_guess, 5);
  TickCounts counts;
  const double period = setup.config.dt.front();
  std::vector<bool> stance = engine.subsystems().front().problem->references().front().stance;
  for (int i = 1; i <= warm_ticks + counted_ticks; ++i) {
    const VecX q = engine.trajectory().q[1], v = engine.trajectory().v[1];
    const long count = allocationsDuring([&] {
      const MpcTick& tick = mpc.update(i * period, q, v);
      mpc.commandAt(i * period);
      counts.all_taken = counts.all_taken && tick.status == ConsensusStatus::IterationTaken;
    });
    if (i <= warm_ticks) continue;
    counts.allocations.push_back(count);
    const std::vector<bool>& now = engine.subsystems().front().problem->references().front().stance;
    counts.contact_switches += now != stance;
    stance = now;
  }
  return counts;
}
}  // namespace

TEST(NoAllocation, MpcTickAcrossContactSwitches) {
  // Warm for two gait cycles (1.35 Hz: 74 ticks each), then count over two more: every
  // node has seen every phase of the gait, and storage is at its largest.
  for (const auto& [problem, split] : {std::pair{"quadruped_trot_mpc", "quadruped_front_back"},
                                       std::pair{"quadruped_trot_mpc", "centralized"},
                                       std::pair{"quadruped_arm_trot_mpc", "quadruped_arm_three"}}) {
    const TickCounts counts = tickAllocations(problem, split, 150, 150);
    ASSERT_TRUE(counts.all_taken) << problem << " / " << split;
    // The precondition: the counted ticks cross contact switches (a trot: 4 per cycle).
    EXPECT_GE(counts.contact_switches, 6) << problem << " / " << split;
    long worst = 0, total = 0;
    for (long c : counts.allocations) worst = std::max(worst, c), total += c;
    EXPECT_EQ(worst, 0) << problem << " / " << split << ": " << total << " allocations over "
                        << counts.allocations.size() << " ticks";
  }
}
