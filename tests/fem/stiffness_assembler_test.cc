#include "symmat/fem/stiffness_assembler.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <vector>

#include "symmat/fem/element_stiffness.h"
#include "symmat/fem/tet_geometry.h"
#include "tests/support/test_meshes.h"

namespace symmat {
namespace {

constexpr double kE = 1e4;
constexpr double kNu = 0.3;

TetMesh JitteredBox() {
  TetMesh mesh = testing::MakeBoxMesh({0, 0, 0}, {3, 1, 1}, 6, 2, 2);
  testing::JitterNodes(&mesh, 0.05, 5);
  return mesh;
}

// Nodes with x < 0.01 fixed (the x = 0 face).
std::vector<bool> FixedFace(const TetMesh& mesh) {
  std::vector<bool> fixed(mesh.num_nodes());
  const TetMesh lattice = testing::MakeBoxMesh({0, 0, 0}, {3, 1, 1}, 6, 2, 2);
  for (int n = 0; n < mesh.num_nodes(); ++n) fixed[n] = lattice.V(n, 0) == 0.0;
  return fixed;
}

Eigen::VectorXd RandomScales(int num_tets, unsigned seed) {
  std::srand(seed);
  return (Eigen::VectorXd::Random(num_tets).array() * 0.495 + 0.505).matrix();  // in [0.01, 1]
}

// The reference: a dense loop over elements and their 12x12 entries, in full numbering, then
// restricted to free dofs.
Eigen::MatrixXd DenseReference(const TetMesh& mesh, const DofMap& dofs, const Eigen::VectorXd& s) {
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(3 * mesh.num_nodes(), 3 * mesh.num_nodes());
  for (int e = 0; e < mesh.num_tets(); ++e) {
    const Eigen::Matrix<double, 12, 12> K_e = ElementStiffness(TetCorners(mesh, e), kE, kNu);
    for (int p = 0; p < 12; ++p) {
      for (int q = 0; q < 12; ++q) {
        K(3 * mesh.T(e, p / 3) + p % 3, 3 * mesh.T(e, q / 3) + q % 3) += s[e] * K_e(p, q);
      }
    }
  }
  Eigen::MatrixXd K_free(dofs.num_free(), dofs.num_free());
  for (int i = 0; i < dofs.num_free(); ++i) {
    for (int j = 0; j < dofs.num_free(); ++j)
      K_free(i, j) = K(dofs.free_to_full[i], dofs.free_to_full[j]);
  }
  return K_free;
}

TEST(StiffnessAssembler, MatchesADenseNaiveAssemblyWithRandomScales) {
  const TetMesh mesh = JitteredBox();
  const DofMap dofs = MakeDofMap(mesh.num_nodes(), FixedFace(mesh));
  const StiffnessAssembler assembler(mesh, dofs, kE, kNu);
  const Eigen::VectorXd s = RandomScales(mesh.num_tets(), 21);
  Eigen::SparseMatrix<double> K;
  assembler.Assemble(s, &K);
  ASSERT_EQ(K.rows(), dofs.num_free());
  const Eigen::MatrixXd reference = DenseReference(mesh, dofs, s);
  const Eigen::MatrixXd lower = Eigen::MatrixXd(K);
  const Eigen::MatrixXd full =
      Eigen::MatrixXd(Eigen::SparseMatrix<double>(K.selfadjointView<Eigen::Lower>()));
  EXPECT_LT((full - reference).norm(), 1e-12 * reference.norm());
  EXPECT_EQ(Eigen::MatrixXd(lower.triangularView<Eigen::StrictlyUpper>()),
            Eigen::MatrixXd::Zero(K.rows(), K.cols()));
}

TEST(StiffnessAssembler, StoresTheLowerTriangleCompressedWithEachDiagonalFirst) {
  const TetMesh mesh = JitteredBox();
  const DofMap dofs = MakeDofMap(mesh.num_nodes(), FixedFace(mesh));
  const StiffnessAssembler assembler(mesh, dofs, kE, kNu);
  Eigen::SparseMatrix<double> K;
  assembler.Assemble(Eigen::VectorXd::Ones(mesh.num_tets()), &K);
  EXPECT_TRUE(K.isCompressed());
  EXPECT_EQ(K.nonZeros(), assembler.num_nonzeros());
  for (int j = 0; j < K.cols(); ++j) {
    EXPECT_EQ(K.innerIndexPtr()[K.outerIndexPtr()[j]], j);
    for (int k = K.outerIndexPtr()[j]; k < K.outerIndexPtr()[j + 1]; ++k) {
      EXPECT_GE(K.innerIndexPtr()[k], j);
      if (k > K.outerIndexPtr()[j]) EXPECT_GT(K.innerIndexPtr()[k], K.innerIndexPtr()[k - 1]);
    }
  }
}

TEST(StiffnessAssembler, ReassemblyForNewScalesEqualsAFreshAssemblyBitForBit) {
  const TetMesh mesh = JitteredBox();
  const DofMap dofs = MakeDofMap(mesh.num_nodes(), FixedFace(mesh));
  const StiffnessAssembler assembler(mesh, dofs, kE, kNu);
  Eigen::SparseMatrix<double> K;
  assembler.Assemble(RandomScales(mesh.num_tets(), 1), &K);
  const double* values_before = K.valuePtr();
  const Eigen::VectorXd s = RandomScales(mesh.num_tets(), 2);
  assembler.Assemble(s, &K);
  EXPECT_EQ(K.valuePtr(), values_before) << "re-assembly should reuse the pattern in place";

  const StiffnessAssembler fresh(mesh, dofs, kE, kNu);
  Eigen::SparseMatrix<double> K_fresh;
  fresh.Assemble(s, &K_fresh);
  ASSERT_EQ(K.nonZeros(), K_fresh.nonZeros());
  for (int k = 0; k < K.nonZeros(); ++k) {
    ASSERT_EQ(K.innerIndexPtr()[k], K_fresh.innerIndexPtr()[k]);
    ASSERT_EQ(K.valuePtr()[k], K_fresh.valuePtr()[k]) << "entry " << k;
  }
}

TEST(StiffnessAssembler, AMatrixWithAnotherPatternIsResetToThePattern) {
  const TetMesh mesh = JitteredBox();
  const DofMap dofs = MakeDofMap(mesh.num_nodes(), FixedFace(mesh));
  const StiffnessAssembler assembler(mesh, dofs, kE, kNu);
  const Eigen::VectorXd s = RandomScales(mesh.num_tets(), 3);
  Eigen::SparseMatrix<double> K, K_other(dofs.num_free(), dofs.num_free());
  assembler.Assemble(s, &K);
  K_other.insert(1, 0) = 5.0;
  K_other.makeCompressed();
  assembler.Assemble(s, &K_other);
  EXPECT_EQ(Eigen::MatrixXd(K_other), Eigen::MatrixXd(K));
}

TEST(StiffnessAssembler, AddDiagonalChangesOnlyTheDiagonal) {
  const TetMesh mesh = JitteredBox();
  const DofMap dofs = MakeDofMap(mesh.num_nodes(), FixedFace(mesh));
  const StiffnessAssembler assembler(mesh, dofs, kE, kNu);
  const Eigen::VectorXd s = RandomScales(mesh.num_tets(), 4);
  Eigen::SparseMatrix<double> K;
  assembler.Assemble(s, &K);
  const Eigen::MatrixXd before = Eigen::MatrixXd(K);
  const Eigen::VectorXd d = Eigen::VectorXd::LinSpaced(dofs.num_free(), 1.0, 2.0);
  assembler.AddDiagonal(d, &K);
  Eigen::MatrixXd expected = before;
  expected.diagonal() += d;
  EXPECT_EQ(Eigen::MatrixXd(K), expected);
}

TEST(StiffnessAssembler, AddsTheConstantTermToEveryAssemblyAndMultipliesByIt) {
  const TetMesh mesh = JitteredBox();
  const DofMap dofs = MakeDofMap(mesh.num_nodes(), FixedFace(mesh));
  StiffnessAssembler assembler(mesh, dofs, kE, kNu);
  const Eigen::VectorXd s = RandomScales(mesh.num_tets(), 8);
  Eigen::SparseMatrix<double> K0, K;
  assembler.Assemble(s, &K0);
  // Entries within the first tet's free dofs (lower triangle), one of them given twice.
  std::vector<int> tet_dofs;
  for (int a = 0; a < 4; ++a)
    for (int c = 0; c < 3; ++c) {
      const int i = dofs.full_to_free[3 * mesh.T(0, a) + c];
      if (i >= 0) tet_dofs.push_back(i);
    }
  ASSERT_GE(tet_dofs.size(), 3u);
  std::vector<Eigen::Triplet<double>> entries;
  for (size_t p = 0; p < tet_dofs.size(); ++p)
    for (size_t q = 0; q <= p; ++q) {
      const int i = std::max(tet_dofs[p], tet_dofs[q]), j = std::min(tet_dofs[p], tet_dofs[q]);
      entries.emplace_back(i, j, 1.0 + p + 10.0 * q);
    }
  entries.push_back(entries.front());
  assembler.SetConstantTerm(entries);
  EXPECT_TRUE(assembler.has_constant_term());
  assembler.Assemble(s, &K);
  Eigen::SparseMatrix<double> C(dofs.num_free(), dofs.num_free());
  C.setFromTriplets(entries.begin(), entries.end());  // repeated entries add up
  EXPECT_LT((Eigen::MatrixXd(K) - Eigen::MatrixXd(K0) - Eigen::MatrixXd(C)).norm(),
            1e-12 * Eigen::MatrixXd(K).norm());
  // y += K_c x on full dofs is the symmetric product of the lower triangle.
  const Eigen::VectorXd x_free = Eigen::VectorXd::LinSpaced(dofs.num_free(), -1.0, 1.0);
  Eigen::VectorXd x_full = Eigen::VectorXd::Zero(dofs.num_full());
  for (int i = 0; i < dofs.num_free(); ++i) x_full[dofs.free_to_full[i]] = x_free[i];
  Eigen::VectorXd y_full = Eigen::VectorXd::Ones(dofs.num_full());
  assembler.MultiplyConstantTerm(x_full, &y_full);
  const Eigen::VectorXd expected = C.selfadjointView<Eigen::Lower>() * x_free;
  for (int i = 0; i < dofs.num_free(); ++i)
    EXPECT_NEAR(y_full[dofs.free_to_full[i]], 1.0 + expected[i], 1e-12);
  // Without a constant term again, Assemble() gives K0.
  assembler.SetConstantTerm({});
  EXPECT_FALSE(assembler.has_constant_term());
  assembler.Assemble(s, &K);
  EXPECT_EQ(Eigen::MatrixXd(K), Eigen::MatrixXd(K0));
}

TEST(StiffnessAssembler, KeepsTheElementMatricesOfTheMesh) {
  const TetMesh mesh = JitteredBox();
  const DofMap dofs = MakeDofMap(mesh.num_nodes(), FixedFace(mesh));
  const StiffnessAssembler assembler(mesh, dofs, kE, kNu);
  ASSERT_EQ(assembler.num_tets(), mesh.num_tets());
  EXPECT_EQ(assembler.num_free(), dofs.num_free());
  for (int e = 0; e < mesh.num_tets(); ++e) {
    EXPECT_EQ(assembler.element_stiffness(e), ElementStiffness(TetCorners(mesh, e), kE, kNu));
  }
}

}  // namespace
}  // namespace symmat
