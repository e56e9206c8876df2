// The small dense kernels against Eigen's general-purpose ones.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <dwmpc/util/small_dense.hpp>
#include <random>

namespace dwmpc {
namespace {

Eigen::MatrixXd randomSpd(std::mt19937& rng, int n) {
  std::normal_distribution<double> normal;
  Eigen::MatrixXd B(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) B(i, j) = normal(rng);
  return B * B.transpose() + 0.1 * Eigen::MatrixXd::Identity(n, n);
}

TEST(SmallDense, CholeskyInverseMatchesEigensForEverySize) {
  std::mt19937 rng(7);
  for (int n = 1; n <= 30; ++n) {
    Eigen::MatrixXd L = Eigen::MatrixXd::Constant(n, n, 3.0), Ainv(n, n);
    for (int round = 0; round < 2; ++round) {  // the scratch holds the last call's numbers
      const Eigen::MatrixXd A = randomSpd(rng, n);
      ASSERT_TRUE(choleskyInverse(A, L, Ainv)) << "n = " << n;
      const Eigen::MatrixXd expected = A.llt().solve(Eigen::MatrixXd::Identity(n, n));
      EXPECT_LT((Ainv - expected).norm(), 1e-9 * expected.norm()) << "n = " << n;
      EXPECT_LT((A * Ainv - Eigen::MatrixXd::Identity(n, n)).norm(), 1e-8 * A.norm() * Ainv.norm());
      EXPECT_EQ(Ainv, Ainv.transpose()) << "n = " << n;
    }
  }
}

TEST(SmallDense, CholeskyInverseRefusesMatricesThatAreNotPositiveDefinite) {
  Eigen::MatrixXd L(3, 3), Ainv(3, 3);
  Eigen::MatrixXd indefinite = Eigen::MatrixXd::Identity(3, 3);
  indefinite(2, 2) = -1.0;
  EXPECT_FALSE(choleskyInverse(indefinite, L, Ainv));
  EXPECT_FALSE(choleskyInverse(Eigen::MatrixXd::Zero(3, 3), L, Ainv));
  Eigen::MatrixXd nan = Eigen::MatrixXd::Identity(3, 3);
  nan(1, 1) = std::nan("");
  EXPECT_FALSE(choleskyInverse(nan, L, Ainv));
}

}  // namespace
}  // namespace dwmpc
