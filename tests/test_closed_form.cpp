// Hand-computable cases: pendulum, planar two-link arm, free rigid body, vertical slider.
#include <gtest/gtest.h>

#include <dwmpc/algorithms/crba.hpp>
#include <dwmpc/algorithms/forward_dynamics.hpp>
#include <dwmpc/algorithms/kinematics.hpp>
#include <dwmpc/algorithms/rnea.hpp>

#include "test_helpers.hpp"

using namespace dwmpc;

namespace {

constexpr double g = 9.81;

std::string linkXml(const std::string& name, double m, const Vec3& com, const Vec3& diag) {
  char buf[512];
  std::snprintf(
      buf, sizeof(buf),
      "<link name=\"%s\"><inertial><origin xyz=\"%.17g %.17g %.17g\"/><mass value=\"%.17g\"/>"
      "<inertia ixx=\"%.17g\" ixy=\"0\" ixz=\"0\" iyy=\"%.17g\" iyz=\"0\" izz=\"%.17g\"/></inertial></link>",
      name.c_str(), com.x(), com.y(), com.z(), m, diag.x(), diag.y(), diag.z());
  return buf;
}

std::string jointXml(const std::string& name, const std::string& type, const std::string& parent,
                     const std::string& child, const Vec3& xyz, const Vec3& axis) {
  char buf[512];
  std::snprintf(buf, sizeof(buf),
                "<joint name=\"%s\" type=\"%s\"><parent link=\"%s\"/><child link=\"%s\"/>"
                "<origin xyz=\"%.17g %.17g %.17g\"/><axis xyz=\"%g %g %g\"/>"
                "<limit lower=\"-3\" upper=\"3\" effort=\"100\" velocity=\"10\"/></joint>",
                name.c_str(), type.c_str(), parent.c_str(), child.c_str(), xyz.x(), xyz.y(), xyz.z(),
                axis.x(), axis.y(), axis.z());
  return buf;
}

// Two links hanging along -z, rotating about +y; point masses plus Iyy.
struct TwoLink {
  double m1 = 1.3, m2 = 0.7, l1 = 0.6, lc1 = 0.35, lc2 = 0.25, I1 = 0.02, I2 = 0.01;
  RobotModel model() const {
    const std::string xml = "<robot name=\"two_link\"><link name=\"world\"/>" +
                            jointXml("j1", "revolute", "world", "l1", Vec3::Zero(), Vec3::UnitY()) +
                            linkXml("l1", m1, Vec3(0, 0, -lc1), Vec3(0.015, I1, 0.01)) +
                            jointXml("j2", "revolute", "l1", "l2", Vec3(0, 0, -l1), Vec3::UnitY()) +
                            linkXml("l2", m2, Vec3(0, 0, -lc2), Vec3(0.006, I2, 0.005)) + "</robot>";
    return loadUrdfString(xml, "two_link.urdf");
  }
};

}  // namespace

TEST(ClosedForm, Pendulum) {
  const double m = 2.0, lc = 0.4, I = 0.05;
  const RobotModel model =
      loadUrdfString("<robot name=\"p\"><link name=\"world\"/>" +
                         jointXml("hinge", "continuous", "world", "bob", Vec3::Zero(), Vec3::UnitY()) +
                         linkXml("bob", m, Vec3(0, 0, -lc), Vec3(0.1, I, 0.1)) + "</robot>",
                     "pendulum.urdf");
  ASSERT_EQ(model.base, BaseType::Fixed);
  ASSERT_EQ(model.nv, 1);
  RobotData data(model);
  for (double q : {-2.0, -0.3, 0.0, 0.7, 2.5}) {
    VecX qv(1), v(1);
    qv << q;
    v << 1.7;
    EXPECT_NEAR(crba(model, data, qv)(0, 0), I + m * lc * lc, 1e-14);
    EXPECT_NEAR(bias(model, data, qv, v)[0], m * g * lc * std::sin(q), 1e-12);
    // Released from rest: a = -m g lc sin q / (I + m lc^2).
    const VecX a = forwardDynamics(model, data, qv, VecX::Zero(1), VecX::Zero(1));
    EXPECT_NEAR(a[0], -m * g * lc * std::sin(q) / (I + m * lc * lc), 1e-12);
  }
}

