// The joint-level loop: reflected inertia against its closed form, the per-joint stability
// condition against iterating the step, the check against MuJoCo (a loop it calls unstable
// swings the joint, one it calls stable holds it), overrides by joint name and prefix.
#include <gtest/gtest.h>

#include <cmath>
#include <dwmpc/config/toml_reader.hpp>
#include <dwmpc/model/urdf_loader.hpp>
#include <dwmpc/mujoco/simulator.hpp>
#include <dwmpc/subsystems/joint_gains.hpp>
#include <random>

#include "test_helpers.hpp"

using namespace dwmpc;

namespace {

/// Whether the semi-implicit Euler step of x'' = -(kp x + kd x') / I stays bounded from x = 1.
bool iteratedStable(double I, double kp, double kd, double h) {
  double x = 1.0, v = 0.0;
  for (int k = 0; k < 20000; ++k) {
    v -= h * (kp * x + kd * v) / I;
    x += h * v;
    if (!(std::abs(x) < 1e6)) return false;
  }
  return std::abs(x) < 1.0;
}

struct ArmRobot {
  ArmRobot() : model(loadUrdf(test::robotPath("quadruped_arm"))), sim(model, mjcf(), {}) {
    q = test::crouchedPose(model);
    sim.setState(q, VecX::Zero(model.nv));
    mass_matrix = sim.massMatrix();
  }
  static std::string mjcf() { return std::string(DWMPC_CONFIG_DIR) + "/robots/quadruped_arm.xml"; }
  /// Largest |joint rate| of `joint` over `steps` physics steps of PD alone around the start.
  double largestRate(const JointGains& g, int joint, int steps) {
    sim.setState(q, VecX::Zero(model.nv));
    VecX qs, vs;
    double largest = 0.0;
    for (int k = 0; k < steps && sim.divergence().empty(); ++k) {
      sim.state(qs, vs);
      sim.setJointTorques(g.kp.cwiseProduct(q.tail(model.nj) - qs.tail(model.nj)) -
                          g.kd.cwiseProduct(vs.tail(model.nj)));
      sim.step();
      largest = std::max(largest, std::abs(vs[6 + joint]));
    }
    return sim.divergence().empty() ? largest : INFINITY;
  }
  RobotModel model;
  Simulator sim;
  VecX q;
  MatX mass_matrix;
};

}  // namespace

TEST(JointGains, ReflectedInertiaIsTheInverseOfTheInverseDiagonal) {
  MatX M(3, 3);
  M << 4, 1, 0, 1, 2, 1, 0, 1, 3;  // one base coordinate, two joints
  const MatX inverse = M.inverse();
  const VecX I = reflectedInertia(M, 1);
  ASSERT_EQ(I.size(), 2);
  EXPECT_NEAR(I[0], 1.0 / inverse(1, 1), 1e-12);
  EXPECT_NEAR(I[1], 1.0 / inverse(2, 2), 1e-12);
  EXPECT_LT(I[0], M(1, 1));  // the free base lowers what the joint sees
}

TEST(JointGains, StabilityConditionMatchesTheIteratedStep) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double h = 1e-3;
  int stable = 0, unstable = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const double I = std::pow(10.0, -4.0 + 3.0 * u(rng));
    const double a = 5.0 * u(rng), b = 3.0 * u(rng);  // h^2 kp / I and h kd / I
    if (std::abs(b - 2.0) < 0.05 || std::abs(a + 2.0 * b - 4.0) < 0.05 || b < 0.01) continue;  // the boundary
    const double kp = a * I / (h * h), kd = b * I / h;
    RobotModel one;  // a single revolute joint on a fixed base
    one.base = BaseType::Fixed;
    Body root, link;
    root.name = "root";
    link.name = "link";
    link.parent = 0;
    link.joint_name = "j";
    link.mass = 1.0;
    link.inertia = Mat3::Identity();
    one.bodies = {root, link};
    one.finalize();
    JointGains g;
    g.inertia = VecX::Constant(1, I);
    g.kp = VecX::Constant(1, kp);
    g.kd = VecX::Constant(1, kd);
    const bool refused = !unstableGains(one, MatX::Constant(1, 1, I), g, h).empty();
    EXPECT_EQ(refused, !iteratedStable(I, kp, kd, h)) << "I " << I << " kp " << kp << " kd " << kd;
    (refused ? unstable : stable) += 1;
  }
  EXPECT_GT(stable, 50);  // both sides of the boundary were tried
  EXPECT_GT(unstable, 50);
}

