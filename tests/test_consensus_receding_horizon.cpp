// The consensus engine over a receding horizon: the shift moves every node forward, the
// distributed MPC on its own prediction stays bounded, and inner iterations lower the
// residual a tick leaves.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <dwmpc/subsystems/distributed_problem.hpp>
#include <dwmpc/subsystems/mpc_controller.hpp>
#include <dwmpc/subsystems/scenario_config.hpp>
#include <vector>

#include "consensus_test_case.hpp"
#include "test_helpers.hpp"

using namespace dwmpc;
using namespace dwmpc::consensus_test;

TEST(ConsensusEngine, RecedingHorizonShiftMovesEveryNodeForward) {
  Case s("problems/quadruped_stand.toml", "splits/quadruped_front_back.toml");
  SolverRegistry registry;
  DistributedProblem d = makeDistributed(*s.built.ocp, s.split, registry);
  OcpTrajectory w = s.built.initial_guess;
  for (std::size_t k = 0; k < w.q.size(); ++k) w.q[k][0] = 0.01 * k;
  d.engine->setTrajectory(w);
  d.engine->iterate();
  const OcpTrajectory before = d.engine->trajectory();
  const auto duals = d.engine->duals();
  d.engine->shift();
  const OcpTrajectory& after = d.engine->trajectory();
  const std::size_t N = before.q.size() - 1;
  for (std::size_t k = 0; k < N; ++k) {
    EXPECT_EQ(after.q[k], before.q[k + 1]);
    EXPECT_EQ(d.engine->duals()[0][k], duals[0][k + 1]);
  }
  // The node entering the plan carries the old last node's price, scaled.
  ASSERT_GT(duals[0][N].norm(), 0.0);
  EXPECT_EQ(d.engine->duals()[0][N], d.engine->settings().shifted_dual_scale * duals[0][N]);
  EXPECT_NE(d.engine->duals()[0][N], duals[0][N]);  // the shipped scale is not 1
  // A new measurement is node 0 of every trajectory: the others' joints there are
  // parameters of each local problem.
  VecX q_meas = after.q[0], v_meas = after.v[0];
  q_meas[7] += 0.05;
  v_meas[6] += 0.1;
  d.engine->setInitialState(q_meas, v_meas);
  EXPECT_EQ(d.engine->trajectory().q[0], q_meas);
  EXPECT_EQ(d.engine->localTrajectory(1).q[0], q_meas);  // hind sees the measured front joints
  EXPECT_EQ(d.engine->localTrajectory(1).v[0], v_meas);
  // The new last node follows from the dynamics over the last interval (not a copy that
  // the repeated last control would contradict).
  OcpEvaluation e;
  d.problems[0]->evaluate(d.engine->localTrajectory(0), e);
  EXPECT_LT(e.nodes[N - 1].defect.cwiseAbs().maxCoeff(), 1e-9);
}

namespace {

/// The shipped closed-loop scenario on a perfect plant: every tick measures the plan's own
/// prediction. Returns the residual of every tick and the base's forward speed at the end.
struct PerfectPlantRun {
  std::vector<double> residuals;
  double vx = 0.0;
};
PerfectPlantRun perfectPlant(int ticks, int inner_iterations = 0) {
  PerfectPlantRun run;
  const ScenarioConfig sc = loadScenarioConfig(configPath("scenarios/quadruped_trot_push.toml"));
  const ProblemConfig config = loadProblemConfig(sc.problem);
  BuiltProblem built = buildProblem(config);
  const RobotModel& model = *built.model;
  SplitConfig split = loadSplitConfig(sc.split);
  resolveSplit(split, model, config.contacts);
  sc.consensus.applyTo(split.consensus);
  if (inner_iterations > 0) split.consensus.inner_iterations = inner_iterations;
  SolverRegistry registry;
  DistributedProblem d = makeDistributed(*built.ocp, split, registry);
  const VecX q_nom = built.ocp->initialConfiguration();
  MpcController mpc(model, *d.engine, config.gait, built.command, q_nom.tail(model.nj),
                    referenceStartAt(model, built.contacts, q_nom), config.dt);
  OcpTrajectory first = built.initial_guess;
  sqp::SqpSolver central;
  central.setup(*built.ocp);
  EXPECT_EQ(central.solve(first), SolverStatus::Converged);
  mpc.start(q_nom, VecX::Zero(model.nv), first, sc.startup_iterations);
  const double period = 1.0 / sc.mpc_rate;
  const int nodes_per_tick = static_cast<int>(std::round(period / config.dt.front()));
  for (int i = 1; i <= ticks; ++i) {
    const VecX q = d.engine->trajectory().q[nodes_per_tick], v = d.engine->trajectory().v[nodes_per_tick];
    const MpcTick tick = mpc.update(i * period, q, v);
    EXPECT_NE(tick.status, ConsensusStatus::SubsystemFailed) << "tick " << i << ": " << tick.failure;
    if (tick.status == ConsensusStatus::SubsystemFailed) break;
    run.residuals.push_back(tick.residual);
    run.vx = v[0];
  }
  return run;
}

double median(std::vector<double> x) {
  std::nth_element(x.begin(), x.begin() + x.size() / 2, x.end());
  return x[x.size() / 2];
}

}  // namespace

TEST(ConsensusEngine, RecedingHorizonMpcOnItsOwnPredictionStaysBounded) {
  // One ADMM iteration per tick must neither fail nor run away (with a strong consensus
  // pull it did within 1 s), and the robot must speed up towards the command.
  const PerfectPlantRun run = perfectPlant(40);
  ASSERT_EQ(run.residuals.size(), 40u);
  EXPECT_LT(*std::max_element(run.residuals.begin(), run.residuals.end()), 2.0);
  EXPECT_GT(run.vx, 0.2);
}

TEST(ConsensusEngine, InnerIterationsLowerTheRecedingHorizonResidual) {
  // In the receding horizon each tick's linearisation is close to the last tick's plan,
  // so the updates that re-solve it with the new duals act like further ADMM iterations.
  const PerfectPlantRun one = perfectPlant(40, 1), two = perfectPlant(40, 2);
  ASSERT_EQ(one.residuals.size(), 40u);
  ASSERT_EQ(two.residuals.size(), 40u);
  const double r1 = median(one.residuals), r2 = median(two.residuals);
  std::printf("median residual over 40 ticks: %.3e with one update per tick, %.3e with two\n", r1, r2);
  EXPECT_LT(r2, 0.8 * r1);
  EXPECT_GT(two.vx, 0.2);
}
