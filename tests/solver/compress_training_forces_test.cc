#include "symmat/solver/compress_training_forces.h"

#include <gtest/gtest.h>

namespace symmat {
namespace {

// sum_i w_i |A f_i|^2 for a linear map A standing in for W^{1/2} S K(s)^{-1}.
double Energy(const Eigen::MatrixXd& A, const Eigen::MatrixXd& F, const Eigen::VectorXd& w) {
  return (A * F * w.cwiseSqrt().asDiagonal()).squaredNorm();
}

struct Problem {
  Eigen::MatrixXd A1 = Eigen::MatrixXd::Random(15, 30);  // the response map at s = 1
  Eigen::MatrixXd F = Eigen::MatrixXd::Random(30, 8);
  Eigen::VectorXd w = Eigen::VectorXd::Random(8).cwiseAbs() + Eigen::VectorXd::Constant(8, 0.1);
  Eigen::MatrixXd Responses() const { return A1 * F * w.cwiseSqrt().asDiagonal(); }
};

TEST(CompressTrainingForces, AtToleranceZeroIsAnExactRotationForEveryResponseMap) {
  Problem p;
  Eigen::MatrixXd F = p.F;
  Eigen::VectorXd w = p.w;
  const ForceCompression info = CompressTrainingForces(p.Responses(), 0.0, &F, &w);
  EXPECT_EQ(info.num_before, 8);
  EXPECT_EQ(info.num_after, 8);
  EXPECT_NEAR(info.kept_share, 1.0, 1e-12);
  EXPECT_TRUE(w.isOnes());
  // The same energy under other maps (other s), not only the one it was computed with.
  for (int trial = 0; trial < 3; ++trial) {
    const Eigen::MatrixXd A = Eigen::MatrixXd::Random(12, 30);
    EXPECT_NEAR(Energy(A, F, w), Energy(A, p.F, p.w), 1e-10 * Energy(A, p.F, p.w));
  }
}

TEST(CompressTrainingForces, KeepsTheFewestDirectionsThatCarryTheShare) {
  Problem p;
  // Make F(1) sit in two directions: the response map sees mostly two force combinations.
  Eigen::MatrixXd basis = Eigen::MatrixXd::Random(30, 2);
  p.A1 =
      Eigen::MatrixXd::Random(15, 2) * basis.transpose() + 1e-4 * Eigen::MatrixXd::Random(15, 30);
  const double total = Energy(p.A1, p.F, p.w);
  for (const double tolerance : {1e-2, 1e-6}) {
    Eigen::MatrixXd F = p.F;
    Eigen::VectorXd w = p.w;
    const ForceCompression info = CompressTrainingForces(p.Responses(), tolerance, &F, &w);
    SCOPED_TRACE(tolerance);
    EXPECT_EQ(F.cols(), info.num_after);
    EXPECT_GE(info.kept_share, 1 - tolerance);
    EXPECT_NEAR(Energy(p.A1, F, w), info.kept_share * total, 1e-10 * total);
    // One direction fewer would not carry the share.
    Eigen::MatrixXd F_fewer = F.leftCols(info.num_after - 1);
    EXPECT_LT(Energy(p.A1, F_fewer, Eigen::VectorXd::Ones(info.num_after - 1)),
              (1 - tolerance) * total);
  }
  Eigen::MatrixXd F = p.F;
  Eigen::VectorXd w = p.w;
  EXPECT_LE(CompressTrainingForces(p.Responses(), 1e-2, &F, &w).num_after, 2);
}

TEST(CompressTrainingForces, TheLeftOutDirectionsCompleteTheEnergyAtEveryResponseMap) {
  Problem p;
  Eigen::MatrixXd F = p.F, left_out;
  Eigen::VectorXd w = p.w;
  const ForceCompression info = CompressTrainingForces(p.Responses(), 0.3, &F, &w, &left_out);
  ASSERT_LT(info.num_after, 8);
  EXPECT_EQ(left_out.rows(), 30);
  EXPECT_EQ(left_out.cols(), 8 - info.num_after);
  const Eigen::VectorXd ones = Eigen::VectorXd::Ones(left_out.cols());
  // At s = 1 they carry what the kept ones do not.
  const double total = Energy(p.A1, p.F, p.w);
  EXPECT_NEAR(Energy(p.A1, left_out, ones), (1 - info.kept_share) * total, 1e-10 * total);
  // Under other maps (other s) kept + left out is still the whole energy.
  for (int trial = 0; trial < 3; ++trial) {
    const Eigen::MatrixXd A = Eigen::MatrixXd::Random(12, 30);
    const double whole = Energy(A, p.F, p.w);
    EXPECT_NEAR(Energy(A, F, w) + Energy(A, left_out, ones), whole, 1e-10 * whole);
  }
}

}  // namespace
}  // namespace symmat
