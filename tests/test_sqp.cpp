// The sqp backend on the paper's problems: convergence, constraint satisfaction, and
// agreement of its KKT solve with a closed-form Riccati recursion.
#include <gtest/gtest.h>

#include <algorithm>
#include <block_tridiagonal_cholesky.hpp>
#include <dwmpc/algorithms/kinematics.hpp>
#include <dwmpc/ocp/gait.hpp>
#include <dwmpc/subsystems/consensus_terms.hpp>
#include <sqp_solver.hpp>

#include "test_helpers.hpp"

using namespace dwmpc;

namespace {

/// The consensus term trotWithConsensus added.
ConsensusNodeTerm& consensusOf(OcpProblem& ocp) {
  return dynamic_cast<ConsensusNodeTerm&>(*ocp.nodeTerms().front());
}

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
  /// Trot at 0.3 m/s from standing, dt = 0.01 s; N = 50 is the acceptance problem.
  OcpProblem trot(int N = 50) const {
    MotionCommand cmd;
    cmd.base_velocity = Vec3(0.3, 0, 0);
    cmd.base_height = q_stand[2];
    return problem(N, 0.01, GaitSettings(), cmd);
  }
  /// The trot with the closed loop's consensus pull (rho on the base twist, zero targets).
  OcpProblem trotWithConsensus(double rho) const {
    OcpProblem ocp = trot();
    ocp.addNodeTerm(std::make_shared<ConsensusNodeTerm>());
    ConsensusTerms& terms = consensusOf(ocp).terms;
    terms.active = true;
    terms.rho = Vec6::Constant(rho);
    terms.base_twist_target.assign(ocp.horizon() + 1, Vec6::Zero());
    return ocp;
  }
  /// All feet in stance, base held at the standing height.
  OcpProblem stand(int N) const {
    GaitSettings gait;
    gait.duty_factor = 1.0;
    MotionCommand cmd;
    cmd.base_height = q_stand[2];
    return problem(N, 0.01, gait, cmd);
  }
  RobotModel model;
  std::vector<int> feet;
  VecX joints, q_stand;
};

}  // namespace

TEST(Sqp, StandConverges) {
  Quadruped r;
  OcpProblem ocp = r.stand(10);
  OcpTrajectory w = ocp.constantTrajectory(r.q_stand, VecX::Zero(r.model.nv));
  sqp::SqpSolver solver;
  solver.setOptions({{"print_level", 0L}});
  solver.setup(ocp);
  const SolverStatus status = solver.solve(w);
  EXPECT_EQ(status, SolverStatus::Converged) << toString(status);
  EXPECT_LE(solver.statistics().violation, 1e-6);
}

TEST(Sqp, DiagnosticsGoToTheSinkNotToStdout) {
  // print_level 2: a line per iteration and per line search; with a sink set (before or
  // after setup) every line reaches it and nothing the terminal.
  Quadruped r;
  OcpProblem ocp = r.stand(10);
  OcpTrajectory w = ocp.constantTrajectory(r.q_stand, VecX::Zero(r.model.nv));
  w.q[3][2] += 0.02;  // off the stand: the solve iterates
  sqp::SqpSolver solver;
  solver.setOptions({{"print_level", 2L}});
  std::vector<std::string> lines;
  solver.setDiagnosticSink([&](const std::string& line) { lines.push_back(line); });
  solver.setup(ocp);
  testing::internal::CaptureStdout();
  const SolverStatus status = solver.solve(w);
  const std::string printed = testing::internal::GetCapturedStdout();
  EXPECT_EQ(status, SolverStatus::Converged) << toString(status);
  EXPECT_EQ(printed, "");
  const long iteration_lines =
      std::count_if(lines.begin(), lines.end(), [](const std::string& l) { return l.rfind("sqp ", 0) == 0; });
  EXPECT_EQ(iteration_lines, solver.statistics().iterations + 1);      // and the final point
  EXPECT_GT(lines.size(), static_cast<std::size_t>(iteration_lines));  // the line searches' lines
  for (const auto& l : lines) EXPECT_EQ(l.find('\n'), std::string::npos) << l;
  // Without a sink: stdout, as before.
  solver.setDiagnosticSink({});
  OcpTrajectory w2 = ocp.constantTrajectory(r.q_stand, VecX::Zero(r.model.nv));
  testing::internal::CaptureStdout();
  solver.solve(w2);
  EXPECT_NE(testing::internal::GetCapturedStdout().find("sqp   0  cost"), std::string::npos);
}

