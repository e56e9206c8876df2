// The OCP's derivatives against finite differences, node by node, for the whole body and
// for a subsystem whose other limbs are parameters; node terms, rows, limits, the flattened
// NLP and the end-effector path.
#include <gtest/gtest.h>

#include <dwmpc/ocp/end_effector_path.hpp>
#include <dwmpc/ocp/ocp_problem.hpp>
#include <dwmpc/solver/flat_nlp.hpp>
#include <memory>

#include "ocp_test_scenario.hpp"
#include "test_helpers.hpp"

using namespace dwmpc;
using namespace dwmpc::ocp_test;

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
