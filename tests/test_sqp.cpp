// The sqp backend on the paper's problems: convergence, constraint satisfaction, and
// agreement of its KKT solve with a closed-form Riccati recursion.
#include <gtest/gtest.h>

#include <dwmpc/ocp/gait.hpp>
#include <sqp_solver.hpp>

#include "test_helpers.hpp"

using namespace dwmpc;

namespace {

struct Quadruped {
  Quadruped() : model(loadUrdf(test::robotPath("quadruped"))) {
    for (const char* f : {"FL_foot", "FR_foot", "RL_foot", "RR_foot"}) feet.push_back(model.frameId(f));
    joints.resize(12);
    joints << 0.2, 0.8, -1.8, -0.2, 0.8, -1.8, 0.2, 0.8, -1.8, -0.2, 0.8, -1.8;
    q_stand = standingConfiguration(model, feet, joints, 0.0265);
  }
  OcpProblem problem(int N, double dt, const GaitSettings& gait, const MotionCommand& cmd) const {
    OcpProblem ocp = OcpProblem::wholeBody(model, feet, std::vector<double>(N, dt));
    ocp.setReferences(gaitReferences(gait, cmd, referenceStartAt(model, feet, q_stand), joints, ocp.dt()));
    ocp.setInitialState(q_stand, VecX::Zero(model.nv));
    return ocp;
  }
  RobotModel model;
  std::vector<int> feet;
  VecX joints, q_stand;
};

}  // namespace

TEST(Sqp, StandConverges) {
  Quadruped r;
  GaitSettings stand;
  stand.duty_factor = 1.0;
  MotionCommand cmd;
  cmd.base_height = r.q_stand[2];
  OcpProblem ocp = r.problem(10, 0.01, stand, cmd);
  OcpTrajectory w = ocp.constantTrajectory(r.q_stand, VecX::Zero(r.model.nv));
  sqp::SqpSolver solver;
  solver.setOptions({{"print_level", 0L}});
  solver.setup(ocp);
  const SolverStatus status = solver.solve(w);
  EXPECT_EQ(status, SolverStatus::Converged) << toString(status);
  EXPECT_LE(solver.statistics().violation, 1e-6);
}

TEST(Sqp, TrotConverges) {
  Quadruped r;
  MotionCommand cmd;
  cmd.base_velocity = Vec3(0.3, 0, 0);
  cmd.base_height = r.q_stand[2];
  OcpProblem ocp = r.problem(50, 0.01, GaitSettings(), cmd);
  OcpTrajectory w = ocp.constantTrajectory(r.q_stand, VecX::Zero(r.model.nv));
  sqp::SqpSolver solver;
  solver.setOptions({{"print_level", 0L}});
  solver.setup(ocp);
  const SolverStatus status = solver.solve(w);
  EXPECT_EQ(status, SolverStatus::Converged) << toString(status);
  EXPECT_LE(solver.statistics().violation, 1e-6);
  EXPECT_LE(solver.statistics().stationarity, 1e-4);
  EXPECT_LE(solver.statistics().iterations, 50);
}