TEST(Sqp, TrotConvergesWithinTheLimits) {
  // The acceptance problem: N = 50, dt = 0.01 s, trot at 0.3 m/s from standing.
  Quadruped r;
  OcpProblem ocp = r.trot();
  OcpTrajectory w = ocp.constantTrajectory(r.q_stand, VecX::Zero(r.model.nv));
  sqp::SqpSolver solver;
  solver.setup(ocp);
  const SolverStatus status = solver.solve(w);
  ASSERT_EQ(status, SolverStatus::Converged) << toString(status);
  EXPECT_LE(solver.statistics().violation, 1e-6);
  EXPECT_LE(solver.statistics().stationarity, 1e-4);
  EXPECT_LE(solver.statistics().iterations, 50);

  const double mu = ocp.limits().friction, tol = 1e-6;
  const VecX lo = r.model.lowerLimits(), hi = r.model.upperLimits(), effort = r.model.effortLimits();
  int stance_nodes = 0;
  for (int k = 0; k < ocp.horizon(); ++k) {
    for (int c = 0; c < 4; ++c) {
      const Vec3 f = w.lambda[k].segment<3>(3 * c);
      if (!ocp.references()[k].stance[c]) {
        EXPECT_LT(f.norm(), tol) << "swing foot carries force, node " << k;
        continue;
      }
      ++stance_nodes;
      EXPECT_GE(f.z(), -tol);
      EXPECT_LE(std::abs(f.x()), mu * f.z() + tol) << "node " << k << " foot " << c;
      EXPECT_LE(std::abs(f.y()), mu * f.z() + tol) << "node " << k << " foot " << c;
    }
    for (int j = 0; j < r.model.nj; ++j) EXPECT_LE(std::abs(w.tau[k][j]), effort[j] + tol);
  }
  for (int k = 1; k <= ocp.horizon(); ++k)
    for (int j = 0; j < r.model.nj; ++j) {
      EXPECT_GE(w.q[k][7 + j], lo[j] - tol);
      EXPECT_LE(w.q[k][7 + j], hi[j] + tol);
    }
  EXPECT_GT(stance_nodes, 100);
  // Stance feet stay put at every node after the first, the last one included (without
  // its rows the plan ended with stance legs jerked by their last forces).
  RobotData data(r.model);
  for (int k = 1; k <= ocp.horizon(); ++k) {
    forwardKinematics(r.model, data, w.q[k], w.v[k]);
    for (int c = 0; c < 4; ++c) {
      if (!ocp.references()[k].stance[c]) continue;
      const Vec3 v = frameLinearVelocity(r.model, data, r.feet[c]);
      EXPECT_LE(v.cwiseAbs().maxCoeff(), ocp.limits().slip_tolerance + tol) << "node " << k << " foot " << c;
      EXPECT_NEAR(framePlacement(r.model, data, r.feet[c]).p.z(), ocp.references()[k].foot_positions[c].z(),
                  tol)
          << "node " << k << " foot " << c;
    }
  }
  // The feet carry the robot's weight on average.
  double fz = 0;
  for (int k = 0; k < ocp.horizon(); ++k)
    for (int c = 0; c < 4; ++c) fz += w.lambda[k][3 * c + 2] / ocp.horizon();
  EXPECT_NEAR(fz, 9.81 * r.model.totalMass(), 0.15 * 9.81 * r.model.totalMass());
}

