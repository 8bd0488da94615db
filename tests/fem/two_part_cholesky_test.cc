// SparseCholesky's factorization in two parts (TwoPartCholesky): on bars whose elimination
// tree splits below a cross-section, and on a bar clamped in the middle, whose two halves
// share nothing (no top block at all). 40 right-hand sides reach Eigen's blocked products. The
// parts run on two threads only with a one-thread BLAS, as the binaries set it (--blas_threads).
#include <glog/logging.h>
#include <gtest/gtest.h>
#include <omp.h>

#include <Eigen/Cholesky>
#include <cstdlib>
#include <string>

#include "symmat/fem/blas_threads.h"
#include "symmat/fem/sparse_cholesky.h"
#include "tests/support/test_meshes.h"
#include "tests/support/test_stiffness.h"

namespace symmat {
namespace {

// A jittered bar of cells x 3 x 3 cells along x, 8 long, with random element scales, its nodes
// in fixed clamped.
Eigen::SparseMatrix<double> BarStiffness(const std::string& fixed, unsigned seed, int cells = 40) {
  TetMesh mesh = testing::MakeBoxMesh({0, 0, 0}, {8, 1, 1}, cells, 3, 3);
  testing::JitterNodes(&mesh, 0.03, seed);
  return testing::RandomlyScaledStiffness(mesh, fixed, seed);
}

const char kFixedAtOneEnd[] = "box:-1,-1,-1,0.05,2,2";
const char kFixedInTheMiddle[] = "box:3.9,-1,-1,4.1,2,2";

SparseCholesky::Options TwoParts() {
  SparseCholesky::Options options;
  options.min_flops_for_two_parts = 0.0;
  options.two_part_solve_columns = 0.0;  // split wherever the factorization gains
  return options;
}

Eigen::LLT<Eigen::MatrixXd> DenseLLT(const Eigen::SparseMatrix<double>& lower) {
  return Eigen::MatrixXd(Eigen::SparseMatrix<double>(lower.selfadjointView<Eigen::Lower>())).llt();
}

double RelativeError(const Eigen::MatrixXd& X, const Eigen::MatrixXd& reference) {
  return (X - reference).norm() / reference.norm();
}

TEST(TwoPartCholesky, SolvesLikeDenseLLTWithAndWithoutATopBlock) {
  SetBlasThreads(1);
  for (const char* fixed : {kFixedAtOneEnd, kFixedInTheMiddle}) {
    SCOPED_TRACE(fixed);
    const Eigen::SparseMatrix<double> K = BarStiffness(fixed, 3);
    SparseCholesky cholesky(TwoParts());
    std::string error;
    ASSERT_TRUE(cholesky.Analyze(K, &error)) << error;
    ASSERT_TRUE(cholesky.factors_in_two_parts());
    EXPECT_EQ(cholesky.ordering(), "METIS");
    EXPECT_GE(cholesky.factor_nnz(), K.nonZeros());
    ASSERT_TRUE(cholesky.Factorize(K, &error)) << error;
    const Eigen::LLT<Eigen::MatrixXd> dense = DenseLLT(K);
    for (const int columns : {1, 7, 21, 40}) {
      std::srand(columns);
      const Eigen::MatrixXd B = Eigen::MatrixXd::Random(K.rows(), columns);
      Eigen::MatrixXd X;
      ASSERT_TRUE(cholesky.Solve(B, &X, &error)) << error;
      EXPECT_LT(RelativeError(X, dense.solve(B)), 1e-10) << columns << " columns";
    }
  }
}

TEST(TwoPartCholesky, AgreesWithOnePartAndRefactorizes) {
  const Eigen::SparseMatrix<double> K = BarStiffness(kFixedAtOneEnd, 4);
  const Eigen::SparseMatrix<double> K3 = 3.0 * K;
  SparseCholesky::Options one_part_options;
  one_part_options.two_parts = false;
  SparseCholesky two_parts(TwoParts()), one_part(one_part_options);
  std::string error;
  ASSERT_TRUE(two_parts.Analyze(K, &error) && two_parts.Factorize(K, &error)) << error;
  ASSERT_TRUE(one_part.Analyze(K, &error) && one_part.Factorize(K, &error)) << error;
  EXPECT_TRUE(two_parts.factors_in_two_parts());
  EXPECT_FALSE(one_part.factors_in_two_parts());
  const Eigen::MatrixXd B = Eigen::MatrixXd::Ones(K.rows(), 3);
  Eigen::MatrixXd X2, X1, X3;
  ASSERT_TRUE(two_parts.Solve(B, &X2, &error)) << error;
  ASSERT_TRUE(one_part.Solve(B, &X1, &error)) << error;
  EXPECT_LT(RelativeError(X2, X1), 1e-10);
  ASSERT_TRUE(two_parts.Factorize(K3, &error)) << error;
  ASSERT_TRUE(two_parts.Solve(B, &X3, &error)) << error;
  EXPECT_LT(RelativeError(3.0 * X3, X2), 1e-11);
}

TEST(TwoPartCholesky, GivesTheSameBitsOnOneThreadOrTwoAndInsideAParallelRegion) {
  const Eigen::SparseMatrix<double> K = BarStiffness(kFixedAtOneEnd, 5);
  SetBlasThreads(1);
  std::srand(6);
  const Eigen::MatrixXd B = Eigen::MatrixXd::Random(K.rows(), 21);
  const int max_threads = omp_get_max_threads();
  Eigen::MatrixXd X[3];
  for (int run = 0; run < 3; ++run) {
    omp_set_num_threads(run == 0 ? 1 : 2);
    SparseCholesky cholesky(TwoParts());
    std::string error;
    bool ok = false;
    if (run < 2) {
      ok = cholesky.Analyze(K, &error) && cholesky.Factorize(K, &error) &&
           cholesky.Solve(B, &X[run], &error);
    } else {
#pragma omp parallel num_threads(2)
      {
#pragma omp single
        ok = cholesky.Analyze(K, &error) && cholesky.Factorize(K, &error) &&
             cholesky.Solve(B, &X[run], &error);
      }
    }
    ASSERT_TRUE(ok) << error;
  }
  omp_set_num_threads(max_threads);
  EXPECT_EQ(X[0], X[1]);
  EXPECT_EQ(X[0], X[2]);
}

TEST(TwoPartCholesky, KeepsTheCallersOpenMpSettings) {
  SetBlasThreads(1);
  const Eigen::SparseMatrix<double> K = BarStiffness(kFixedAtOneEnd, 7);
  const int max_active_levels = omp_get_max_active_levels();
  omp_set_max_active_levels(2);
  SparseCholesky cholesky(TwoParts());
  std::string error;
  Eigen::MatrixXd X;
  ASSERT_TRUE(cholesky.Analyze(K, &error) && cholesky.Factorize(K, &error) &&
              cholesky.Solve(Eigen::MatrixXd::Ones(K.rows(), 2), &X, &error))
      << error;
  EXPECT_EQ(omp_get_max_active_levels(), 2);
  omp_set_max_active_levels(max_active_levels);
}

// Wherever a negated diagonal entry lies (in either part or in the top block), the pivots
// before it in the fill-reducing order are those of the positive definite matrix: the
// factorization breaks down there, and the message names the entry's input row.
TEST(TwoPartCholesky, AnIndefiniteMatrixIsReportedWithItsInputRow) {
  SetBlasThreads(1);
  for (const char* fixed : {kFixedAtOneEnd, kFixedInTheMiddle}) {
    SCOPED_TRACE(fixed);
    Eigen::SparseMatrix<double> K = BarStiffness(fixed, 8);
    SparseCholesky cholesky(TwoParts());
    std::string error;
    ASSERT_TRUE(cholesky.Analyze(K, &error)) << error;
    ASSERT_TRUE(cholesky.factors_in_two_parts());
    for (int row = 0; row < K.rows(); row += 5) {
      K.coeffRef(row, row) = -K.coeff(row, row);
      EXPECT_FALSE(cholesky.Factorize(K, &error)) << "row " << row;
      EXPECT_FALSE(cholesky.is_factorized());
      EXPECT_NE(error.find("(input row/column " + std::to_string(row) + ")"), std::string::npos)
          << error;
      K.coeffRef(row, row) = -K.coeff(row, row);
    }
    ASSERT_TRUE(cholesky.Factorize(K, &error)) << error;
    Eigen::MatrixXd X;
    EXPECT_TRUE(cholesky.Solve(Eigen::VectorXd::Ones(K.rows()), &X, &error)) << error;
  }
}

TEST(TwoPartCholesky, SmallFactorizationsStayInOnePartByDefault) {
  const Eigen::SparseMatrix<double> K = BarStiffness(kFixedAtOneEnd, 9, 6);
  SparseCholesky cholesky;
  std::string error;
  ASSERT_TRUE(cholesky.Analyze(K, &error)) << error;
  EXPECT_LT(cholesky.factor_flops(), SparseCholesky::Options().min_flops_for_two_parts);
  EXPECT_FALSE(cholesky.factors_in_two_parts());
}

}  // namespace
}  // namespace symmat
