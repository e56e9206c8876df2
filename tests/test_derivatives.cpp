// Exact derivatives against central finite differences; subsystem dynamics against the
// whole body.
#include <gtest/gtest.h>

#include <dwmpc/algorithms/crba.hpp>
#include <dwmpc/algorithms/euler_step.hpp>
#include <dwmpc/algorithms/forward_dynamics.hpp>
#include <dwmpc/algorithms/kinematics.hpp>
#include <dwmpc/algorithms/rnea.hpp>
#include <dwmpc/algorithms/rnea_derivatives.hpp>

#include "test_helpers.hpp"

using namespace dwmpc;

namespace {

struct Robot {
  explicit Robot(const std::string& name) : model(loadUrdf(test::robotPath(name))), data(model) {
    for (const char* f : {"FL_foot", "FR_foot", "RL_foot", "RR_foot"}) feet.push_back(model.frameId(f));
  }
  RobotModel model;
  RobotData data;
  std::vector<int> feet;
};

class Derivatives : public ::testing::TestWithParam<std::string> {};

/// The own next state of the step just computed, as a tangent offset from (q1, v1).
VecX ownNextOffset(const RobotModel& model, const EulerStep& step, const VecX& q1, const VecX& v1) {
  const auto& dofs = step.dofs();
  const int n = step.ndof();
  const VecX dq1 = model.difference(q1, step.qNext());
  VecX out(2 * n);
  for (int i = 0; i < n; ++i) {
    out[i] = dq1[dofs[i]];
    out[n + i] = step.vNext()[dofs[i]] - v1[dofs[i]];
  }
  return out;
}

}  // namespace

TEST_P(Derivatives, RneaMatchesFiniteDifferences) {
  Robot r(GetParam());
  std::mt19937 rng(21);
  for (int s = 0; s < 10; ++s) {
    const VecX q = r.model.randomConfiguration(rng);
    const VecX v = test::randomVector(rng, r.model.nv), a = test::randomVector(rng, r.model.nv);
    const VecX lambda = test::randomVector(rng, 3 * r.feet.size(), 30.0);
    rneaDerivatives(r.model, r.data, q, v, a, r.feet, lambda);
    const MatX dq = r.data.dtau_dq, dv = r.data.dtau_dv;
    RobotData scratch(r.model);
    const MatX fd_q = test::centralDifferences(
        [&](const VecX& d) {
          return VecX(rnea(r.model, scratch, r.model.integrate(q, d), v, a, r.feet, lambda));
        },
        VecX::Zero(r.model.nv));
    const MatX fd_v = test::centralDifferences(
        [&](const VecX& vv) { return VecX(rnea(r.model, scratch, q, vv, a, r.feet, lambda)); }, v);
    EXPECT_LT(test::relativeError(dq, fd_q), 1e-7);
    EXPECT_LT(test::relativeError(dv, fd_v), 1e-7);
    if (r.model.base == BaseType::Floating) {
      EXPECT_EQ(dq.leftCols(3).cwiseAbs().maxCoeff(), 0.0);
      EXPECT_LT(fd_v.leftCols(3).cwiseAbs().maxCoeff(),
                1e-6 * fd_v.cwiseAbs().maxCoeff());  // Galilean invariance
      // Rotation invariance gives the base rotation's columns without a sweep; a general
      // state: the base rows of tau are not zero here, so every term of it counts.
      crba(r.model, r.data, q);
      rnea(r.model, r.data, q, v, a, r.feet, lambda);
      MatX Jc(3 * r.feet.size(), r.model.nv);
      contactJacobian(r.model, r.data, r.feet, Jc);
      ASSERT_GT(r.data.tau.head<3>().norm(), 1.0);
      for (int k = 3; k < 6; ++k) {
        detail::baseRotationPositionColumn(r.data, k, a, Jc, lambda);
        EXPECT_LT(test::relativeError(r.data.dtau_dq.col(k), fd_q.col(k)), 1e-7) << "column " << k;
      }
    }
  }
}

TEST_P(Derivatives, FrameJacobianMatchesFiniteDifferences) {
  Robot r(GetParam());
  std::mt19937 rng(22);
  const VecX q = r.model.randomConfiguration(rng);
  for (std::size_t f = 0; f < r.model.frames.size(); ++f) {
    forwardKinematics(r.model, r.data, q);
    MatX J(6, r.model.nv), fd(6, r.model.nv);
    frameJacobian(r.model, r.data, static_cast<int>(f), J);
    const double h = 1e-6;
    for (int k = 0; k < r.model.nv; ++k) {
      VecX e = VecX::Zero(r.model.nv);
      e[k] = h;
      forwardKinematics(r.model, r.data, r.model.integrate(q, e));
      const Transform p = framePlacement(r.model, r.data, static_cast<int>(f));
      forwardKinematics(r.model, r.data, r.model.integrate(q, -e));
      const Transform m = framePlacement(r.model, r.data, static_cast<int>(f));
      fd.block<3, 1>(0, k) = (p.p - m.p) / (2 * h);
      fd.block<3, 1>(3, k) = logSO3(p.R * m.R.transpose()) / (2 * h);
    }
    EXPECT_LT((J - fd).cwiseAbs().maxCoeff(), 1e-8) << r.model.frames[f].name;
  }
}