TEST(Sqp, KktSolveMatchesClosedFormRiccati) {
  // A vertical slider (mass m, gravity) is linear: x+ = A x + B u + c with
  // A = [1 dt; 0 1], B = [dt^2/m; dt/m], c = -g [dt^2; dt]. Quadratic cost, no
  // inequalities: one step of the solver from any guess is the exact optimum, which the
  // Riccati recursion with affine terms gives in closed form.
  const double m = 1.7, dt = 0.02, g = 9.81, Wq = 10.0, Wv = 1.0, Wt = 1e-2, ref = 0.5;
  const RobotModel model = loadUrdfString(
      "<robot name=\"slider\"><link name=\"world\"/><joint name=\"z\" type=\"prismatic\"><parent "
      "link=\"world\"/>"
      "<child link=\"cart\"/><axis xyz=\"0 0 1\"/><limit lower=\"0\" upper=\"0\" effort=\"0\" "
      "velocity=\"0\"/>"
      "</joint><link name=\"cart\"><inertial><mass value=\"1.7\"/><inertia ixx=\"0.01\" ixy=\"0\" ixz=\"0\" "
      "iyy=\"0.01\" iyz=\"0\" izz=\"0.01\"/></inertial></link></robot>",
      "slider.urdf");
  const int N = 30;
  OcpWeights W;
  W.joint_position = Wq;
  W.joint_velocity = Wv;
  W.torque = Wt;
  OcpProblem ocp(model, {}, {0}, {}, std::vector<double>(N, dt), W);
  std::vector<NodeReference> refs(N + 1);
  for (auto& rf : refs) rf.joint_positions = VecX::Constant(1, ref);
  ocp.setReferences(refs);
  VecX q0(1), v0(1);
  q0 << 0.1;
  v0 << -0.3;
  ocp.setInitialState(q0, v0);
  OcpTrajectory w = ocp.constantTrajectory(VecX::Constant(1, 2.0), VecX::Constant(1, 1.0));
  sqp::SqpSolver solver;
  solver.setOptions({{"regularization", 1e-14}, {"mu_rti", 1e-12}});
  solver.setup(ocp);
  ASSERT_EQ(solver.rtiStep(w), SolverStatus::StepTaken);

  // Riccati: V_k(x) = 1/2 x^T P x + p^T x.
  Eigen::Matrix2d A, Q;
  A << 1, dt, 0, 1;
  Q << Wq, 0, 0, Wv;
  Eigen::Vector2d B(dt * dt / m, dt / m), c(-g * dt * dt, -g * dt), xr(ref, 0.0);
  std::vector<Eigen::Matrix2d> P(N + 1);
  std::vector<Eigen::Vector2d> p(N + 1);
  std::vector<Eigen::RowVector2d> K(N);
  std::vector<double> kff(N);
  P[N] = Q;
  p[N] = -Q * xr;
  for (int k = N - 1; k >= 0; --k) {
    const double R = Wt + B.dot(P[k + 1] * B);
    K[k] = -(B.transpose() * P[k + 1] * A) / R;
    kff[k] = -(B.dot(P[k + 1] * c + p[k + 1])) / R;
    const Eigen::Matrix2d Acl = A + B * K[k];
    P[k] = Q + K[k].transpose() * Wt * K[k] + Acl.transpose() * P[k + 1] * Acl;
    p[k] =
        -Q * xr + K[k].transpose() * Wt * kff[k] + Acl.transpose() * (P[k + 1] * (B * kff[k] + c) + p[k + 1]);
  }
  Eigen::Vector2d x(q0[0], v0[0]);
  double worst = 0.0;
  for (int k = 0; k < N; ++k) {
    const double u = K[k] * x + kff[k];
    // torques relative to the weight they carry (m g), states absolute
    worst = std::max(
        {worst, std::abs(w.q[k][0] - x[0]), std::abs(w.v[k][0] - x[1]), std::abs(w.tau[k][0] - u) / (m * g)});
    x = A * x + B * u + c;
  }
  worst = std::max({worst, std::abs(w.q[N][0] - x[0]), std::abs(w.v[N][0] - x[1])});
  RecordProperty("worst_deviation", std::to_string(worst));
  std::printf("one KKT solve against Riccati: worst deviation %.3e\n", worst);
  EXPECT_LT(worst, 1e-8);
  EXPECT_GT(std::abs(w.q[N][0] - 2.0), 0.1);  // the step did move the guess
}

