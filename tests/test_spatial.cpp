#include <gtest/gtest.h>

#include <dwmpc/model/spatial.hpp>

#include "test_helpers.hpp"

using namespace dwmpc;

TEST(Spatial, ExpLogRoundTrip) {
  std::mt19937 rng(3);
  for (int i = 0; i < 100; ++i) {
    const Vec3 w = test::randomVector(rng, 3);
    if (w.norm() >= M_PI) continue;
    EXPECT_LT((logSO3(expSO3(w)) - w).norm(), 1e-12);
  }
  EXPECT_LT((expSO3(Vec3(0, 0, M_PI / 2)) * Vec3::UnitX() - Vec3::UnitY()).norm(), 1e-15);
}

TEST(Spatial, RightJacobianMatchesFiniteDifferences) {
  std::mt19937 rng(4);
  for (int i = 0; i < 20; ++i) {
    const Vec3 w = test::randomVector(rng, 3);
    const Mat3 R = expSO3(w);
    // exp(w + dw) = exp(w) exp(Jr dw): columns of Jr from log(R^T exp(w + h e_k)) / h.
    Mat3 fd;
    const double h = 1e-6;
    for (int k = 0; k < 3; ++k) {
      const Vec3 e = Vec3::Unit(k) * h;
      fd.col(k) = (logSO3(R.transpose() * expSO3(w + e)) - logSO3(R.transpose() * expSO3(w - e))) / (2 * h);
    }
    EXPECT_LT((rightJacobianSO3(w) - fd).cwiseAbs().maxCoeff(), 1e-8);
  }
  EXPECT_LT((rightJacobianSO3(Vec3::Zero()) - Mat3::Identity()).norm(), 1e-15);
}

TEST(Spatial, RightJacobianInverse) {
  std::mt19937 rng(6);
  for (int i = 0; i < 20; ++i) {
    const Vec3 w = test::randomVector(rng, 3);
    EXPECT_LT((rightJacobianInverseSO3(w) * rightJacobianSO3(w) - Mat3::Identity()).cwiseAbs().maxCoeff(),
              1e-12);
  }
  const Vec3 tiny(1e-7, -2e-7, 3e-8);
  EXPECT_LT((rightJacobianInverseSO3(tiny) * rightJacobianSO3(tiny) - Mat3::Identity()).cwiseAbs().maxCoeff(),
            1e-13);
}

TEST(Spatial, CrossProductsAreDual) {
  // m . (s x* f) = -(s x m) . f: the identity the derivatives rely on.
  std::mt19937 rng(5);
  for (int i = 0; i < 20; ++i) {
    const Vec6 s = test::randomVector(rng, 6), m = test::randomVector(rng, 6), f = test::randomVector(rng, 6);
    EXPECT_NEAR(m.dot(forceCross(s, f)), -motionCross(s, m).dot(f), 1e-12);
  }
}

TEST(Spatial, InertiaOfPointMassGivesMomentum) {
  // A point mass at c moving with twist (v at origin, w): momentum m (v + w x c), moment c x p.
  const double m = 2.0;
  const Vec3 c(0.3, -0.2, 0.5), v(1, 2, 3), w(-1, 0.5, 2);
  Vec6 twist;
  twist << v, w;
  const Vec6 h = spatialInertia(m, c, Mat3::Zero()) * twist;
  const Vec3 p = m * (v + w.cross(c));
  EXPECT_LT((h.head<3>() - p).norm(), 1e-14);
  EXPECT_LT((h.tail<3>() - c.cross(p)).norm(), 1e-14);
}