TEST(ClosedForm, TwoLinkArm) {
  const TwoLink p;
  const RobotModel model = p.model();
  RobotData data(model);
  std::mt19937 rng(11);
  for (int s = 0; s < 20; ++s) {
    const VecX q = test::randomVector(rng, 2), v = test::randomVector(rng, 2);
    const double c2 = std::cos(q[1]), s2 = std::sin(q[1]);
    Eigen::Matrix2d M;
    M(0, 0) =
        p.I1 + p.I2 + p.m1 * p.lc1 * p.lc1 + p.m2 * (p.l1 * p.l1 + p.lc2 * p.lc2 + 2 * p.l1 * p.lc2 * c2);
    M(0, 1) = M(1, 0) = p.I2 + p.m2 * (p.lc2 * p.lc2 + p.l1 * p.lc2 * c2);
    M(1, 1) = p.I2 + p.m2 * p.lc2 * p.lc2;
    const double h = p.m2 * p.l1 * p.lc2 * s2;
    Eigen::Vector2d b;
    b[0] =
        -h * (2 * v[0] * v[1] + v[1] * v[1]) +
        g * (p.m1 * p.lc1 * std::sin(q[0]) + p.m2 * (p.l1 * std::sin(q[0]) + p.lc2 * std::sin(q[0] + q[1])));
    b[1] = h * v[0] * v[0] + g * p.m2 * p.lc2 * std::sin(q[0] + q[1]);
    EXPECT_LT((crba(model, data, q) - M).cwiseAbs().maxCoeff(), 1e-14);
    EXPECT_LT((bias(model, data, q, v) - b).cwiseAbs().maxCoeff(), 1e-12);
    // Forward kinematics of the elbow.
    forwardKinematics(model, data, q);
    const Vec3 elbow = framePlacement(model, data, model.frameId("l2")).p;
    EXPECT_LT((elbow - Vec3(-p.l1 * std::sin(q[0]), 0, -p.l1 * std::cos(q[0]))).norm(), 1e-15);
  }
}

TEST(ClosedForm, FreeRigidBody) {
  const double m = 3.0;
  const Vec3 c(0.1, -0.05, 0.2), I(0.02, 0.03, 0.04);
  const RobotModel model =
      loadUrdfString("<robot name=\"b\">" + linkXml("box", m, c, I) + "</robot>", "box.urdf");
  ASSERT_EQ(model.base, BaseType::Floating);
  ASSERT_EQ(model.nq, 7);
  ASSERT_EQ(model.nv, 6);
  RobotData data(model);
  std::mt19937 rng(12);
  for (int s = 0; s < 20; ++s) {
    const VecX q = model.randomConfiguration(rng);
    const VecX v = test::randomVector(rng, 6);
    const Mat3 R = Quat(q[3], q[4], q[5], q[6]).toRotationMatrix();
    const Mat3 C = skew(c);
    const Mat3 Ic = I.asDiagonal();
    // Linear velocity of the body origin in world, angular velocity in the body frame:
    // v_com = v + R (w x c), so M = [m, -m R C; m C^T R^T, Ic - m C C].
    MatX M(6, 6);
    M << m * Mat3::Identity(), -m * R * C, m * C * R.transpose(), Ic - m * C * C;
    EXPECT_LT((crba(model, data, q) - M).cwiseAbs().maxCoeff(), 1e-13);
    // Newton-Euler with a_c = R (w x (w x c)) at zero acceleration: F = m (a_c - g).
    const Vec3 w = v.tail<3>();
    VecX b(6);
    b.head<3>() = m * (Vec3(0, 0, g) + R * w.cross(w.cross(c)));
    // Euler about the centre of mass, moved to the body origin: n_o = n_c + c x R^T F.
    b.tail<3>() =
        w.cross(Ic * w) + m * c.cross(w.cross(w.cross(c))) + m * c.cross(R.transpose() * Vec3(0, 0, g));
    EXPECT_LT((bias(model, data, q, v) - b).cwiseAbs().maxCoeff(), 1e-12) << "sample " << s;
  }
}

TEST(ClosedForm, VerticalSlider) {
  const double m = 1.5;
  const RobotModel model =
      loadUrdfString("<robot name=\"s\"><link name=\"world\"/>" +
                         jointXml("slide", "prismatic", "world", "cart", Vec3::Zero(), Vec3::UnitZ()) +
                         linkXml("cart", m, Vec3(0.1, 0, 0), Vec3(0.01, 0.01, 0.01)) + "</robot>",
                     "slider.urdf");
  RobotData data(model);
  VecX q(1), v(1);
  q << 0.3;
  v << -2.0;
  EXPECT_NEAR(crba(model, data, q)(0, 0), m, 1e-15);
  EXPECT_NEAR(bias(model, data, q, v)[0], m * g, 1e-13);
  forwardKinematics(model, data, q);
  EXPECT_NEAR(framePlacement(model, data, model.frameId("cart")).p.z(), 0.3, 1e-15);
}

TEST(ClosedForm, CenterOfMassAndTotalMass) {
  const TwoLink p;
  const RobotModel model = p.model();
  RobotData data(model);
  VecX q(2);
  q << 0.4, -0.9;
  const CenterOfMass com = centerOfMass(model, data, q);
  EXPECT_NEAR(com.mass, p.m1 + p.m2, 1e-15);
  EXPECT_NEAR(model.totalMass(), p.m1 + p.m2, 1e-15);
  const Vec3 c1(-p.lc1 * std::sin(q[0]), 0, -p.lc1 * std::cos(q[0]));
  const Vec3 c2(-p.l1 * std::sin(q[0]) - p.lc2 * std::sin(q[0] + q[1]), 0,
                -p.l1 * std::cos(q[0]) - p.lc2 * std::cos(q[0] + q[1]));
  EXPECT_LT((com.position - (p.m1 * c1 + p.m2 * c2) / (p.m1 + p.m2)).norm(), 1e-15);
}
