// The OCP's derivatives against finite differences, node by node, for the whole body and
// for a subsystem whose other limbs are parameters.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <dwmpc/algorithms/euler_step.hpp>
#include <dwmpc/algorithms/kinematics.hpp>
#include <dwmpc/ocp/end_effector_path.hpp>
#include <dwmpc/ocp/ocp_problem.hpp>
#include <dwmpc/solver/flat_nlp.hpp>
#include <dwmpc/subsystems/consensus_terms.hpp>

#include "test_helpers.hpp"

using namespace dwmpc;

namespace {

struct Scenario {
  Scenario() : model(loadUrdf(test::robotPath("quadruped_arm"))) {
    for (const char* f : {"FL_foot", "FR_foot", "RL_foot", "RR_foot"}) feet.push_back(model.frameId(f));
  }
  /// References with a mixed contact schedule and a trajectory near them, randomised.
  void prepare(OcpProblem& ocp, OcpTrajectory& w, std::mt19937& rng) const {
    const int N = ocp.horizon();
    std::vector<NodeReference> refs(N + 1);
    for (int k = 0; k <= N; ++k) {
      NodeReference& r = refs[k];
      r.base_position = Vec3(0.1 * k, 0.02, 0.35);
      r.base_orientation = Quat(Eigen::AngleAxisd(0.1, Vec3::UnitZ()));
      r.base_linear_velocity = Vec3(0.3, 0, 0);
      r.joint_positions = VecX::Constant(model.nj, 0.3);
      r.stance = {k % 2 == 0, true, k % 2 == 1, true};
      r.foot_positions.assign(4, Vec3(0.2, 0.1, 0.02));
    }
    ocp.setReferences(refs);
    VecX q0 = model.randomConfiguration(rng);
    ocp.setInitialState(model.randomConfiguration(rng), test::randomVector(rng, model.nv));
    w = ocp.constantTrajectory(q0, test::randomVector(rng, model.nv));
    for (int k = 0; k <= N; ++k) {
      w.q[k] = model.randomConfiguration(rng);
      w.v[k] = test::randomVector(rng, model.nv);
      if (k < N) {
        w.tau[k] = test::randomVector(rng, model.nj, 5.0);
        w.lambda[k] = test::randomVector(rng, 12, 40.0);
        w.a.push_back(test::randomVector(rng, model.nv));
      }
    }
  }
  /// The hind pair on three nodes, the subsystem of the consensus-term tests.
  OcpProblem hindPair() const {
    return OcpProblem(model, feet, model.jointsWithPrefix({"RL_", "RR_"}), {2, 3}, {0.01, 0.02, 0.02});
  }
  RobotModel model;
  std::vector<int> feet;
};

/// A consensus term added to the problem: the engine's way of adding it.
std::shared_ptr<ConsensusNodeTerm> addConsensusTerm(OcpProblem& ocp) {
  auto term = std::make_shared<ConsensusNodeTerm>();
  ocp.addNodeTerm(term);
  return term;
}

OcpEvaluation evaluated(OcpProblem& ocp, const OcpTrajectory& w) {
  OcpEvaluation e;
  ocp.evaluate(w, e);
  return e;
}

/// The hind pair at a seeded random state, and its evaluation before any node term is
/// added: the set-up of the node-term tests (rng goes on from there).
struct HindPairAt {
  explicit HindPairAt(unsigned seed) : problem(s.hindPair()), rng(seed) {
    s.prepare(problem, w, rng);
    plain = evaluated(problem, w);
  }
  Scenario s;
  OcpProblem problem;
  std::mt19937 rng;
  OcpTrajectory w;
  OcpEvaluation plain;
};

/// Finite differences of a node quantity over z_k via the problem's own retraction.
MatX nodeFiniteDifferences(OcpProblem& ocp, const OcpTrajectory& w, int node, int at,
                           const std::function<VecX(const OcpEvaluation&)>& pick) {
  const double h = 1e-5;  // smaller steps lose more to round-off at these random states
  std::vector<VecX> dz(ocp.horizon() + 1);
  for (int k = 0; k <= ocp.horizon(); ++k) dz[k] = VecX::Zero(ocp.nz(k));
  OcpEvaluation ep, em;
  MatX J;
  for (int i = 0; i < ocp.nz(at); ++i) {
    dz[at].setZero();
    dz[at][i] = 1.0;
    OcpTrajectory wp = w, wm = w;
    ocp.retract(wp, dz, h);
    ocp.retract(wm, dz, -h);
    ocp.evaluate(wp, ep);
    const VecX fp = pick(ep);
    ocp.evaluate(wm, em);
    const VecX fm = pick(em);
    if (i == 0) J.resize(fp.size(), ocp.nz(at));
    J.col(i) = (fp - fm) / (2 * h);
  }
  (void)node;
  return J;
}

void checkDerivatives(OcpProblem& ocp, OcpTrajectory& w) {
  OcpEvaluation e;
  ocp.evaluate(w, e);
  ASSERT_TRUE(e.ok());
  for (int k : {0, 1, ocp.horizon()}) {
    const NodeEvaluation n = e.nodes[k];
    const MatX g = nodeFiniteDifferences(
        ocp, w, k, k, [&](const OcpEvaluation& x) { return VecX::Constant(1, x.nodes[k].cost); });
    EXPECT_LT(test::relativeError(n.gradient.transpose(), g), 1e-6) << "cost gradient, node " << k;
    if (n.c.size() > 0) {
      const MatX cz =
          nodeFiniteDifferences(ocp, w, k, k, [&](const OcpEvaluation& x) { return x.nodes[k].c; });
      EXPECT_LT(test::relativeError(n.c_z, cz), 1e-6) << "constraint Jacobian, node " << k;
    }
    if (k < ocp.horizon()) {
      const MatX dz =
          nodeFiniteDifferences(ocp, w, k, k, [&](const OcpEvaluation& x) { return x.nodes[k].defect; });
      EXPECT_LT(test::relativeError(n.defect_z, dz), 1e-6) << "defect / z_k, node " << k;
      const MatX dn =
          nodeFiniteDifferences(ocp, w, k, k + 1, [&](const OcpEvaluation& x) { return x.nodes[k].defect; });
      EXPECT_LT(test::relativeError(n.defect_next, dn.leftCols(ocp.nx())), 1e-6)
          << "defect / x_{k+1}, node " << k;
    }
    // The Gauss-Newton Hessian is symmetric positive semi-definite.
    EXPECT_LT((n.hessian - n.hessian.transpose()).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_GT(Eigen::SelfAdjointEigenSolver<MatX>(n.hessian).eigenvalues().minCoeff(), -1e-8);
  }
  const MatX d0 =
      nodeFiniteDifferences(ocp, w, 0, 0, [](const OcpEvaluation& x) { return x.initial_defect; });
  EXPECT_LT(test::relativeError(e.initial_defect_z, d0.leftCols(ocp.nx())), 1e-6);
}

}  // namespace

TEST(OcpProblem, WholeBodyDerivativesMatchFiniteDifferences) {
  Scenario s;
  OcpProblem ocp = OcpProblem::wholeBody(s.model, s.feet, std::vector<double>(4, 0.01));
  std::mt19937 rng(41);
  OcpTrajectory w;
  s.prepare(ocp, w, rng);
  checkDerivatives(ocp, w);
}

TEST(OcpProblem, SubsystemDerivativesMatchFiniteDifferences) {
  Scenario s;
  OcpProblem front(s.model, s.feet, s.model.jointsWithPrefix({"FL_", "FR_"}), {0, 1}, {0.01, 0.03, 0.03});
  EXPECT_EQ(front.nx(), 24);
  EXPECT_EQ(front.nu(), 12);
  std::mt19937 rng(42);
  OcpTrajectory w;
  s.prepare(front, w, rng);
  checkDerivatives(front, w);
  OcpProblem arm(s.model, s.feet, s.model.jointsWithPrefix({"arm_"}), {}, {0.01, 0.01});
  EXPECT_EQ(arm.nu(), 6);
  s.prepare(arm, w, rng);
  checkDerivatives(arm, w);
}

/// A term from outside the OCP: a pull of the base's vertical velocity towards 0.1 m/s and
/// a bound on the first own joint's torque, declared at every node with controls; with
/// `rows_added` != 1 it adds a different number of rows than it declares.
class VerticalVelocityTerm : public NodeTerm {
 public:
  explicit VerticalVelocityTerm(int rows_added = 1) : rows_added_(rows_added) {}
  std::string name() const override { return "vertical velocity"; }
  void addCosts(const OcpProblem& p, int k, const OcpTrajectory& w, NodeEvaluation& e) override {
    addScalarResidual(e, w.v[k][2] - 0.1, kWeight, p.ndof() + 2);
  }
  int rowCount(const OcpProblem& p, int k) const override { return k < p.horizon() ? 1 : 0; }
  void addRows(const OcpProblem& p, int k, const OcpTrajectory& w, NodeEvaluation& e,
               ConstraintRows& rows) override {
    (void)e;
    if (k == p.horizon()) return;
    for (int r = 0; r < rows_added_; ++r) rows.add(w.tau[k][p.ownJoints()[0]], -5.0, 5.0)[2 * p.ndof()] = 1.0;
  }
  static constexpr double kWeight = 40.0;

