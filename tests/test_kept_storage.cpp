// Kept storage reads and writes as the Eigen matrix it replaces, keeps its largest size,
// and computes the same bits (its Map is aligned as a Matrix is).
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <dwmpc/util/kept_storage.hpp>
#include <vector>

using dwmpc::KeptMatrix;
using dwmpc::KeptVector;

TEST(KeptStorage, AssignsAndResizesAsAMatrix) {
  const Eigen::MatrixXd a = Eigen::MatrixXd::Random(5, 3);
  KeptMatrix k = a;
  EXPECT_EQ(k.rows(), 5);
  EXPECT_EQ(k.cols(), 3);
  EXPECT_EQ(Eigen::MatrixXd(k), a);
  k = a.topRows(2) * 2.0;
  EXPECT_EQ(k.rows(), 2);
  EXPECT_EQ(Eigen::MatrixXd(k), a.topRows(2) * 2.0);
  EXPECT_EQ(k.capacity(), 15);  // shrinking keeps the storage
  k.setZero(4, 4);
  EXPECT_EQ(k.capacity(), 16);
  EXPECT_EQ(k.norm(), 0.0);
  KeptVector v;
  EXPECT_EQ(v.size(), 0);
  v.setConstant(3, 2.5);
  EXPECT_EQ(v.sum(), 7.5);
  v.resize(1);
  EXPECT_EQ(v.size(), 1);
  EXPECT_EQ(v.capacity(), 3);
}

TEST(KeptStorage, NoAliasAssignmentResizes) {
  const Eigen::MatrixXd a = Eigen::MatrixXd::Random(6, 4), b = Eigen::MatrixXd::Random(4, 7);
  KeptMatrix k(2, 2);
  k.noalias() = a * b;
  ASSERT_EQ(k.rows(), 6);
  ASSERT_EQ(k.cols(), 7);
  Eigen::MatrixXd m;
  m.noalias() = a * b;
  EXPECT_EQ(Eigen::MatrixXd(k), m);
  k.noalias() -= a * b;
  EXPECT_EQ(k.norm(), 0.0);
}

TEST(KeptStorage, CopiesMovesAndSwapsTheirContents) {
  const Eigen::VectorXd x = Eigen::VectorXd::Random(8), y = Eigen::VectorXd::Random(3);
  KeptVector a = x, b = y;
  KeptVector c = a;  // a copy has its own storage
  c[0] += 1.0;
  EXPECT_EQ(Eigen::VectorXd(a), x);
  swap(a, b);
  EXPECT_EQ(Eigen::VectorXd(a), y);
  EXPECT_EQ(Eigen::VectorXd(b), x);
  KeptVector d = std::move(b);
  EXPECT_EQ(Eigen::VectorXd(d), x);
  // In a growing std::vector the elements move: their views follow their storage.
  std::vector<KeptVector> many;
  for (int i = 0; i < 40; ++i) many.emplace_back(Eigen::VectorXd::Constant(i + 1, i));
  for (int i = 0; i < 40; ++i) {
    ASSERT_EQ(many[i].size(), i + 1);
    EXPECT_EQ(many[i].sum(), double(i) * (i + 1));
  }
}

TEST(KeptStorage, ComputesTheSameBitsAsAMatrix) {
  // The sqp backend moved from Matrix to Kept storage with its results unchanged to the
  // last digit: products, reductions and factorisations take the same kernels.
  const Eigen::MatrixXd j = Eigen::MatrixXd::Random(37, 23);
  const Eigen::MatrixXd h = j.transpose() * j + Eigen::MatrixXd::Identity(23, 23);
  const Eigen::VectorXd g = Eigen::VectorXd::Random(23);
  KeptMatrix kh = Eigen::MatrixXd::Random(50, 50);  // larger first: the storage is reused
  kh = h;
  KeptVector kg = g;
  Eigen::MatrixXd lh = h;
  Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>> matrix_factor(lh);
  Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>> kept_factor(kh);
  Eigen::VectorXd x = g, kx = kg;
  matrix_factor.solveInPlace(x);
  kept_factor.solveInPlace(kx);
  EXPECT_EQ(x, kx);
  EXPECT_EQ(g.dot(h * g), kg.dot(KeptMatrix(h) * kg));
  EXPECT_EQ(g.cwiseAbs().maxCoeff(), kg.cwiseAbs().maxCoeff());
}