TEST(Sqp, RtiSolveToleranceKeepsTheFixedPoint) {
  // With the closed loop's consensus penalty (rho 1000 on the base twist) the KKT system
  // of a real-time step is ill-conditioned. Its solve stops at rti_solve_tolerance times
  // the KKT residual of the linearisation point: an inexact step, whose error shrinks with
  // that residual, so repeated steps settle where fully refined ones (rti_solve_tolerance
  // tiny: round-off) do.
  Quadruped r;
  OcpProblem ocp = r.trotWithConsensus(1000.0);
  ConsensusTerms& terms = consensusOf(ocp).terms;
  terms.base_twist_target[10][0] = 0.3;  // a target away from the guess: a real step
  const OcpTrajectory start = ocp.constantTrajectory(r.q_stand, VecX::Zero(r.model.nv));
  auto stepsWith = [&](double tolerance, int steps) {
    OcpTrajectory w = start;
    sqp::SqpSolver solver;
    solver.setOptions({{"mu_rti", 1e-2}});
    if (tolerance > 0.0) solver.setOptions({{"rti_solve_tolerance", tolerance}});
    solver.setup(ocp);
    for (int i = 0; i < steps; ++i) EXPECT_EQ(solver.rtiStep(w), SolverStatus::StepTaken);
    return w;
  };
  auto largestDifference = [&](const OcpTrajectory& a, const OcpTrajectory& b) {
    double d = 0.0;
    for (int k = 0; k <= ocp.horizon(); ++k) d = std::max(d, (a.v[k] - b.v[k]).cwiseAbs().maxCoeff());
    return d;
  };
  const double kDefault = 0.0, kRefined = 1e-300;
  const double step = largestDifference(stepsWith(kRefined, 1), start);
  const double first = largestDifference(stepsWith(kDefault, 1), stepsWith(kRefined, 1));
  const double settled = largestDifference(stepsWith(kDefault, 40), stepsWith(kRefined, 40));
  const double settling = largestDifference(stepsWith(kRefined, 40), stepsWith(kRefined, 60));
  std::printf(
      "cold RTI step %.3e; default against refined: %.3e after one step, %.3e after 40 "
      "(refined steps 40 to 60 move %.3e)\n",
      step, first, settled, settling);
  EXPECT_GT(step, 1e-2);
  EXPECT_LT(first, 1e-2 * step);  // a cold step: about 1e-3 of its size
  EXPECT_LT(settling, 1e-9);      // the refined iteration has settled ...
  EXPECT_LT(settled, 1e-8);       // ... and the default one with it
  sqp::SqpSolver solver;
  EXPECT_THROW(solver.setOptions({{"rti_solve_tolerance", 0.0}}), SolverError);
}