TEST_P(Derivatives, FrameVelocityDerivativeMatchesFiniteDifferences) {
  Robot r(GetParam());
  std::mt19937 rng(27);
  const VecX q = r.model.randomConfiguration(rng), v = test::randomVector(rng, r.model.nv);
  RobotData scratch(r.model);
  for (int f : r.feet) {
    forwardKinematics(r.model, r.data, q, v);
    MatX dv_dq(3, r.model.nv);
    frameLinearVelocityDerivative(r.model, r.data, f, dv_dq);
    const MatX fd = test::centralDifferences(
        [&](const VecX& d) {
          forwardKinematics(r.model, scratch, r.model.integrate(q, d), v);
          return VecX(frameLinearVelocity(r.model, scratch, f));
        },
        VecX::Zero(r.model.nv));
    EXPECT_LT(test::relativeError(dv_dq, fd), 1e-7) << r.model.frames[f].name;
  }
}

TEST_P(Derivatives, ForwardDynamicsInvertsRnea) {
  Robot r(GetParam());
  std::mt19937 rng(23);
  for (int s = 0; s < 10; ++s) {
    const VecX q = r.model.randomConfiguration(rng), v = test::randomVector(rng, r.model.nv);
    const VecX tau = test::randomVector(rng, r.model.nj, 5.0);
    const VecX lambda = test::randomVector(rng, 3 * r.feet.size(), 30.0);
    const VecX a = forwardDynamics(r.model, r.data, q, v, tau, r.feet, lambda);
    const VecX back = rnea(r.model, r.data, q, v, a, r.feet, lambda);
    EXPECT_LT(back.head(r.model.nbase_v).cwiseAbs().maxCoeff(), 1e-10);
    EXPECT_LT((back.tail(r.model.nj) - tau).cwiseAbs().maxCoeff(), 1e-10);
  }
}

INSTANTIATE_TEST_SUITE_P(ShippedModels, Derivatives, ::testing::Values("quadruped", "quadruped_arm"));

TEST(SubsystemStep, DerivativesMatchFiniteDifferencesOverOwnVariables) {
  Robot r("quadruped_arm");
  const std::vector<int> own = r.model.jointsWithPrefix({"FL_", "FR_"});
  const std::vector<int> own_contacts = {0, 1};  // FL_foot, FR_foot
  EulerStep step(r.model, r.feet, own, own_contacts);
  ASSERT_EQ(step.ndof(), 12);
  ASSERT_EQ(step.nu(), 12);
  std::mt19937 rng(24);
  const VecX q = r.model.randomConfiguration(rng), v = test::randomVector(rng, r.model.nv);
  const VecX a_other = test::randomVector(rng, r.model.nv);
  const VecX lambda = test::randomVector(rng, 12, 30.0);
  const VecX tau = test::randomVector(rng, 6, 5.0);
  step.compute(r.data, q, v, tau, lambda, a_other, 0.01, true);
  const MatX Fx = step.Fx(), Fu = step.Fu();
  const auto& dofs = step.dofs();
  const int n = step.ndof();

  // Own next state as a tangent vector relative to the nominal next state.
  const VecX q1 = step.qNext(), v1 = step.vNext();
  auto own_next = [&](const VecX& dx, const VecX& du) {
    VecX dq = VecX::Zero(r.model.nv), vv = v, tt = tau + du.head(6), ll = lambda;
    for (int i = 0; i < n; ++i) {
      dq[dofs[i]] = dx[i];
      vv[dofs[i]] += dx[n + i];
    }
    for (int c = 0; c < 6; ++c) ll[c] += du[6 + c];
    step.compute(r.data, r.model.integrate(q, dq), vv, tt, ll, a_other, 0.01, false);
    return ownNextOffset(r.model, step, q1, v1);
  };
  const MatX fd_x = test::centralDifferences([&](const VecX& dx) { return own_next(dx, VecX::Zero(12)); },
                                             VecX::Zero(2 * n));
  const MatX fd_u = test::centralDifferences([&](const VecX& du) { return own_next(VecX::Zero(2 * n), du); },
                                             VecX::Zero(12));
  EXPECT_LT(test::relativeError(Fx, fd_x), 1e-6);
  EXPECT_LT(test::relativeError(Fu, fd_u), 1e-6);
}

