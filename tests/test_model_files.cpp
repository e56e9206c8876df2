// The shipped MuJoCo models stay consistent with the shipped URDFs.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <dwmpc/model/mjcf_writer.hpp>
#include <fstream>
#include <sstream>

#include "test_helpers.hpp"

using namespace dwmpc;

namespace {

/// The options the shipped MJCFs were generated with (see README.md, "Robot models").
MjcfOptions shippedOptions() {
  MjcfOptions o;
  o.foot_frames = {"FL_foot", "FR_foot", "RL_foot", "RR_foot"};
  o.foot_radius = 0.0265;
  return o;
}

class ModelFiles : public ::testing::TestWithParam<std::string> {};

}  // namespace

mjModel* loadMujoco(const std::string& path) {
  char error[1000] = "";
  mjModel* m = mj_loadXML(path.c_str(), nullptr, error, sizeof(error));
  EXPECT_NE(m, nullptr) << path << ": " << error;
  return m;
}

/// Rotational inertia of body b in its frame, from MuJoCo's principal axes and moments.
Mat3 bodyInertia(const mjModel* m, int b) {
  const Quat q(m->body_iquat[4 * b], m->body_iquat[4 * b + 1], m->body_iquat[4 * b + 2],
               m->body_iquat[4 * b + 3]);
  const Vec3 d(m->body_inertia[3 * b], m->body_inertia[3 * b + 1], m->body_inertia[3 * b + 2]);
  const Mat3 R = q.toRotationMatrix();
  return R * d.asDiagonal() * R.transpose();
}

void expectNear(const double* a, const double* b, int n, double tol, const std::string& what) {
  for (int i = 0; i < n; ++i) EXPECT_NEAR(a[i], b[i], tol) << what << "[" << i << "]";
}

TEST_P(ModelFiles, ShippedMjcfIsTheGeneratedOne) {
  // Compared as MuJoCo compiles them: the text may differ in the last digits between
  // builds (the principal axes come from an eigensolver), the model must not.
  const std::string urdf = test::robotPath(GetParam());
  const std::string shipped = std::string(DWMPC_CONFIG_DIR) + "/robots/" + GetParam() + ".xml";
  const std::string generated = test::writeTemp(GetParam() + ".xml", mjcfFromUrdf(urdf, shippedOptions()));
  mjModel* a = loadMujoco(shipped);
  mjModel* b = loadMujoco(generated);
  ASSERT_TRUE(a && b);
  const std::string hint =
      "regenerate with: dwmpc model mjcf configs/robots/" + GetParam() +
      ".urdf --feet FL_foot,FR_foot,RL_foot,RR_foot --foot-radius 0.0265 -o configs/robots/" + GetParam() +
      ".xml";
  ASSERT_EQ(a->nbody, b->nbody) << hint;
  ASSERT_EQ(a->njnt, b->njnt) << hint;
  ASSERT_EQ(a->nu, b->nu) << hint;
  ASSERT_EQ(a->ngeom, b->ngeom) << hint;
  ASSERT_EQ(a->nsite, b->nsite) << hint;
  for (int i = 0; i < a->nbody; ++i) {
    EXPECT_STREQ(mj_id2name(a, mjOBJ_BODY, i), mj_id2name(b, mjOBJ_BODY, i)) << hint;
    EXPECT_LT((bodyInertia(a, i) - bodyInertia(b, i)).cwiseAbs().maxCoeff(), 1e-15) << hint;
  }
  expectNear(a->body_mass, b->body_mass, a->nbody, 1e-15, "body_mass");
  expectNear(a->body_pos, b->body_pos, 3 * a->nbody, 1e-15, "body_pos");
  expectNear(a->body_quat, b->body_quat, 4 * a->nbody, 1e-15, "body_quat");
  expectNear(a->body_ipos, b->body_ipos, 3 * a->nbody, 1e-15, "body_ipos");
  expectNear(a->jnt_axis, b->jnt_axis, 3 * a->njnt, 1e-15, "jnt_axis");
  expectNear(a->jnt_range, b->jnt_range, 2 * a->njnt, 1e-15, "jnt_range");
  expectNear(a->actuator_ctrlrange, b->actuator_ctrlrange, 2 * a->nu, 1e-15, "actuator_ctrlrange");
  expectNear(a->geom_size, b->geom_size, 3 * a->ngeom, 1e-15, "geom_size");
  expectNear(a->geom_friction, b->geom_friction, 3 * a->ngeom, 1e-15, "geom_friction");
  mj_deleteModel(a);
  mj_deleteModel(b);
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