 private:
  int rows_added_;
};

TEST(OcpProblem, NodeTermsAddTheirCostsAndRows) {
  HindPairAt at(44);
  OcpProblem& hind = at.problem;
  OcpTrajectory& w = at.w;
  const OcpEvaluation& plain = at.plain;
  hind.addNodeTerm(std::make_shared<VerticalVelocityTerm>());
  ASSERT_EQ(hind.nodeTerms().size(), 1u);
  checkDerivatives(hind, w);
  const OcpEvaluation with = evaluated(hind, w);
  for (int k = 0; k <= hind.horizon(); ++k) {
    const double r = w.v[k][2] - 0.1;
    EXPECT_NEAR(with.nodes[k].cost - plain.nodes[k].cost, 0.5 * VerticalVelocityTerm::kWeight * r * r,
                1e-9 * (1.0 + plain.nodes[k].cost))
        << "node " << k;
    const int extra = k < hind.horizon() ? 1 : 0;
    ASSERT_EQ(with.nodes[k].c.size(), plain.nodes[k].c.size() + extra) << "node " << k;
    if (extra) {  // after the problem's own rows
      const int last = static_cast<int>(with.nodes[k].c.size()) - 1;
      EXPECT_EQ(with.nodes[k].c[last], w.tau[k][hind.ownJoints()[0]]);
      EXPECT_EQ(with.nodes[k].upper[last], 5.0);
    }
  }
  // A term that adds other rows than it declares is a programming error, named.
  hind.addNodeTerm(std::make_shared<VerticalVelocityTerm>(0));
  OcpEvaluation e;
  const std::string message = test::messageOf<std::logic_error>([&] { hind.evaluate(w, e); });
  EXPECT_NE(message.find("vertical velocity rows added (0)"), std::string::npos) << message;
  EXPECT_THROW(hind.addNodeTerm(nullptr), std::invalid_argument);
}

TEST(OcpProblem, ConsensusTermsMatchFiniteDifferences) {
  HindPairAt at(43);
  const Scenario& s = at.s;
  OcpProblem& hind = at.problem;
  std::mt19937& rng = at.rng;
  OcpTrajectory& w = at.w;
  const OcpEvaluation& plain = at.plain;
  ConsensusTerms& ct = addConsensusTerm(hind)->terms;
  ct.active = true;
  ct.rho << 300, 200, 100, 30, 20, 10;
  ct.sigma = 7.0;
  for (int k = 0; k <= hind.horizon(); ++k) {
    ct.base_twist_target.push_back(test::randomVector(rng, 6));
    ct.proximal_q.push_back(s.model.randomConfiguration(rng));
    ct.proximal_v.push_back(test::randomVector(rng, s.model.nv));
  }
  checkDerivatives(hind, w);
  // The terms add cost from node 1 on, none at node 0 (fixed by the measurement).
  OcpEvaluation with;
  hind.evaluate(w, with);
  EXPECT_DOUBLE_EQ(with.nodes[0].cost, plain.nodes[0].cost);
  EXPECT_GT(with.nodes[1].cost, plain.nodes[1].cost);
}

TEST(OcpProblem, SharedContactForcesMatchFiniteDifferences) {
  Scenario s;
  // The front pair with copies of the hind feet's forces, their consensus and shares.
  OcpProblem front(s.model, s.feet, s.model.jointsWithPrefix({"FL_", "FR_"}), {0, 1}, {0.01, 0.02, 0.02}, {},
                   {}, true, {2, 3});
  EXPECT_EQ(front.nu(), 6 + 3 * 4);
  EXPECT_EQ(front.forceContacts(), (std::vector<int>{0, 1, 2, 3}));
  std::mt19937 rng(45);
  OcpTrajectory w;
  s.prepare(front, w, rng);
  checkDerivatives(front, w);
  ConsensusTerms& ct = addConsensusTerm(front)->terms;
  ct.active = true;
  ct.rho.setConstant(50.0);
  ct.rho_force = 0.3;
  front.setCostShares({0.5, {0.5, 0.5, 0.25, 0.25}});
  for (int k = 0; k <= front.horizon(); ++k) {
    ct.base_twist_target.push_back(test::randomVector(rng, 6));
    if (k < front.horizon()) ct.force_target.push_back(test::randomVector(rng, 12, 40.0));
  }
  checkDerivatives(front, w);
  // A copy gets the friction pyramid when its foot stands and zero rows when it swings,
  // nothing of the foot's kinematics: node 0 has stance {true, true, false, true}.
  OcpEvaluation with_copies;
  front.evaluate(w, with_copies);
  OcpProblem alone(s.model, s.feet, s.model.jointsWithPrefix({"FL_", "FR_"}), {0, 1}, {0.01, 0.02, 0.02});
  OcpTrajectory w2;
  std::mt19937 rng2(45);
  s.prepare(alone, w2, rng2);
  OcpEvaluation without;
  alone.evaluate(w2, without);
  EXPECT_EQ(with_copies.nodes[0].c.size() - without.nodes[0].c.size(), 3 + 5);
  // Moving a copy moves the base: the copied forces act on it.
  std::vector<VecX> dz;
  for (int k = 0; k <= front.horizon(); ++k) dz.push_back(VecX::Zero(front.nz(k)));
  dz[0][2 * front.ndof() + 6 + 3 * 2 + 2] = 1.0;  // RL_foot's fz copy at node 0
  OcpTrajectory pushed = w;
  front.retract(pushed, dz, 10.0);
  EXPECT_DOUBLE_EQ(pushed.lambda[0][3 * 2 + 2], w.lambda[0][3 * 2 + 2] + 10.0);
  OcpEvaluation after;
  front.evaluate(pushed, after);
  EXPECT_GT(
      (after.nodes[0].defect.segment(front.ndof(), 6) - with_copies.nodes[0].defect.segment(front.ndof(), 6))
          .norm(),
      1e-3);
  // Copies act through the base: a subsystem without it cannot hold any.
  EXPECT_THROW(
      OcpProblem(s.model, s.feet, s.model.jointsWithPrefix({"arm_"}), {}, {0.01}, {}, {}, false, {0}),
      std::invalid_argument);
  EXPECT_THROW(OcpProblem(s.model, s.feet, s.model.jointsWithPrefix({"FL_"}), {0}, {0.01}, {}, {}, true, {0}),
               std::invalid_argument);
}

TEST(OcpProblem, ConsensusTargetGradientIsWhatTheTargetsChangeInTheGradient) {
  // The engine hands a backend that re-solves one linearisation with new consensus
  // targets the change of ConsensusNodeTerm::targetGradient: that must be the change of
  // the evaluated gradient, and the Hessian must not change at all.
  Scenario s;
  OcpProblem front(s.model, s.feet, s.model.jointsWithPrefix({"FL_", "FR_"}), {0, 1}, {0.01, 0.02, 0.02}, {},
                   {}, true, {2, 3});
  std::mt19937 rng(47);
  OcpTrajectory w;
  s.prepare(front, w, rng);
  const std::shared_ptr<ConsensusNodeTerm> term = addConsensusTerm(front);
  ConsensusTerms& ct = term->terms;
  ct.active = true;
  ct.rho << 300, 200, 100, 30, 20, 10;
  ct.rho_force = 0.3;
  ct.sigma = 7.0;  // its anchor does not move, so it is not a target term
  for (int k = 0; k <= front.horizon(); ++k) {
    ct.base_twist_target.push_back(test::randomVector(rng, 6));
    ct.proximal_q.push_back(s.model.randomConfiguration(rng));
    ct.proximal_v.push_back(test::randomVector(rng, s.model.nv));
    if (k < front.horizon()) ct.force_target.push_back(test::randomVector(rng, 12, 40.0));
  }
  OcpEvaluation before, after;
  front.evaluate(w, before);
  std::vector<VecX> g_before(front.horizon() + 1), g_after(front.horizon() + 1);
  for (int k = 0; k <= front.horizon(); ++k) term->targetGradient(front, k, w, g_before[k]);
  for (int k = 0; k <= front.horizon(); ++k) {
    ct.base_twist_target[k] = test::randomVector(rng, 6);
    if (k < front.horizon()) ct.force_target[k] = test::randomVector(rng, 12, 40.0);
  }
  front.evaluate(w, after);
  for (int k = 0; k <= front.horizon(); ++k) {
    term->targetGradient(front, k, w, g_after[k]);
    const VecX evaluated = after.nodes[k].gradient - before.nodes[k].gradient;
    const VecX predicted = g_after[k] - g_before[k];
    EXPECT_LT((evaluated - predicted).cwiseAbs().maxCoeff(), 1e-9 * (1.0 + evaluated.cwiseAbs().maxCoeff()))
        << "node " << k;
    if (k > 0) {
      EXPECT_GT(evaluated.norm(), 1.0) << "node " << k;  // the targets did move it
    }
    EXPECT_EQ(after.nodes[k].hessian, before.nodes[k].hessian) << "node " << k;
  }
}

TEST(OcpProblem, SubsystemWithTheBaseAsParameterMatchesFiniteDifferences) {
  Scenario s;
  OcpProblem arm(s.model, s.feet, s.model.jointsWithPrefix({"arm_"}), {}, {0.01, 0.02}, {}, {}, false);
  EXPECT_FALSE(arm.ownsBase());
  EXPECT_EQ(arm.nx(), 12);
  EXPECT_EQ(arm.nu(), 6);
  std::mt19937 rng(44);
  OcpTrajectory w;
  s.prepare(arm, w, rng);
  checkDerivatives(arm, w);
  // The base moves as the trajectory's accelerations say: retracting the arm's variables
  // leaves it alone.
  std::vector<VecX> dz;
  for (int k = 0; k <= arm.horizon(); ++k) dz.push_back(VecX::Ones(arm.nz(k)));
  OcpTrajectory moved = w;
  arm.retract(moved, dz, 0.1);
  EXPECT_EQ(moved.q[1].head<7>(), w.q[1].head<7>());
  EXPECT_NE(moved.q[1].tail(6), w.q[1].tail(6));
}

// The parameters' Jacobians of the dynamics defects (what the consensus engine prices the
// others' motion with), against finite differences of the defect over the parameters as
// the trajectory holds them: a leg pair with the base, and the arm on a prescribed base.
TEST(OcpProblem, ParameterJacobiansMatchFiniteDifferences) {
  Scenario s;
  OcpProblem hind = s.hindPair();
  OcpProblem arm(s.model, s.feet, s.model.jointsWithPrefix({"arm_"}), {}, {0.01, 0.02}, {}, {}, false);
  for (OcpProblem* p : {&hind, &arm}) {
    SCOPED_TRACE(p->ownsBase() ? "hind" : "arm");
    std::mt19937 rng(45);
    OcpTrajectory w;
    s.prepare(*p, w, rng);
    p->setParameterJacobians(true);
    OcpEvaluation e;
    p->evaluate(w, e);
    ASSERT_EQ(static_cast<int>(p->defectParameterJacobians().size()), p->horizon());
    const auto& params = p->parameterDofs();
    const int np = static_cast<int>(params.size());
    for (int k = 0; k < p->horizon(); ++k) {
      auto defect = [&](const VecX& dp) {
        OcpTrajectory x = w;
        VecX dq = VecX::Zero(s.model.nv);
        for (int c = 0; c < np; ++c) {
          dq[params[c]] = dp[c];
          x.v[k][params[c]] += dp[np + c];
          x.a[k][params[c]] += dp[2 * np + c];
        }
        x.q[k] = s.model.integrate(w.q[k], dq);
        OcpEvaluation ex;
        p->evaluate(x, ex);
        return VecX(ex.nodes[k].defect);
      };
      const MatX fd = test::centralDifferences(defect, VecX::Zero(3 * np), 1e-5);
      EXPECT_LT(test::relativeError(p->defectParameterJacobians()[k], fd), 1e-6) << "node " << k;
    }
  }
}

// The factored prices (what the consensus engine uses): a subsystem's defect adjoint times
// the parameters' owners' coupling blocks gives its parameter Jacobians' prices exactly
// when every subsystem is evaluated at one whole-body point: a leg pair priced by the other
// pair and the arm, and the arm on a prescribed base priced by the base's owner too; the
// forces of the feet a subsystem does not optimise, against finite differences.
TEST(OcpProblem, CouplingFactorsGiveTheParameterJacobiansPrices) {
  Scenario s;
  const std::vector<double> dt{0.01, 0.02};
  OcpProblem front(s.model, s.feet, s.model.jointsWithPrefix({"FL_", "FR_"}), {0, 1}, dt);
  OcpProblem hind(s.model, s.feet, s.model.jointsWithPrefix({"RL_", "RR_"}), {2, 3}, dt);
  OcpProblem arm(s.model, s.feet, s.model.jointsWithPrefix({"arm_"}), {}, dt);
  OcpProblem carried(s.model, s.feet, s.model.jointsWithPrefix({"arm_"}), {}, dt, {}, {}, false);
  struct Case {
    OcpProblem* priced;
    std::vector<OcpProblem*> owners;  // of every parameter, in this order of preference
  };
  for (const Case& c : {Case{&hind, {&front, &arm}}, Case{&carried, {&front, &hind}}}) {
    SCOPED_TRACE(c.priced->ownsBase() ? "hind" : "arm on a prescribed base");
    OcpTrajectory w;
    for (OcpProblem* p : c.owners) {
      std::mt19937 rng(47);
      s.prepare(*p, w, rng);
    }
    std::mt19937 rng(47);
    s.prepare(*c.priced, w, rng);
    // One whole-body point: the parameters' accelerations are the whole body's.
    EulerStep whole(s.model, s.feet);
    RobotData data(s.model);
    for (int k = 0; k < c.priced->horizon(); ++k) {
      ASSERT_TRUE(whole.compute(data, w.q[k], w.v[k], w.tau[k], w.lambda[k], VecX(), dt[k], false));
      w.a[k] = whole.acceleration();
    }
    const std::vector<int> rows = c.priced->pricedRows();
    ASSERT_FALSE(rows.empty());
    c.priced->setParameterJacobians(true);
    c.priced->setCouplingRows({});
    evaluated(*c.priced, w);
    for (OcpProblem* p : c.owners) {
      p->setCouplingRows(rows);
      evaluated(*p, w);
    }
    const auto& params = c.priced->parameterDofs();
    const int np = static_cast<int>(params.size());
    for (int k = 0; k < c.priced->horizon(); ++k) {
      const VecX nu = test::randomVector(rng, c.priced->nx());
      const VecX exact = c.priced->defectParameterJacobians()[k].transpose() * nu;
      const VecX u = c.priced->defectAdjoints()[k] * nu;
      VecX factored = VecX::Zero(3 * np);
      for (int i = 0; i < np; ++i) {
        OcpProblem* owner = nullptr;
        for (OcpProblem* p : c.owners)
          if (!owner && std::find(p->dofs().begin(), p->dofs().end(), params[i]) != p->dofs().end())
            owner = p;
        ASSERT_NE(owner, nullptr);
        const int slot = static_cast<int>(std::find(owner->dofs().begin(), owner->dofs().end(), params[i]) -
                                          owner->dofs().begin());
        const MatX& b = owner->couplingBlocks()[k];
        for (int part = 0; part < 3; ++part)
          factored[part * np + i] = b.col(part * owner->ndof() + slot).dot(u);
      }
      EXPECT_LT(test::relativeError(factored, exact), 1e-10) << "node " << k;
      EXPECT_GT(exact.cwiseAbs().maxCoeff(), 1e-3);  // something to compare
      // The forces of the contacts it does not optimise push its rows too: their price
      // from the owner's force columns, against finite differences of the defect.
      const auto& own = c.priced->forceContacts();
      for (int contact = 0; contact < static_cast<int>(s.feet.size()); ++contact) {
        if (std::find(own.begin(), own.end(), contact) != own.end()) continue;
        OcpProblem* owner = nullptr;
        for (OcpProblem* p : c.owners) {
          const auto& fc = p->forceContacts();
          if (!owner && std::find(fc.begin(), fc.end(), contact) != fc.end()) owner = p;
        }
        ASSERT_NE(owner, nullptr);
        const auto& fc = owner->forceContacts();
        const int cc = static_cast<int>(std::find(fc.begin(), fc.end(), contact) - fc.begin());
        auto defect = [&](const VecX& dl) {
          OcpTrajectory x = w;
          x.lambda[k].segment<3>(3 * contact) += dl;
          OcpEvaluation ex;
          c.priced->evaluate(x, ex);
          return VecX(ex.nodes[k].defect);
        };
        const VecX by_differences = test::centralDifferences(defect, VecX::Zero(3), 1e-3).transpose() * nu;
        const VecX by_factors =
            owner->couplingBlocks()[k].middleCols(3 * owner->ndof() + 3 * cc, 3).transpose() * u;
        EXPECT_LT(test::relativeError(by_factors, by_differences), 1e-7)
            << "node " << k << ", contact " << contact;
        if (c.priced->ownsBase()) {
          EXPECT_GT(by_differences.cwiseAbs().maxCoeff(), 1e-3);
        }
      }
    }
  }
}

// The linear price terms of the exchanged sensitivities: their gradient, the base
// rotation's included, against finite differences.
TEST(OcpProblem, SensitivityTermsMatchFiniteDifferences) {
  HindPairAt at(46);
  const Scenario& s = at.s;
  OcpProblem& hind = at.problem;
  std::mt19937& rng = at.rng;
  OcpTrajectory& w = at.w;
  const OcpEvaluation& plain = at.plain;
  ConsensusTerms& ct = addConsensusTerm(hind)->terms;
  ct.active = true;
  ct.rho.setZero();
  ct.base_twist_target.assign(hind.horizon() + 1, Vec6::Zero());
  for (int k = 0; k <= hind.horizon(); ++k) {
    ct.sensitivity_gradient.push_back(test::randomVector(rng, hind.nx(), 50.0));
    ct.sensitivity_q.push_back(s.model.randomConfiguration(rng));
    ct.sensitivity_v.push_back(test::randomVector(rng, s.model.nv));
  }
  checkDerivatives(hind, w);
  OcpEvaluation with;
  hind.evaluate(w, with);
  EXPECT_DOUBLE_EQ(with.nodes[0].cost, plain.nodes[0].cost);  // node 0 is the measurement
  EXPECT_GT(std::abs(with.nodes[1].cost - plain.nodes[1].cost), 1e-3);
  // At its anchor the term adds no cost and exactly its price to the gradient.
  ct.sensitivity_q = w.q;
  ct.sensitivity_v = w.v;
  hind.evaluate(w, with);
  EXPECT_NEAR(with.nodes[1].cost, plain.nodes[1].cost, 1e-9);
  EXPECT_LT((with.nodes[1].gradient.head(hind.nx()) - plain.nodes[1].gradient.head(hind.nx()) -
             ct.sensitivity_gradient[1])
                .cwiseAbs()
                .maxCoeff(),
            1e-9);
}

TEST(OcpProblem, ConstraintsHaveTheExpectedRows) {
  Scenario s;
  OcpProblem ocp = OcpProblem::wholeBody(s.model, s.feet, {0.01, 0.01});
  std::mt19937 rng(43);
  OcpTrajectory w;
  s.prepare(ocp, w, rng);
  OcpEvaluation e;
  ocp.evaluate(w, e);
  // Node 0's state is the measurement: only its forces and torques are constrained. Its
  // stance {true, true, false, true}: 3 stance feet x (friction 4 + normal force 1) +
  // 1 swing foot x 3 + 18 torque limits.
  EXPECT_EQ(e.nodes[0].c.size(), 3 * 5 + 3 + 18);
  // Node 1, stance {false, true, true, true}: 3 stance feet x (height 1 + slip 3 +
  // friction 4 + normal 1) + 1 swing foot x 3 + 18 torque limits + 18 joint limits + 18
  // velocity limits.
  EXPECT_EQ(e.nodes[1].c.size(), 3 * 9 + 3 + 18 + 18 + 18);
  // The last node, stance {true, true, false, true}: state rows only, 3 stance feet x
  // (height 1 + slip 3) + 18 joint limits + 18 velocity limits (no forces, no torques).
  EXPECT_EQ(e.nodes[2].c.size(), 3 * 4 + 18 + 18);
  // A random trajectory violates the dynamics, and the violation says so.
  double defect = 0.0;
  for (int k = 0; k < 2; ++k) defect = std::max(defect, e.nodes[k].defect.cwiseAbs().maxCoeff());
  EXPECT_GE(e.violation(), defect);
  EXPECT_GT(defect, 0.0);
}

TEST(OcpProblem, JointVelocityLimitsAreConstraints) {
  Scenario s;
  OcpProblem ocp = OcpProblem::wholeBody(s.model, s.feet, {0.01, 0.01});
  std::mt19937 rng(45);
  OcpTrajectory w;
  s.prepare(ocp, w, rng);
  OcpEvaluation e;
  ocp.evaluate(w, e);
  // Node 1 has one row per joint that is the joint's rate, bounded by its limit, with a
  // unit entry on that rate's column (z = [dq, dv, tau, lambda], nx = 2 nv here).
  const int nv = s.model.nv;
  for (int j = 0; j < s.model.nj; ++j) {
    const Body& b = s.model.bodies[j + 1];
    ASSERT_LT(b.velocity, 1e19) << "the test model's joints need velocity limits";
    const NodeEvaluation& n = e.nodes[1];
    int found = 0;
    for (int r = 0; r < n.c.size(); ++r) {
      if (n.c_z(r, nv + b.idx_v) != 1.0 || n.c_z.row(r).cwiseAbs().sum() != 1.0) continue;
      ++found;
      EXPECT_EQ(n.c[r], w.v[1][b.idx_v]) << b.joint_name;
      EXPECT_EQ(n.lower[r], -b.velocity) << b.joint_name;
      EXPECT_EQ(n.upper[r], b.velocity) << b.joint_name;
    }
    EXPECT_EQ(found, 1) << b.joint_name;
  }
}

TEST(OcpProblem, BadSetupIsRejected) {
  Scenario s;
  EXPECT_THROW(OcpProblem::wholeBody(s.model, s.feet, {}), std::invalid_argument);
  EXPECT_THROW(OcpProblem::wholeBody(s.model, s.feet, {0.01, -0.01}), std::invalid_argument);
  OcpProblem ocp = OcpProblem::wholeBody(s.model, s.feet, {0.01});
  EXPECT_THROW(ocp.setReferences(std::vector<NodeReference>(1)), std::invalid_argument);
}

TEST(OcpProblem, FlattenedNlpAgreesWithTheNodeBlocks) {
  Scenario s;
  OcpProblem ocp = OcpProblem::wholeBody(s.model, s.feet, {0.01, 0.02, 0.01});
  std::mt19937 rng(44);
  OcpTrajectory w;
  s.prepare(ocp, w, rng);
  OcpEvaluation e;
  ocp.evaluate(w, e);
  FlatNlp nlp;
  flatten(ocp, e, nlp);
  const int N = ocp.horizon(), nx = ocp.nx();
  EXPECT_EQ(nlp.variables, N * (nx + ocp.nu()) + nx);
  EXPECT_EQ(nlp.jacobian.rows(), nlp.g.size());
  EXPECT_DOUBLE_EQ(nlp.cost, e.cost);
  // The flat Jacobian applied to a random step equals the sum of the node blocks.
  const VecX dw = test::randomVector(rng, nlp.variables);
  const VecX flat = nlp.jacobian * dw;
  int row = nx;
  EXPECT_LT((flat.head(nx) - e.initial_defect_z * dw.head(nx)).cwiseAbs().maxCoeff(), 1e-12);
  for (int k = 0; k <= N; ++k) {
    const auto& n = e.nodes[k];
    const auto zk = dw.segment(nlp.node_offset[k], ocp.nz(k));
    const int m = static_cast<int>(n.c.size());
    EXPECT_LT((flat.segment(row, m) - n.c_z * zk).cwiseAbs().maxCoeff(), 1e-10);
    row += m;
    if (k < N) {
      const VecX expect = n.defect_z * zk + n.defect_next * dw.segment(nlp.node_offset[k + 1], nx);
      EXPECT_LT((flat.segment(row, nx) - expect).cwiseAbs().maxCoeff(), 1e-10);
      row += nx;
    }
  }
  EXPECT_EQ(row, nlp.g.size());
  // Same violation measured on either form.
  double viol = 0;
  for (int i = 0; i < nlp.g.size(); ++i)
    viol = std::max({viol, nlp.lower[i] - nlp.g[i], nlp.g[i] - nlp.upper[i]});
  EXPECT_NEAR(viol, e.violation(), 1e-12);
  // Symmetric to round-off, relative to the Hessian's largest entry.
  const MatX H(nlp.hessian);
  EXPECT_LT((H - H.transpose()).cwiseAbs().maxCoeff(), 1e-14 * H.cwiseAbs().maxCoeff());
}

TEST(TriangularSpiral, GoesAroundATriangleWhileAdvancing) {
  TriangularSpiral s;
  s.size = 0.2;
  s.period = 3.0;
  s.pitch = 0.6;
  EXPECT_LT(s.at(0.0).norm(), 1e-15);
  // One loop later: back on the triangle, one pitch along the axis.
  EXPECT_LT((s.at(3.0) - Vec3(0.6, 0, 0)).norm(), 1e-12);
  // The corners, a third of a period apart, are one side apart across the axis.
  const Vec3 a = s.at(0.0), b = s.at(1.0), c = s.at(2.0);
  auto across = [](const Vec3& x) { return Vec3(0, x.y(), x.z()); };
  EXPECT_NEAR((across(b) - across(a)).norm(), 0.2, 1e-12);
  EXPECT_NEAR((across(c) - across(b)).norm(), 0.2, 1e-12);
  EXPECT_NEAR((across(a) - across(c)).norm(), 0.2, 1e-12);
  // Between corners it runs straight along the side.
  EXPECT_LT((across(s.at(0.5)) - 0.5 * (across(a) + across(b))).norm(), 1e-12);
}

TEST(OcpProblem, EndEffectorTrackingMatchesFiniteDifferencesAndLivesWithTheArm) {
  Scenario s;
  const int ee = s.model.frameId("arm_ee");
  std::mt19937 rng(46);
  auto withTargets = [&](OcpProblem& ocp, OcpTrajectory& w) {
    s.prepare(ocp, w, rng);
    std::vector<NodeReference> refs = ocp.references();
    for (auto& r : refs) {
      r.track_end_effector = true;
      r.end_effector_position = Vec3(0.4, 0.1, 0.6);
    }
    ocp.setReferences(refs);
  };
  OcpProblem whole = OcpProblem::wholeBody(s.model, s.feet, {0.01, 0.02});
  whole.setEndEffector(ee);
  OcpTrajectory w;
  withTargets(whole, w);
  checkDerivatives(whole, w);
  // In a split the arm carries the term (over its own joints), the legs do not.
  OcpProblem arm(s.model, s.feet, s.model.jointsWithPrefix({"arm_"}), {}, {0.01, 0.02}, {}, {}, false);
  arm.setEndEffector(ee);
  withTargets(arm, w);
  checkDerivatives(arm, w);
  OcpEvaluation tracked, untracked;
  arm.evaluate(w, tracked);
  arm.setEndEffector(-1);
  arm.evaluate(w, untracked);
  EXPECT_GT(tracked.nodes[1].cost, untracked.nodes[1].cost);
  OcpProblem front(s.model, s.feet, s.model.jointsWithPrefix({"FL_", "FR_"}), {0, 1}, {0.01, 0.02});
  withTargets(front, w);
  front.evaluate(w, untracked);
  front.setEndEffector(ee);
  front.evaluate(w, tracked);
  EXPECT_DOUBLE_EQ(tracked.cost, untracked.cost);
}