TEST(Sqp, ResolveStepIsTheStepOfTheNewTargetsFromTheSameLinearisation) {
  // An inner ADMM iteration: after a real-time step the consensus targets move, and
  // resolveStep re-solves the same linearisation with the gradient change they make (as
  // the engine hands it over). That must be the real-time step the new targets give from
  // the same point and warm start, without evaluating or factorising anything again.
  Quadruped r;
  OcpProblem ocp = r.trotWithConsensus(1000.0);
  const ConsensusNodeTerm& term = consensusOf(ocp);
  ConsensusTerms& terms = consensusOf(ocp).terms;
  TargetGradientChange linear;
  terms.rho_force = 0.1;
  terms.force_target.assign(ocp.horizon(), VecX::Zero(12));
  const std::vector<Vec6> old_twist = terms.base_twist_target;
  const std::vector<VecX> old_force = terms.force_target;
  std::vector<Vec6> new_twist = old_twist;
  std::vector<VecX> new_force = old_force;
  new_twist[10][0] = 0.3;
  new_twist[30][5] = -0.2;
  new_force[5][2] = 60.0;
  const OcpTrajectory start = ocp.constantTrajectory(r.q_stand, VecX::Zero(r.model.nv));
  auto refinedSolver = [&](sqp::SqpSolver& solver) {
    solver.setOptions({{"mu_rti", 1e-2}, {"rti_solve_tolerance", 1e-300}});  // round-off
    solver.setup(ocp);
  };
  auto largestDifference = [&](const OcpTrajectory& a, const OcpTrajectory& b) {
    double d = 0.0;
    for (int k = 0; k <= ocp.horizon(); ++k) {
      d = std::max({d, (a.q[k] - b.q[k]).cwiseAbs().maxCoeff(), (a.v[k] - b.v[k]).cwiseAbs().maxCoeff()});
      if (k < ocp.horizon())
        d = std::max({d, (a.tau[k] - b.tau[k]).cwiseAbs().maxCoeff(),
                      1e-2 * (a.lambda[k] - b.lambda[k]).cwiseAbs().maxCoeff()});
    }
    return d;
  };
  // The step of the new targets, taken directly.
  OcpTrajectory direct = start;
  {
    sqp::SqpSolver solver;
    refinedSolver(solver);
    terms.base_twist_target = new_twist;
    terms.force_target = new_force;
    ASSERT_EQ(solver.rtiStep(direct), SolverStatus::StepTaken);
  }
  // A step with the old targets, then the re-solve with the new ones.
  sqp::SqpSolver solver;
  refinedSolver(solver);
  terms.base_twist_target = old_twist;
  terms.force_target = old_force;
  OcpTrajectory w = start;
  linear.keep(term, ocp, w);
  ASSERT_EQ(solver.rtiStep(w), SolverStatus::StepTaken);
  const OcpTrajectory old_step = w;
  OcpTrajectory repeated = w;
  ASSERT_EQ(solver.resolveStep(repeated, linear.change(term, ocp)),
            SolverStatus::StepTaken);  // targets unchanged
  terms.base_twist_target = new_twist;
  terms.force_target = new_force;
  ASSERT_EQ(solver.resolveStep(w, linear.change(term, ocp)), SolverStatus::StepTaken);
  const double moved = largestDifference(w, old_step);
  const double off = largestDifference(w, direct);
  std::printf("re-solve with new targets: moved %.3e from the old step, %.3e from the direct one\n", moved,
              off);
  EXPECT_LT(largestDifference(repeated, old_step), 1e-12);  // the same step again
  EXPECT_GT(moved, 1e-3);                                   // the targets matter ...
  EXPECT_LT(off, 1e-9);                                     // ... as they do in a new step
  // A third update on the same linearisation (inner_iterations = 3): each re-solve adds
  // the change since the one before, so the step is again the direct one of its targets.
  std::vector<Vec6> third_twist = new_twist;
  third_twist[20][2] = -0.1;
  third_twist[45][4] = 0.15;
  OcpTrajectory direct_third = start;
  {
    sqp::SqpSolver solver3;
    refinedSolver(solver3);
    terms.base_twist_target = third_twist;
    ASSERT_EQ(solver3.rtiStep(direct_third), SolverStatus::StepTaken);
  }
  OcpTrajectory w3 = old_step;
  terms.base_twist_target = third_twist;
  ASSERT_EQ(solver.resolveStep(w3, linear.change(term, ocp)), SolverStatus::StepTaken);
  EXPECT_GT(largestDifference(w3, w), 1e-3);
  EXPECT_LT(largestDifference(w3, direct_third), 1e-9);
  terms.base_twist_target = new_twist;  // the direct step's targets again, for the cold case below
  // No step to reuse yet (or after a shift): a real-time step from the given point.
  sqp::SqpSolver fresh;
  refinedSolver(fresh);
  OcpTrajectory cold = start;
  ASSERT_EQ(fresh.resolveStep(cold, linear.change(term, ocp)), SolverStatus::StepTaken);
  EXPECT_LT(largestDifference(cold, direct), 1e-12);
}