TEST(JointGains, DerivedGainsAreStableAndTheWristOfTheOldUniformGainsIsNot) {
  ArmRobot arm;
  const LowLevelSettings defaults;
  const JointGains derived = jointGains(arm.model, arm.mass_matrix, defaults);
  EXPECT_EQ(unstableGains(arm.model, arm.mass_matrix, derived, arm.sim.timestep()), "");
  EXPECT_LT(
      jointLoopSpectralRadius(arm.mass_matrix, arm.model.nbase_v, derived.kp, derived.kd, arm.sim.timestep()),
      1.0 + 1e-6);
  LowLevelSettings uniform;
  uniform.kp = {{"", 60.0, "test: kp"}};
  uniform.kd = {{"", 3.0, "test: kd"}};
  const JointGains old = jointGains(arm.model, arm.mass_matrix, uniform);
  const std::string message = unstableGains(arm.model, arm.mass_matrix, old, arm.sim.timestep());
  EXPECT_EQ(message.rfind("arm_joint6: kp 60, kd 3 are unstable at the physics step 1 ms", 0), 0u) << message;
  EXPECT_NE(message.find("take kd below"), std::string::npos) << message;
}

TEST(JointGains, MujocoSwingsTheJointTheCheckRefusesAndHoldsTheOneItAccepts) {
  ArmRobot arm;
  const int wrist = arm.model.jointIndex("arm_joint6");
  const JointGains derived = jointGains(arm.model, arm.mass_matrix, LowLevelSettings{});
  JointGains unstable = derived;
  unstable.kd[wrist] = 3.0;  // h kd / I = 3.9 > 2
  ASSERT_NE(unstableGains(arm.model, arm.mass_matrix, unstable, arm.sim.timestep()), "");
  const double held = arm.largestRate(derived, wrist, 100), swung = arm.largestRate(unstable, wrist, 100);
  EXPECT_LT(held, 2.0);
  EXPECT_GT(swung, 20.0);  // torque-limited oscillation at the physics rate (or divergence)
}

TEST(JointGains, OverridesTakeTheLongestPrefixAndNameUnknownOnes) {
  ArmRobot arm;
  LowLevelSettings s;
  s.kp = {{"arm_", 10.0, "f: low_level.kp.arm_"}, {"arm_joint6", 1.0, "f: low_level.kp.arm_joint6"}};
  s.kd = {{"FL_", 0.5, "f: low_level.kd.FL_"}};
  const JointGains g = jointGains(arm.model, arm.mass_matrix, s);
  EXPECT_EQ(g.kp[arm.model.jointIndex("arm_joint1")], 10.0);
  EXPECT_EQ(g.kp[arm.model.jointIndex("arm_joint6")], 1.0);
  EXPECT_EQ(g.kd[arm.model.jointIndex("FL_calf_joint")], 0.5);
  EXPECT_TRUE(g.kd_set[static_cast<std::size_t>(arm.model.jointIndex("FL_calf_joint"))]);
  EXPECT_FALSE(g.kd_set[static_cast<std::size_t>(arm.model.jointIndex("FR_calf_joint"))]);
  const VecX I = g.inertia;
  const double w = 2 * M_PI * s.bandwidth_hz;
  const int fr = arm.model.jointIndex("FR_calf_joint");
  EXPECT_NEAR(g.kp[fr], I[fr] * w * w, 1e-12 * g.kp[fr]);
  EXPECT_NEAR(g.kd[fr], 2 * s.damping_ratio * I[fr] * w, 1e-12 * g.kd[fr]);
  s.kd = {{"arm_jiont6", 0.1, "f.toml: low_level.kd.arm_jiont6"}};
  try {
    jointGains(arm.model, arm.mass_matrix, s);
    FAIL() << "an override that matches no joint was accepted";
  } catch (const ConfigError& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.rfind("f.toml: low_level.kd.arm_jiont6: no joint", 0), 0u) << m;
    EXPECT_NE(m.find("arm_joint6"), std::string::npos) << m;
  }
}

TEST(Simulator, NonFiniteTorquesAndStatesAreReported) {
  ArmRobot arm;
  EXPECT_EQ(arm.sim.divergence(), "");
  VecX tau = VecX::Zero(arm.model.nj);
  tau[0] = NAN;
  arm.sim.setJointTorques(tau);
  arm.sim.step();
  EXPECT_NE(arm.sim.divergence(), "");
  ArmRobot fresh;
  VecX v = VecX::Zero(fresh.model.nv);
  v[8] = INFINITY;
  fresh.sim.setState(fresh.q, v);
  fresh.sim.step();
  EXPECT_NE(fresh.sim.divergence().find("not finite"), std::string::npos) << fresh.sim.divergence();
}

TEST(Simulator, TorqueRangeAndAppliedTorquesAreTheMotors) {
  ArmRobot arm;
  VecX lower, upper;
  arm.sim.torqueRange(lower, upper);
  const int wrist = arm.model.jointIndex("arm_joint6");
  EXPECT_EQ(upper[wrist], arm.model.bodies[wrist + 1].effort);
  EXPECT_EQ(lower[wrist], -arm.model.bodies[wrist + 1].effort);
  VecX tau = VecX::Zero(arm.model.nj);
  tau[wrist] = 5.0 * upper[wrist];
  arm.sim.setJointTorques(tau);
  arm.sim.step();
  EXPECT_EQ(arm.sim.appliedJointTorques()[wrist], upper[wrist]);  // clamped by MuJoCo
}
