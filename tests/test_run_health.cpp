// The health monitor's tick-to-tick flip: a plan that alternates at the MPC ticks is
// faulted, a plan that jumps once per tick in one direction or by little is not.
#include <gtest/gtest.h>

#include <dwmpc/model/urdf_loader.hpp>

#include "run_health.hpp"

using namespace dwmpc;
using namespace dwmpc::app;

namespace {

RobotModel pendulum() {
  return loadUrdfString(
      "<robot name=\"p\"><link name=\"world\"/><joint name=\"hinge\" type=\"revolute\"><parent "
      "link=\"world\"/>"
      "<child link=\"bob\"/><axis xyz=\"0 1 0\"/><limit lower=\"-3\" upper=\"3\" effort=\"100\" "
      "velocity=\"10\"/>"
      "</joint><link name=\"bob\"><inertial><origin xyz=\"0 0 -0.4\"/><mass value=\"2\"/>"
      "<inertia ixx=\"0.1\" iyy=\"0.05\" izz=\"0.1\" ixy=\"0\" ixz=\"0\" "
      "iyz=\"0\"/></inertial></link></robot>",
      "pendulum.urdf");
}

/// Ticks every 10 physics samples; at tick k the command jumps by jump(k), held in between.
template <typename Jump>
JointHealth run(int ticks, Jump jump) {
  const RobotModel model = pendulum();
  const VecX lower = VecX::Constant(1, -100.0), upper = VecX::Constant(1, 100.0);
  JointHealthMonitor monitor(model, lower, upper, 1e-3);
  VecX tau = VecX::Zero(1);
  const VecX dq = VecX::Zero(1);
  for (int i = 0; i <= 10 * ticks; ++i) {
    const bool tick = i > 0 && i % 10 == 0;
    if (tick) tau[0] += jump(i / 10);
    monitor.sample(i * 1e-3, tau, tau, dq, tick);
  }
  return monitor.joints()[0];
}

}  // namespace

TEST(RunHealth, APlanFlippingAtEveryTickIsFaulted) {
  const JointHealth h = run(40, [](int k) { return k % 2 ? 20.0 : -20.0; });  // 20 % of the limit
  EXPECT_EQ(h.alternating_ticks, 40);
  EXPECT_NEAR(h.alternating_at, 0.400, 1e-12);
  const std::vector<std::string> problems = jointProblems({h});
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_NE(problems[0].find("hinge flips from tick to tick"), std::string::npos) << problems[0];
  EXPECT_NE(problems[0].find("40 consecutive MPC ticks"), std::string::npos) << problems[0];
  // A physics-rate count sees one step per tick, none alternating within three samples.
  EXPECT_LT(h.reversals_per_second, HealthLimits::kMaxReversalsPerSecond);
}

TEST(RunHealth, TheBoundIsInclusiveAndARunEndsAtASmallOrSameSignJump) {
  // kMaxAlternatingTicks alternating jumps pass; one more is a fault.
  const int bound = HealthLimits::kMaxAlternatingTicks;
  auto flips = [](int n) { return [n](int k) { return k <= n ? (k % 2 ? 10.0 : -10.0) : 0.0; }; };
  EXPECT_EQ(run(30, flips(bound)).alternating_ticks, bound);
  EXPECT_TRUE(jointProblems({run(30, flips(bound))}).empty());
  EXPECT_EQ(run(30, flips(bound + 1)).alternating_ticks, bound + 1);
  EXPECT_FALSE(jointProblems({run(30, flips(bound + 1))}).empty());
  // Jumps below 5 % of the limit do not count, however they alternate.
  EXPECT_EQ(run(40, [](int k) { return k % 2 ? 4.9 : -4.9; }).alternating_ticks, 0);
  // A ramp jumps the same way at every tick.
  EXPECT_EQ(run(40, [](int) { return 10.0; }).alternating_ticks, 1);
  // A run broken by a jump of the same sign starts again.
  EXPECT_EQ(run(40, [](int k) { return k == 6 ? 10.0 : (k % 2 ? 10.0 : -10.0); }).alternating_ticks, 34);
}

TEST(RunHealth, ARunEndingAwayFromItsPlannedAttitudeIsFaulted) {
  RunFacts facts;
  facts.end_tilt = HealthLimits::kMaxEndTilt;  // at the bound: healthy
  EXPECT_TRUE(judgeHealth({}, facts).healthy) << judgeHealth({}, facts).text();
  facts.end_tilt = 0.55;
  const HealthVerdict tilted = judgeHealth({}, facts);
  EXPECT_FALSE(tilted.healthy);
  EXPECT_NE(tilted.problems.find("the base ended 0.55 rad from its planned attitude"), std::string::npos)
      << tilted.problems;
  // A fall is its own verdict: the attitude at the end of a fall says nothing more.
  facts.fell = true;
  facts.fell_at = 4.5;
  facts.fall_reason = "tipped over";
  const HealthVerdict fell = judgeHealth({}, facts);
  EXPECT_EQ(fell.problems.find("planned attitude"), std::string::npos) << fell.problems;
  EXPECT_NE(fell.problems.find("tipped over"), std::string::npos) << fell.problems;
}