TEST(Sqp, FailuresAreStatusesNotExceptions) {
  Quadruped r;
  OcpProblem ocp = r.stand(5);
  sqp::SqpSolver solver;
  OcpTrajectory w = ocp.constantTrajectory(r.q_stand, VecX::Zero(r.model.nv));
  EXPECT_EQ(solver.solve(w), SolverStatus::NotSetUp);
  solver.setup(ocp);
  OcpTrajectory bad = w;
  bad.v[2][7] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(solver.solve(bad), SolverStatus::NumericalError);
  // A limit too small to converge in is reported as such, and the solver stays usable.
  solver.setOptions({{"max_iterations", 2L}});
  EXPECT_EQ(solver.solve(w), SolverStatus::MaxIterations);
  solver.setOptions({{"max_iterations", 100L}});
  solver.resetWarmStart();
  OcpTrajectory again = ocp.constantTrajectory(r.q_stand, VecX::Zero(r.model.nv));
  EXPECT_EQ(solver.solve(again), SolverStatus::Converged);
}

TEST(Sqp, BlockTridiagonalCholeskyMatchesDenseLlt) {
  // Random SPD block-tridiagonal matrix of the Schur complement's shape: block k+1 couples
  // to the last `coupling` columns of block k only; sizes vary as the node groups do.
  const std::vector<int> sizes = {9, 7, 6, 8, 6, 5};
  const int coupling = 5, n_blocks = static_cast<int>(sizes.size());
  std::srand(7);
  std::vector<int> offset(n_blocks + 1, 0);
  for (int k = 0; k < n_blocks; ++k) offset[k + 1] = offset[k] + sizes[k];
  const int n = offset.back();
  // Y = J J^T with J block lower bidiagonal, lower-triangular diagonal blocks (positive
  // pivots) and coupling blocks on the last columns only: SPD and of that shape.
  MatX J = MatX::Zero(n, n);
  for (int k = 0; k < n_blocks; ++k) {
    MatX diagonal_block = MatX::Random(sizes[k], sizes[k]).triangularView<Eigen::Lower>();
    diagonal_block.diagonal() = diagonal_block.diagonal().cwiseAbs().array() + 1.0;
    J.block(offset[k], offset[k], sizes[k], sizes[k]) = diagonal_block;
    if (k > 0)
      J.block(offset[k], offset[k] - coupling, sizes[k], coupling) = MatX::Random(sizes[k], coupling);
  }
  const MatX Y = J * J.transpose();
  std::vector<sqp::BlockTridiagonalCholesky::Mat> diagonal, below;
  for (int k = 0; k < n_blocks; ++k) {
    diagonal.push_back(Y.block(offset[k], offset[k], sizes[k], sizes[k]));
    if (k + 1 < n_blocks) {
      below.push_back(Y.block(offset[k + 1], offset[k + 1] - coupling, sizes[k + 1], coupling));
      // The shape assumption: nothing left of the coupling columns.
      ASSERT_EQ(Y.block(offset[k + 1], offset[k], sizes[k + 1], sizes[k] - coupling).norm(), 0.0);
    }
  }
  sqp::BlockTridiagonalCholesky factor;
  ASSERT_TRUE(factor.factorize(diagonal, below, coupling));
  const VecX b = VecX::Random(n);
  std::vector<sqp::BlockTridiagonalCholesky::Vec> x(n_blocks);
  for (int k = 0; k < n_blocks; ++k) x[k] = b.segment(offset[k], sizes[k]);
  factor.solveInPlace(x);
  const VecX reference = Y.llt().solve(b);
  for (int k = 0; k < n_blocks; ++k)
    EXPECT_LT((x[k] - reference.segment(offset[k], sizes[k])).cwiseAbs().maxCoeff(), 1e-10) << "block " << k;
  // An indefinite pivot is reported, not factorised.
  diagonal[3](0, 0) = -100.0;
  EXPECT_FALSE(factor.factorize(diagonal, below, coupling));
}

