// Our dynamics against MuJoCo's on the same robots (the acceptance bounds of
// `dwmpc model check`), including a URDF with real-world quirks and rotated frames.
#include <gtest/gtest.h>

#include <dwmpc/model/mjcf_writer.hpp>
#include <dwmpc/mujoco/mjcf_validation.hpp>
#include <dwmpc/mujoco/model_check.hpp>

#include "test_helpers.hpp"

using namespace dwmpc;

namespace {

void expectPasses(const ModelCheckResult& r) {
  EXPECT_LE(r.mass_matrix, 1e-9);
  EXPECT_LE(r.bias, 1e-9);
  EXPECT_LE(r.jacobian, 1e-9);
  EXPECT_LE(r.kinematics, 1e-9);
  EXPECT_LE(r.step_dx, 1e-5);
  EXPECT_LE(r.step_du, 1e-5);
  EXPECT_TRUE(r.passed());
}

}  // namespace

class ShippedModels : public ::testing::TestWithParam<std::pair<const char*, int>> {};

TEST_P(ShippedModels, Pass1000Samples) {
  ModelCheckOptions o;
  o.samples = 1000;
  const ModelCheckResult r = checkModel(test::robotPath(GetParam().first), {}, o);
  EXPECT_EQ(r.nv, GetParam().second);
  expectPasses(r);
}

INSTANTIATE_TEST_SUITE_P(AgainstMujoco, ShippedModels,
                         ::testing::Values(std::make_pair("quadruped", 18),
                                           std::make_pair("quadruped_arm", 24)));

TEST(AgainstMujoco, QuirkyUrdfWithRotatedFrames) {
  ModelCheckOptions o;
  o.samples = 300;
  const std::string path = std::string(DWMPC_CONFIG_DIR) + "/../tests/data/quirky.urdf";
  const ModelCheckResult r = checkModel(path, {}, o);
  EXPECT_EQ(r.nv, 6 + 4);
  expectPasses(r);
  // The same robot bolted down, and with a joint locked away.
  UrdfOptions fixed;
  fixed.base = BaseChoice::Fixed;
  expectPasses(checkModel(path, fixed, o));
  UrdfOptions locked;
  locked.locked_positions["swivel"] = 0.7;
  const ModelCheckResult rl = checkModel(path, locked, o);
  EXPECT_EQ(rl.nv, 6 + 3);
  expectPasses(rl);
}

TEST(AgainstMujoco, TheCheckFailsWhenABoundIsExceeded) {
  // Round-off alone exceeds a bound of 1e-20: the verdict must follow the bounds.
  ModelCheckOptions o;
  o.samples = 5;
  o.dynamics_bound = 1e-20;
  EXPECT_FALSE(checkModel(test::robotPath("quadruped"), {}, o).passed());
}

TEST(AgainstMujoco, MasslessIntermediateLinkAndUnrealisableInertia) {
  // MuJoCo would reject both as they stand; the check bounds the massless link's mass far
  // below the tolerance and balances the inertia identically on both sides.
  ModelCheckOptions o;
  o.samples = 200;
  const ModelCheckResult r =
      checkModel(std::string(DWMPC_CONFIG_DIR) + "/../tests/data/massless_link.urdf", {}, o);
  EXPECT_EQ(r.nv, 8);
  expectPasses(r);
}

TEST(AgainstMujoco, WrittenMjcfIsAcceptedWhereTheUrdfsInertiaIsNotRealisable) {
  // A placeholder inertia with equal off-diagonals (as Unitree B1's base: principal
  // moments 0, 0, 3e-6) violates A + B >= C; balanced once, the MJCF MuJoCo gets must load.
  const std::string urdf =
      "<robot name=\"r\"><link name=\"base\"><inertial><mass value=\"1e-6\"/>"
      "<inertia ixx=\"1e-6\" ixy=\"1e-6\" ixz=\"1e-6\" iyy=\"1e-6\" iyz=\"1e-6\" "
      "izz=\"1e-6\"/></inertial></link>"
      "<joint name=\"weld\" type=\"fixed\"><parent link=\"base\"/><child link=\"trunk\"/></joint>"
      "<link name=\"trunk\"><inertial><mass value=\"5\"/>"
      "<inertia ixx=\"0.1\" ixy=\"0\" ixz=\"0\" iyy=\"0.2\" iyz=\"0\" izz=\"0.3\"/></inertial></link>"
      "<joint name=\"hinge\" type=\"revolute\"><parent link=\"trunk\"/><child link=\"leg\"/><axis xyz=\"0 1 "
      "0\"/>"
      "<limit lower=\"-1\" upper=\"1\" effort=\"5\" velocity=\"3\"/></joint>"
      "<link name=\"leg\"><inertial><mass value=\"1\"/>"
      "<inertia ixx=\"0.01\" ixy=\"0\" ixz=\"0\" iyy=\"0.01\" iyz=\"0\" "
      "izz=\"0.02\"/></inertial></link></robot>";
  EXPECT_EQ(mujocoRefusal(mjcfFromUrdfString(urdf, "placeholder.urdf", {})), "");
  MjcfOptions unbalanced;
  unbalanced.urdf.balance_inertia = false;
  const std::string refusal = mujocoRefusal(mjcfFromUrdfString(urdf, "placeholder.urdf", unbalanced));
  EXPECT_NE(refusal.find("A + B >= C"), std::string::npos) << refusal;
  EXPECT_NE(refusal.find("(line "), std::string::npos) << refusal;  // the refused element quoted
}
