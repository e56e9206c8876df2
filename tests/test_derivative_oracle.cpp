// The finite-difference oracle of `dwmpc model check`: accurate on a long chain whose
// masses span three orders of magnitude (where one central difference at 1e-5 is off by
// more than the check's bound), and still failing a derivative that is wrong.
#include <gtest/gtest.h>

#include <dwmpc/algorithms/euler_step.hpp>
#include <dwmpc/mujoco/model_check.hpp>
#include <random>
#include <sstream>

#include "test_helpers.hpp"

namespace dwmpc {
namespace {

/// A floating base with a 24-link chain, from 10 kg and 30 cm down to 10 g and 2 cm,
/// axes turning x, y, z; a contact at its tip.
std::string illConditionedChain() {
  std::ostringstream u;
  u << "<robot name=\"chain\"><link name=\"base\"><inertial><mass value=\"10\"/>"
       "<inertia ixx=\"0.1\" iyy=\"0.1\" izz=\"0.1\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial></link>";
  const int n = 24;
  const char* axes[] = {"1 0 0", "0 1 0", "0 0 1"};
  for (int i = 0; i < n; ++i) {
    const double f = std::pow(1e-3, static_cast<double>(i) / (n - 1));  // 1 .. 1e-3
    const double m = 10.0 * f, len = 0.3 * std::pow(f, 0.4), I = m * len * len / 12.0;
    u << "<link name=\"l" << i << "\"><inertial><origin xyz=\"0 0 " << -0.5 * len << "\"/><mass value=\"" << m
      << "\"/><inertia ixx=\"" << I << "\" iyy=\"" << I << "\" izz=\"" << 0.2 * I
      << "\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial></link>";
    u << "<joint name=\"j" << i << "\" type=\"revolute\"><parent link=\""
      << (i ? "l" + std::to_string(i - 1) : "base") << "\"/><child link=\"l" << i << "\"/><origin xyz=\"0 0 "
      << (i ? -0.3 * std::pow(f, 0.4) : 0.0) << "\"/><axis xyz=\"" << axes[i % 3]
      << "\"/><limit lower=\"-3\" upper=\"3\" effort=\"100\" velocity=\"10\"/></joint>";
  }
  u << "</robot>";
  return u.str();
}

/// d(q+, v+)/d(dq, v) by one central difference at 1e-5 per column.
MatX plainCentralDifferences(const RobotModel& model, RobotData& data, EulerStep& step, const VecX& q,
                             const VecX& v, const VecX& tau, const VecX& lambda) {
  const double h = 1e-5;
  const int nv = model.nv;
  MatX F(2 * nv, 2 * nv);
  for (int i = 0; i < 2 * nv; ++i) {
    VecX e = VecX::Zero(nv);
    e[i % nv] = h;
    auto next = [&](double sign) {
      if (i < nv)
        step.compute(data, model.integrate(q, sign * e), v, tau, lambda, VecX(), 0.01, false);
      else
        step.compute(data, q, v + sign * e, tau, lambda, VecX(), 0.01, false);
      return std::make_pair(VecX(step.qNext()), VecX(step.vNext()));
    };
    const auto [qp, vp] = next(1.0);
    const auto [qm, vm] = next(-1.0);
    F.col(i) << model.difference(qm, qp) / (2 * h), (vp - vm) / (2 * h);
  }
  return F;
}

double relativeError(const MatX& a, const MatX& b) {
  return (a - b).cwiseAbs().maxCoeff() / b.cwiseAbs().maxCoeff();
}

TEST(DerivativeOracle, AccurateOnAnIllConditionedChainAndFailsAWrongDerivative) {
  const RobotModel model = loadUrdfString(illConditionedChain(), "chain.urdf");
  RobotData data(model);
  EulerStep step(model, {model.frameId("l" + std::to_string(model.nj - 1))});
  std::mt19937 rng(7);
  std::normal_distribution<double> normal;
  double worst = 0.0, plain_worst = 0.0;
  MatX Fx, Fu, Fx_fd, Fu_fd;
  for (int s = 0; s < 5; ++s) {
    const VecX q = model.randomConfiguration(rng);
    VecX v(model.nv), tau(model.nj), lambda(3);
    // Rates and loads a robot meets: the light links' torques in proportion to their size.
    for (int i = 0; i < model.nv; ++i) v[i] = 0.5 * normal(rng);
    for (int j = 0; j < model.nj; ++j) tau[j] = 0.1 * model.bodies[j + 1].mass * normal(rng);
    for (int k = 0; k < 3; ++k) lambda[k] = 1e-3 * normal(rng);
    ASSERT_TRUE(step.compute(data, q, v, tau, lambda, VecX(), 0.01, true));
    Fx = step.Fx();
    Fu = step.Fu();
    stepDerivativesByDifferences(model, data, step, q, v, tau, lambda, 0.01, Fx_fd, Fu_fd);
    worst = std::max({worst, relativeError(Fx, Fx_fd), relativeError(Fu, Fu_fd)});
    plain_worst = std::max(plain_worst,
                           relativeError(Fx, plainCentralDifferences(model, data, step, q, v, tau, lambda)));
  }
  // The chain is hard: one central difference at 1e-5 (the former oracle) is off by more
  // than model check's bound of 1e-5 somewhere; this oracle stays an order below it.
  EXPECT_GT(plain_worst, 1e-5);
  EXPECT_LT(worst, 1e-6);
  // A derivative wrong in one entry by 1e-4 of the largest: the oracle sees it.
  MatX wrong = Fx;
  wrong(model.nv + 10, 12) += 1e-4 * Fx.cwiseAbs().maxCoeff();
  EXPECT_GT(relativeError(wrong, Fx_fd), 1e-5);
  // A dropped term (the velocity columns of the velocity rows off by the step's dt, as a
  // sign slip in the semi-implicit update would be): far beyond the bound.
  MatX slipped = Fx;
  slipped.bottomRightCorner(model.nv, model.nv) -= 0.01 * MatX::Identity(model.nv, model.nv);
  EXPECT_GT(relativeError(slipped, Fx_fd), 1e-5);
}

}  // namespace
}  // namespace dwmpc
