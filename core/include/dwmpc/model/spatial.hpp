#pragma once
// Spatial algebra in the world frame. Convention: a motion vector is (linear; angular)
// with the linear part being the velocity of the point at the world origin; a force
// vector is (force; moment about the world origin). This is the convention in which the
// dynamics derivatives in rnea_derivatives.cpp take their simplest form.

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace dwmpc {

using Vec3 = Eigen::Vector3d;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat3 = Eigen::Matrix3d;
using Mat6 = Eigen::Matrix<double, 6, 6>;
using VecX = Eigen::VectorXd;
using MatX = Eigen::MatrixXd;
using Quat = Eigen::Quaterniond;

inline Mat3 skew(const Vec3& w) {
  Mat3 S;
  S << 0, -w.z(), w.y(), w.z(), 0, -w.x(), -w.y(), w.x(), 0;
  return S;
}

/// Rigid transform mapping child coordinates to parent coordinates: x_p = R x_c + p.
struct Transform {
  Mat3 R = Mat3::Identity();
  Vec3 p = Vec3::Zero();

  Transform operator*(const Transform& other) const { return {R * other.R, p + R * other.p}; }
  Vec3 act(const Vec3& x) const { return R * x + p; }
  Transform inverse() const { return {R.transpose(), -R.transpose() * p}; }
};

/// Motion cross product m1 x m2 (the Lie bracket of twists).
inline Vec6 motionCross(const Vec6& m1, const Vec6& m2) {
  Vec6 r;
  r.head<3>() = m1.tail<3>().cross(m2.head<3>()) + m1.head<3>().cross(m2.tail<3>());
  r.tail<3>() = m1.tail<3>().cross(m2.tail<3>());
  return r;
}

/// Force cross product m x* f (the dual action of a twist on a wrench).
inline Vec6 forceCross(const Vec6& m, const Vec6& f) {
  Vec6 r;
  r.head<3>() = m.tail<3>().cross(f.head<3>());
  r.tail<3>() = m.tail<3>().cross(f.tail<3>()) + m.head<3>().cross(f.head<3>());
  return r;
}

/// Linear velocity of the world point x moving with the twist m.
inline Vec3 pointVelocity(const Vec6& m, const Vec3& x) { return m.head<3>() + m.tail<3>().cross(x); }

/// Wrench about the world origin of a pure force f applied at the world point x.
inline Vec6 pointForce(const Vec3& f, const Vec3& x) {
  Vec6 w;
  w.head<3>() = f;
  w.tail<3>() = x.cross(f);
  return w;
}

/// Spatial inertia (6x6, world frame) of a body of mass m with centre of mass c and
/// rotational inertia Ic about the centre of mass, all in world coordinates.
inline Mat6 spatialInertia(double m, const Vec3& c, const Mat3& Ic) {
  const Mat3 C = skew(c);
  Mat6 I;
  I.topLeftCorner<3, 3>() = m * Mat3::Identity();
  I.topRightCorner<3, 3>() = -m * C;
  I.bottomLeftCorner<3, 3>() = m * C;
  I.bottomRightCorner<3, 3>() = Ic - m * C * C;
  return I;
}

/// SO(3) exponential map.
inline Mat3 expSO3(const Vec3& w) {
  const double th = w.norm();
  if (th < 1e-12) return Mat3::Identity() + skew(w);
  return Eigen::AngleAxisd(th, w / th).toRotationMatrix();
}

/// SO(3) logarithm.
inline Vec3 logSO3(const Mat3& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.angle() * aa.axis();
}

/// Right Jacobian of SO(3): exp(w + dw) = exp(w) exp(Jr(w) dw) to first order.
inline Mat3 rightJacobianSO3(const Vec3& w) {
  const double th2 = w.squaredNorm();
  const Mat3 W = skew(w);
  if (th2 < 1e-10) return Mat3::Identity() - 0.5 * W + W * W / 6.0;
  const double th = std::sqrt(th2);
  return Mat3::Identity() - (1.0 - std::cos(th)) / th2 * W + (th - std::sin(th)) / (th2 * th) * W * W;
}

/// Inverse of the right Jacobian: log(exp(w) exp(dw)) = w + JrInv(w) dw to first order.
inline Mat3 rightJacobianInverseSO3(const Vec3& w) {
  const double th2 = w.squaredNorm();
  const Mat3 W = skew(w);
  if (th2 < 1e-10) return Mat3::Identity() + 0.5 * W + W * W / 12.0;
  const double th = std::sqrt(th2);
  return Mat3::Identity() + 0.5 * W + (1.0 / th2 - (1.0 + std::cos(th)) / (2.0 * th * std::sin(th))) * W * W;
}

}  // namespace dwmpc