namespace {
/// A full solve from standing with one Schur complement factorisation.
struct FactorizationRun {
  SolverStatus status;
  SolverStatistics stats;
  OcpTrajectory w;
};
FactorizationRun solveWith(const Quadruped& r, OcpProblem& ocp, const char* schur_factorization) {
  FactorizationRun run;
  run.w = ocp.constantTrajectory(r.q_stand, VecX::Zero(r.model.nv));
  sqp::SqpSolver solver;
  solver.setOptions({{"schur_factorization", std::string(schur_factorization)}});
  solver.setup(ocp);
  run.status = solver.solve(run.w);
  run.stats = solver.statistics();
  return run;
}
}  // namespace

TEST(Sqp, SchurFactorizationsGiveTheSameIterates) {
  // CHOLMOD and the dense block factorisation solve the same system: the same iterates to
  // round-off while the solve is far from its tolerances, and the same optimum. Near the
  // end the stationarity hovers at its tolerance (1e-4), where round-off can flip a
  // line-search or barrier decision: one iteration more or less is the same solve.
  Quadruped r;
  OcpProblem ocp = r.trot();
  const FactorizationRun a = solveWith(r, ocp, "cholmod"), b = solveWith(r, ocp, "block_tridiagonal");
  ASSERT_EQ(a.status, SolverStatus::Converged) << "cholmod";
  ASSERT_EQ(b.status, SolverStatus::Converged) << "block_tridiagonal";
  EXPECT_LE(std::abs(a.stats.iterations - b.stats.iterations), 1);
  int compared = 0;
  for (std::size_t i = 0; i < std::min(a.stats.cost_history.size(), b.stats.cost_history.size()); ++i) {
    if (a.stats.stationarity_history[i] < 1e-2) break;
    // Relative to the costs the step went between: a step's round-off scales with the step,
    // and the first steps fall by orders of magnitude. Code generation (FMA contraction, a
    // sanitizer build's -O1) and the BLAS kernels OpenBLAS picks for the CPU at run time move
    // it: 3.5e-9 of the costs in the first step under ASan on an AVX-512 machine. A wrong
    // factorisation is off by far more than 1e-8.
    const double scale =
        std::max(std::abs(a.stats.cost_history[i]), std::abs(a.stats.cost_history[i ? i - 1 : 0]));
    EXPECT_NEAR(a.stats.cost_history[i], b.stats.cost_history[i], 1e-8 * scale)
        << "iteration " << i << " (cost before it " << a.stats.cost_history[i ? i - 1 : 0] << ")";
    EXPECT_NEAR(a.stats.stationarity_history[i], b.stats.stationarity_history[i],
                1e-6 * a.stats.stationarity_history[i])
        << "iteration " << i;
    ++compared;
  }
  EXPECT_GE(compared, 10);
  EXPECT_NEAR(a.stats.cost, b.stats.cost, 1e-9 * std::abs(a.stats.cost));
  double worst = 0.0;
  for (int k = 0; k <= ocp.horizon(); ++k)
    worst = std::max(worst, (a.w.v[k] - b.w.v[k]).cwiseAbs().maxCoeff());
  EXPECT_LT(worst, 1e-6);
  sqp::SqpSolver solver;
  EXPECT_THROW(solver.setOptions({{"schur_factorization", std::string("dense")}}), SolverError);
  EXPECT_THROW(solver.setOptions({{"schur_factorization", 1L}}), SolverError);
}

