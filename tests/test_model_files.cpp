// The shipped MuJoCo models stay consistent with the shipped URDFs.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <dwmpc/model/mjcf_writer.hpp>
#include <fstream>
#include <sstream>

#include "test_helpers.hpp"

using namespace dwmpc;

namespace {

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The options the shipped MJCFs were generated with (see README.md, "Robot models").
MjcfOptions shippedOptions() {
  MjcfOptions o;
  o.foot_frames = {"FL_foot", "FR_foot", "RL_foot", "RR_foot"};
  o.foot_radius = 0.0265;
  return o;
}

class ModelFiles : public ::testing::TestWithParam<std::string> {};

}  // namespace

TEST_P(ModelFiles, ShippedMjcfIsTheGeneratedOne) {
  const std::string urdf = test::robotPath(GetParam());
  const std::string shipped = std::string(DWMPC_CONFIG_DIR) + "/robots/" + GetParam() + ".xml";
  // The generator records the path it was given; compare from the same relative path.
  std::string generated = mjcfFromUrdf(urdf, shippedOptions());
  const std::string rel = "configs/robots/" + GetParam() + ".urdf";
  generated.replace(generated.find(urdf), urdf.size(), rel);
  EXPECT_EQ(generated, readFile(shipped))
      << "regenerate with: dwmpc model mjcf " << rel
      << " --feet FL_foot,FR_foot,RL_foot,RR_foot --foot-radius 0.0265 -o "
      << "configs/robots/" << GetParam() << ".xml";
}

TEST_P(ModelFiles, MujocoLoadsItWithMotorsFeetAndTheUrdfMass) {
  const std::string shipped = std::string(DWMPC_CONFIG_DIR) + "/robots/" + GetParam() + ".xml";
  char error[1000] = "";
  mjModel* m = mj_loadXML(shipped.c_str(), nullptr, error, sizeof(error));
  ASSERT_NE(m, nullptr) << error;
  const RobotModel model = loadUrdf(test::robotPath(GetParam()));
  EXPECT_EQ(m->nu, model.nj);
  EXPECT_EQ(m->nq, model.nq);
  EXPECT_EQ(m->jnt_type[0], mjJNT_FREE);
  double mass = 0;
  for (int b = 0; b < m->nbody; ++b) mass += m->body_mass[b];
  EXPECT_NEAR(mass, model.totalMass(), 1e-12);
  for (int a = 0; a < m->nu; ++a) {
    const int j = model.jointIndex(mj_id2name(m, mjOBJ_ACTUATOR, a));
    EXPECT_TRUE(m->actuator_ctrllimited[a]);
    EXPECT_DOUBLE_EQ(m->actuator_ctrlrange[2 * a + 1], model.bodies[j + 1].effort);
    EXPECT_DOUBLE_EQ(m->actuator_ctrlrange[2 * a], -model.bodies[j + 1].effort);
  }
  for (const char* foot : {"FL_foot", "FR_foot", "RL_foot", "RR_foot"}) {
    const int g = mj_name2id(m, mjOBJ_GEOM, foot);
    ASSERT_GE(g, 0) << foot;
    EXPECT_DOUBLE_EQ(m->geom_size[3 * g], 0.0265);
  }
  mj_deleteModel(m);
}

INSTANTIATE_TEST_SUITE_P(Shipped, ModelFiles, ::testing::Values("quadruped", "quadruped_arm"));
