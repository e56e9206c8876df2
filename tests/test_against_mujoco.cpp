// Our dynamics against MuJoCo's on the same robots (the acceptance bounds of
// `dwmpc model check`), including a URDF with real-world quirks and rotated frames.
#include <gtest/gtest.h>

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
