#include "symmat/fem/sparse_cholesky.h"

#include <glog/logging.h>
#include <gtest/gtest.h>
#include <omp.h>

#include <Eigen/Cholesky>
#include <cstdlib>

#include "symmat/fem/dof_map.h"
#include "symmat/fem/fixed_regions.h"
#include "symmat/fem/stiffness_assembler.h"
#include "tests/support/test_meshes.h"

namespace symmat {
namespace {

// A small jittered bar fixed at x = 0, with random element scales.
struct SmallProblem {
  TetMesh mesh;
  DofMap dofs;
  Eigen::SparseMatrix<double> K;
};

SmallProblem MakeSmallProblem(unsigned seed) {
  SmallProblem problem;
  problem.mesh = testing::MakeBoxMesh({0, 0, 0}, {2, 1, 1}, 6, 3, 3);
  testing::JitterNodes(&problem.mesh, 0.03, seed);
  std::vector<FixedRegion> regions;
  std::vector<bool> fixed;
  std::string error;
  CHECK(ParseFixedRegions("box:-1,-1,-1,0.05,2,2", &regions, &error)) << error;
  CHECK(SelectFixedNodes(problem.mesh, regions, &fixed, &error)) << error;
  problem.dofs = MakeDofMap(problem.mesh.num_nodes(), fixed);
  const StiffnessAssembler assembler(problem.mesh, problem.dofs, 1e4, 0.3);
  std::srand(seed);
  const Eigen::VectorXd s =
      (Eigen::VectorXd::Random(problem.mesh.num_tets()).array() * 0.495 + 0.505).matrix();
  assembler.Assemble(s, &problem.K);
  return problem;
}

double RelativeError(const Eigen::MatrixXd& X, const Eigen::MatrixXd& reference) {
  return (X - reference).norm() / reference.norm();
}

void ExpectSolvesLikeDenseLLT(const SparseCholesky::Options& options) {
  const SmallProblem problem = MakeSmallProblem(3);
  const Eigen::MatrixXd dense =
      Eigen::MatrixXd(Eigen::SparseMatrix<double>(problem.K.selfadjointView<Eigen::Lower>()));
  std::srand(9);
  const Eigen::MatrixXd B = Eigen::MatrixXd::Random(problem.K.rows(), 7);
  const Eigen::MatrixXd reference = dense.llt().solve(B);

  SparseCholesky cholesky(options);
  std::string error;
  ASSERT_TRUE(cholesky.Analyze(problem.K, &error)) << error;
  EXPECT_EQ(cholesky.num_rows(), problem.K.rows());
  if (options.use_metis) EXPECT_EQ(cholesky.ordering(), "METIS");
  EXPECT_GE(cholesky.factor_nnz(), problem.K.nonZeros());
  EXPECT_GT(cholesky.factor_flops(), 0.0);
  ASSERT_TRUE(cholesky.Factorize(problem.K, &error)) << error;
  EXPECT_TRUE(cholesky.is_factorized());
  Eigen::MatrixXd X;
  ASSERT_TRUE(cholesky.Solve(B, &X, &error)) << error;
  EXPECT_LT(RelativeError(X, reference), 1e-10);
  Eigen::MatrixXd BX = B;
  ASSERT_TRUE(cholesky.SolveInPlace(&BX, &error)) << error;
  EXPECT_EQ(BX, X);
}

TEST(SparseCholesky, SupernodalMetisSolvesManyRightHandSidesLikeDenseLLT) {
  ExpectSolvesLikeDenseLLT(SparseCholesky::Options());
}

TEST(SparseCholesky, IgnoresEntriesAboveTheDiagonal) {
  // Analyze() keeps its own permuted lower triangle; what the input holds above the diagonal,
  // here the full symmetric matrix with its upper half scaled, must not reach it.
  const SmallProblem problem = MakeSmallProblem(4);
  Eigen::SparseMatrix<double> full =
      Eigen::SparseMatrix<double>(problem.K.selfadjointView<Eigen::Lower>());
  for (int j = 0; j < full.outerSize(); ++j) {
    for (Eigen::SparseMatrix<double>::InnerIterator it(full, j); it; ++it) {
      if (it.row() < it.col()) it.valueRef() *= 3.0;
    }
  }
  std::srand(10);
  const Eigen::MatrixXd B = Eigen::MatrixXd::Random(problem.K.rows(), 3);
  SparseCholesky lower_only, with_upper;
  std::string error;
  Eigen::MatrixXd X_lower, X_full;
  ASSERT_TRUE(lower_only.Analyze(problem.K, &error)) << error;
  ASSERT_TRUE(lower_only.Factorize(problem.K, &error)) << error;
  ASSERT_TRUE(lower_only.Solve(B, &X_lower, &error)) << error;
  ASSERT_TRUE(with_upper.Analyze(full, &error)) << error;
  ASSERT_TRUE(with_upper.Factorize(full, &error)) << error;
  ASSERT_TRUE(with_upper.Solve(B, &X_full, &error)) << error;
  EXPECT_LT(RelativeError(X_full, X_lower), 1e-12);
}

TEST(SparseCholesky, KeepsTheCallersOpenMpSettings) {
  // Each call runs CHOLMOD's own OpenMP regions on one thread (sparse_cholesky.cc) and then
  // gives the caller back its nesting limit, dynamic-teams setting and thread count.
  const SmallProblem problem = MakeSmallProblem(5);
  const int dynamic = omp_get_dynamic(), max_threads = omp_get_max_threads();
  const int max_active_levels = omp_get_max_active_levels();
  omp_set_dynamic(0);
  omp_set_num_threads(3);
  omp_set_max_active_levels(2);
  SparseCholesky cholesky;
  std::string error;
  ASSERT_TRUE(cholesky.Analyze(problem.K, &error)) << error;
  ASSERT_TRUE(cholesky.Factorize(problem.K, &error)) << error;
  Eigen::MatrixXd X;
  ASSERT_TRUE(cholesky.Solve(Eigen::MatrixXd::Ones(problem.K.rows(), 2), &X, &error)) << error;
  EXPECT_EQ(omp_get_dynamic(), 0);
  EXPECT_EQ(omp_get_max_threads(), 3);
  EXPECT_EQ(omp_get_max_active_levels(), 2);
  int team = 0;
#pragma omp parallel
  {
#pragma omp single
    team = omp_get_num_threads();
  }
  EXPECT_EQ(team, 3);
  omp_set_num_threads(max_threads);
  omp_set_dynamic(dynamic);
  omp_set_max_active_levels(max_active_levels);
}

TEST(SparseCholesky, ManyRightHandSidesGiveTheSameResultOnOneThreadOrTwo) {
  // 21 columns: Solve() splits them in halves of 10 and 11.
  const SmallProblem problem = MakeSmallProblem(7);
  const Eigen::MatrixXd dense =
      Eigen::MatrixXd(Eigen::SparseMatrix<double>(problem.K.selfadjointView<Eigen::Lower>()));
  std::srand(11);
  const Eigen::MatrixXd B = Eigen::MatrixXd::Random(problem.K.rows(), 21);
  SparseCholesky cholesky;
  std::string error;
  ASSERT_TRUE(cholesky.Analyze(problem.K, &error)) << error;
  ASSERT_TRUE(cholesky.Factorize(problem.K, &error)) << error;
  const int max_threads = omp_get_max_threads();
  Eigen::MatrixXd X1, X2;
  omp_set_num_threads(1);
  ASSERT_TRUE(cholesky.Solve(B, &X1, &error)) << error;
  omp_set_num_threads(2);
  ASSERT_TRUE(cholesky.Solve(B, &X2, &error)) << error;
  omp_set_num_threads(max_threads);
  EXPECT_EQ(X1, X2);
  EXPECT_LT(RelativeError(X2, dense.llt().solve(B)), 1e-10);
}

// Solve() keeps its buffers between calls; other column counts, and a matrix of another size
// analyzed on the same object, resize them without changing any result.
TEST(SparseCholesky, GivesTheSameSolutionsWhateverTheSolvesBeforeIt) {
  const SmallProblem problem = MakeSmallProblem(8);
  std::srand(12);
  const Eigen::MatrixXd B21 = Eigen::MatrixXd::Random(problem.K.rows(), 21);
  const Eigen::MatrixXd B3 = Eigen::MatrixXd::Random(problem.K.rows(), 3);
  std::string error;
  Eigen::MatrixXd fresh21, fresh3;
  {
    SparseCholesky cholesky;
    ASSERT_TRUE(cholesky.Analyze(problem.K, &error) && cholesky.Factorize(problem.K, &error))
        << error;
    ASSERT_TRUE(cholesky.Solve(B21, &fresh21, &error)) << error;
  }
  {
    SparseCholesky cholesky;
    ASSERT_TRUE(cholesky.Analyze(problem.K, &error) && cholesky.Factorize(problem.K, &error))
        << error;
    ASSERT_TRUE(cholesky.Solve(B3, &fresh3, &error)) << error;
  }
  SparseCholesky cholesky;
  // First a smaller system on the same object.
  const Eigen::SparseMatrix<double> small = problem.K.topLeftCorner(40, 40);
  ASSERT_TRUE(cholesky.Analyze(small, &error) && cholesky.Factorize(small, &error)) << error;
  Eigen::MatrixXd X;
  ASSERT_TRUE(cholesky.Solve(Eigen::MatrixXd::Ones(40, 30), &X, &error)) << error;
  ASSERT_TRUE(cholesky.Analyze(problem.K, &error) && cholesky.Factorize(problem.K, &error))
      << error;
  for (int round = 0; round < 2; ++round) {
    ASSERT_TRUE(cholesky.Solve(B3, &X, &error)) << error;
    EXPECT_EQ(X, fresh3);
    ASSERT_TRUE(cholesky.Solve(B21, &X, &error)) << error;
    EXPECT_EQ(X, fresh21);
  }
}

TEST(SparseCholesky, SimplicialAndCholmodsOwnOrderingSolveLikeDenseLLT) {
  SparseCholesky::Options options;
  options.supernodal = false;
  options.use_metis = false;
  ExpectSolvesLikeDenseLLT(options);
}

TEST(SparseCholesky, RefactorizationWithNewValuesSolvesTheNewSystem) {
  const SmallProblem first = MakeSmallProblem(4);
  SmallProblem second = MakeSmallProblem(4);
  second.K *= 3.0;
  SparseCholesky cholesky;
  std::string error;
  ASSERT_TRUE(cholesky.Analyze(first.K, &error)) << error;
  ASSERT_TRUE(cholesky.Factorize(first.K, &error)) << error;
  const Eigen::VectorXd b = Eigen::VectorXd::Ones(first.K.rows());
  Eigen::MatrixXd x1, x2;
  ASSERT_TRUE(cholesky.Solve(b, &x1, &error)) << error;
  ASSERT_TRUE(cholesky.Factorize(second.K, &error)) << error;
  ASSERT_TRUE(cholesky.Solve(b, &x2, &error)) << error;
  EXPECT_LT(RelativeError(3.0 * x2, x1), 1e-12);
}

TEST(SparseCholesky, FixedNodesDoNotMove) {
  const SmallProblem problem = MakeSmallProblem(5);
  SparseCholesky cholesky;
  std::string error;
  ASSERT_TRUE(cholesky.Analyze(problem.K, &error)) << error;
  ASSERT_TRUE(cholesky.Factorize(problem.K, &error)) << error;
  // A downward body load on every node, fixed ones included: Restrict drops their share.
  Eigen::VectorXd f_full = Eigen::VectorXd::Zero(3 * problem.mesh.num_nodes());
  for (int n = 0; n < problem.mesh.num_nodes(); ++n) f_full[3 * n + 2] = -1.0;
  Eigen::MatrixXd u_free;
  ASSERT_TRUE(cholesky.Solve(Restrict(problem.dofs, f_full), &u_free, &error)) << error;
  const Eigen::VectorXd u = Expand(problem.dofs, u_free);
  int num_fixed = 0;
  for (int d = 0; d < u.size(); ++d) {
    if (problem.dofs.full_to_free[d] >= 0) continue;
    ++num_fixed;
    EXPECT_EQ(u[d], 0.0) << "dof " << d;
  }
  EXPECT_EQ(num_fixed, 3 * 16);  // the 4 x 4 nodes of the x = 0 face
  EXPECT_LT(u.minCoeff(), 0.0);
}

TEST(SparseCholesky, AnIndefiniteMatrixIsReportedNotFactorized) {
  for (const bool supernodal : {true, false}) {
    SmallProblem problem = MakeSmallProblem(6);
    // Make one diagonal entry negative: the matrix is then indefinite.
    const int column = problem.K.rows() / 2;
    problem.K.coeffRef(column, column) = -problem.K.coeff(column, column);
    SparseCholesky::Options options;
    options.supernodal = supernodal;
    SparseCholesky cholesky(options);
    std::string error;
    ASSERT_TRUE(cholesky.Analyze(problem.K, &error)) << error;
    EXPECT_FALSE(cholesky.Factorize(problem.K, &error));
    EXPECT_FALSE(cholesky.is_factorized());
    EXPECT_NE(error.find("not positive definite"), std::string::npos) << error;
    // The pivots before the negated entry's place in the fill-reducing order are those of the
    // positive definite matrix, so the breakdown is there, and the message names its input row.
    EXPECT_NE(error.find("(input row/column " + std::to_string(column) + ")"), std::string::npos)
        << error;

    // A later factorization of a good matrix with the same pattern succeeds.
    problem.K.coeffRef(column, column) = -problem.K.coeff(column, column);
    EXPECT_TRUE(cholesky.Factorize(problem.K, &error)) << error;
    Eigen::MatrixXd x;
    EXPECT_TRUE(cholesky.Solve(Eigen::VectorXd::Ones(problem.K.rows()), &x, &error)) << error;
  }
}

TEST(SparseCholesky, ASingularStiffnessWithNothingFixedIsReported) {
  const TetMesh mesh = testing::MakeBoxMesh({0, 0, 0}, {1, 1, 1}, 2, 2, 2);
  const DofMap dofs = MakeDofMap(mesh.num_nodes(), std::vector<bool>(mesh.num_nodes(), false));
  const StiffnessAssembler assembler(mesh, dofs, 1.0, 0.3);
  Eigen::SparseMatrix<double> K;
  assembler.Assemble(Eigen::VectorXd::Ones(mesh.num_tets()), &K);
  // Shift the spectrum down so that the rigid modes are clearly negative.
  assembler.AddDiagonal(Eigen::VectorXd::Constant(dofs.num_free(), -1e-3), &K);
  SparseCholesky cholesky;
  std::string error;
  ASSERT_TRUE(cholesky.Analyze(K, &error)) << error;
  EXPECT_FALSE(cholesky.Factorize(K, &error));
  EXPECT_NE(error.find("not positive definite"), std::string::npos) << error;
}

}  // namespace
}  // namespace symmat