TEST(Sqp, ShortTrotConvergesWithBothFactorizations) {
  // N = 20: the solve reaches a stationarity floor below its tolerance but above 10 mu;
  // the barrier must still tighten so that the complementarity reaches its tolerance.
  Quadruped r;
  OcpProblem ocp = r.trot(20);
  for (const char* name : {"cholmod", "block_tridiagonal"}) {
    const FactorizationRun run = solveWith(r, ocp, name);
    EXPECT_EQ(run.status, SolverStatus::Converged) << name;
    EXPECT_LE(run.stats.iterations, 40) << name;
    EXPECT_LE(run.stats.complementarity, 1e-6) << name;
  }
}

TEST(Sqp, StepProfileAccountsForTheRealTimeStep) {
  // The roofline's figures (bench_ocp): each phase of a real-time step measured, within the
  // step's own time, and its operations counted from the kernel sizes. A node of the trot
  // has at least its 36 dynamics rows, so the Schur factor's pivots alone are 36^3 / 3 per
  // node; the node factors are at least the 36 x 36 state block's.
  Quadruped r;
  OcpProblem ocp = r.trot();
  sqp::SqpSolver solver;
  solver.setOptions({{"schur_factorization", std::string("block_tridiagonal")}, {"mu_rti", 1e-2}});
  solver.setup(ocp);
  OcpTrajectory w = ocp.constantTrajectory(r.q_stand, VecX::Zero(r.model.nv));
  for (int i = 0; i < 5; ++i) ASSERT_EQ(solver.rtiStep(w), SolverStatus::StepTaken);
  const sqp::StepProfile& p = solver.profile();
  for (double s : {p.evaluate_seconds, p.condense_seconds, p.factorize_seconds, p.solve_seconds})
    EXPECT_GT(s, 0.0);
  EXPECT_LE(p.evaluate_seconds + p.condense_seconds + p.factorize_seconds + p.solve_seconds,
            solver.statistics().total_seconds);
  // One solve, then at most three refinement rounds, each after a residual.
  EXPECT_GE(p.backsolves, 1);
  EXPECT_LE(p.backsolves, 4);
  EXPECT_GE(p.residual_passes, p.backsolves - 1);
  EXPECT_LE(p.residual_passes, 3);
  const sqp::StepFlops f = solver.stepFlops();
  const double nodes = ocp.horizon();
  EXPECT_GE(f.factorize, nodes * 36.0 * 36.0 * 36.0 / 3.0);
  EXPECT_GE(f.condense, nodes * 36.0 * 36.0 * 36.0 / 3.0);
  EXPECT_GT(f.solve, 0.0);
  EXPECT_DOUBLE_EQ(f.total(), f.condense + f.factorize + f.solve);
  EXPECT_EQ(p.condensations, 1);
  EXPECT_EQ(p.factorizations, 1);
  // A re-solve of the kept step only back-solves: its profile has no condensation and no
  // factorisation, and neither do its counted operations.
  OcpEvaluation e;
  ocp.evaluate(w, e);
  std::vector<VecX> no_change;
  for (const auto& node : e.nodes) no_change.push_back(VecX::Zero(node.gradient.size()));
  ASSERT_EQ(solver.rtiStep(w), SolverStatus::StepTaken);
  ASSERT_EQ(solver.resolveStep(w, no_change), SolverStatus::StepTaken);
  EXPECT_EQ(solver.profile().condensations, 0);
  EXPECT_EQ(solver.profile().factorizations, 0);
  EXPECT_GE(solver.profile().backsolves, 1);
  EXPECT_EQ(solver.stepFlops().condense, 0.0);
  EXPECT_EQ(solver.stepFlops().factorize, 0.0);
  EXPECT_GT(solver.stepFlops().solve, 0.0);
}
