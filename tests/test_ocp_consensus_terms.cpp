// The consensus terms a subsystem's OCP carries through the node-term hook (targets,
// shared contact forces, the base as a parameter, parameter Jacobians, coupling factors,
// exchanged sensitivities) against finite differences.
#include <gtest/gtest.h>

#include <dwmpc/algorithms/euler_step.hpp>
#include <dwmpc/ocp/ocp_problem.hpp>
#include <dwmpc/subsystems/consensus_terms.hpp>
#include <memory>

#include "ocp_test_scenario.hpp"
#include "test_helpers.hpp"

using namespace dwmpc;
using namespace dwmpc::ocp_test;

namespace {

/// A consensus term added to the problem: the engine's way of adding it.
std::shared_ptr<ConsensusNodeTerm> addConsensusTerm(OcpProblem& ocp) {
  auto term = std::make_shared<ConsensusNodeTerm>();
  ocp.addNodeTerm(term);
  return term;
}

}  // namespace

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