// The others' motion as it enters a subsystem's step (the sensitivities the consensus
// engine exchanges): a leg pair with the base, and the arm on a prescribed base.
TEST(SubsystemStep, ParameterDerivativesMatchFiniteDifferences) {
  Robot r("quadruped_arm");
  struct Case {
    std::vector<std::string> prefixes;
    std::vector<int> contacts;
    bool own_base;
  };
  for (const Case& c : {Case{{"RL_", "RR_"}, {2, 3}, true}, Case{{"arm_"}, {}, false}}) {
    SCOPED_TRACE(c.prefixes.front());
    EulerStep step(r.model, r.feet, r.model.jointsWithPrefix(c.prefixes), c.contacts, c.own_base);
    std::mt19937 rng(7);
    const VecX q = r.model.randomConfiguration(rng), v = test::randomVector(rng, r.model.nv);
    const VecX a_other = test::randomVector(rng, r.model.nv);
    const VecX lambda = test::randomVector(rng, 12, 30.0);
    const VecX tau = test::randomVector(rng, static_cast<int>(step.ownJoints().size()), 5.0);
    ASSERT_TRUE(step.compute(r.data, q, v, tau, lambda, a_other, 0.01, true));
    step.computeParameterDerivatives(r.data, lambda, 0.01);
    const MatX Fp = step.Fp();
    const auto& params = step.parameterDofs();
    const int n = step.ndof(), np = static_cast<int>(params.size());
    ASSERT_EQ(n + np, r.model.nv);
    ASSERT_EQ(Fp.cols(), 3 * np);
    const VecX q1 = step.qNext(), v1 = step.vNext();
    auto own_next = [&](const VecX& dp) {
      VecX dq = VecX::Zero(r.model.nv), vv = v, aa = a_other;
      for (int i = 0; i < np; ++i) {
        dq[params[i]] = dp[i];
        vv[params[i]] += dp[np + i];
        aa[params[i]] += dp[2 * np + i];
      }
      step.compute(r.data, r.model.integrate(q, dq), vv, tau, lambda, aa, 0.01, false);
      return ownNextOffset(r.model, step, q1, v1);
    };
    // h = 1e-5: the arm's light links make M_DD^-1 large, and round-off grows as 1/h
    // (at 1e-6 it is 1e-5 of the entries; truncation is 1e-9 at 1e-4).
    const MatX fd = test::centralDifferences(own_next, VecX::Zero(3 * np), 1e-5);
    EXPECT_GT(Fp.cwiseAbs().maxCoeff(), 1e-6);  // the coupling is there
    EXPECT_LT(test::relativeError(Fp, fd), 1e-6);
  }
}

TEST(SubsystemStep, WholeBodyIsTheOneSubsystemCase) {
  Robot r("quadruped");
  EulerStep whole(r.model, r.feet);
  std::vector<int> all(r.model.nj);
  for (int j = 0; j < r.model.nj; ++j) all[j] = j;
  EulerStep listed(r.model, r.feet, all, {0, 1, 2, 3});
  std::mt19937 rng(25);
  const VecX q = r.model.randomConfiguration(rng), v = test::randomVector(rng, r.model.nv);
  const VecX tau = test::randomVector(rng, 12, 5.0), lambda = test::randomVector(rng, 12, 30.0);
  whole.compute(r.data, q, v, tau, lambda, VecX(), 0.01, true);
  RobotData d2(r.model);
  listed.compute(d2, q, v, tau, lambda, test::randomVector(rng, r.model.nv), 0.01, true);
  EXPECT_EQ((whole.Fx() - listed.Fx()).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ((whole.Fu() - listed.Fu()).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ((whole.vNext() - listed.vNext()).cwiseAbs().maxCoeff(), 0.0);
}

TEST(SubsystemStep, TrueCouplingReproducesTheWholeBody) {
  // Given the other limbs' true accelerations and forces, each subsystem's own rows give
  // exactly the whole-body accelerations of its coordinates.
  Robot r("quadruped_arm");
  std::mt19937 rng(26);
  const VecX q = r.model.randomConfiguration(rng), v = test::randomVector(rng, r.model.nv);
  const VecX tau = test::randomVector(rng, r.model.nj, 5.0), lambda = test::randomVector(rng, 12, 30.0);
  EulerStep whole(r.model, r.feet);
  whole.compute(r.data, q, v, tau, lambda, VecX(), 0.01, false);
  const VecX a_true = whole.acceleration();
  struct Part {
    std::vector<int> joints, contacts;
  };
  for (const Part& p : {Part{r.model.jointsWithPrefix({"FL_", "FR_"}), {0, 1}},
                        Part{r.model.jointsWithPrefix({"RL_", "RR_"}), {2, 3}},
                        Part{r.model.jointsWithPrefix({"arm_"}), {}}}) {
    EulerStep sub(r.model, r.feet, p.joints, p.contacts);
    VecX tau_own(p.joints.size());
    for (std::size_t j = 0; j < p.joints.size(); ++j) tau_own[j] = tau[p.joints[j]];
    sub.compute(r.data, q, v, tau_own, lambda, a_true, 0.01, false);
    for (int d : sub.dofs()) EXPECT_NEAR(sub.acceleration()[d], a_true[d], 1e-9 * (1 + std::abs(a_true[d])));
  }
}
