#include "symmat/fem/element_stiffness.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cstdlib>

#include "symmat/fem/dof_map.h"
#include "symmat/fem/stiffness_assembler.h"
#include "symmat/fem/tet_geometry.h"
#include "tests/support/test_meshes.h"

namespace symmat {
namespace {

constexpr double kE = 3.0e4;
constexpr double kNu = 0.3;

// A random non-degenerate tet (positively oriented).
Eigen::Matrix<double, 4, 3> RandomTet() {
  while (true) {
    Eigen::Matrix<double, 4, 3> X = Eigen::Matrix<double, 4, 3>::Random();
    const double volume = TetVolume(X);
    if (std::abs(volume) < 0.02) continue;
    if (volume < 0) X.row(1).swap(X.row(2));
    return X;
  }
}

// Nodal displacements u(x) = A x + c at the corners, node-major.
Eigen::Matrix<double, 12, 1> LinearField(const Eigen::Matrix<double, 4, 3>& X,
                                         const Eigen::Matrix3d& A, const Eigen::Vector3d& c) {
  Eigen::Matrix<double, 12, 1> u;
  for (int a = 0; a < 4; ++a) u.segment<3>(3 * a) = A * X.row(a).transpose() + c;
  return u;
}

Eigen::Matrix3d Skew(const Eigen::Vector3d& w) {
  Eigen::Matrix3d W;
  W << 0, -w.z(), w.y(), w.z(), 0, -w.x(), -w.y(), w.x(), 0;
  return W;
}

TEST(ElementStiffness, RigidTranslationsAndInfinitesimalRotationsGiveZeroForces) {
  std::srand(1);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Matrix<double, 4, 3> X = RandomTet();
    const Eigen::Matrix<double, 12, 12> K = ElementStiffness(X, kE, kNu);
    const Eigen::Matrix<double, 12, 1> translation =
        LinearField(X, Eigen::Matrix3d::Zero(), Eigen::Vector3d::Random());
    const Eigen::Matrix<double, 12, 1> rotation =
        LinearField(X, Skew(Eigen::Vector3d::Random()), Eigen::Vector3d::Random());
    EXPECT_LT((K * translation).norm(), 1e-12 * K.norm() * translation.norm());
    EXPECT_LT((K * rotation).norm(), 1e-12 * K.norm() * rotation.norm());
  }
}

TEST(ElementStiffness, IsSymmetricPositiveSemiDefiniteWithExactlySixZeroEigenvalues) {
  std::srand(2);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Matrix<double, 12, 12> K = ElementStiffness(RandomTet(), kE, kNu);
    EXPECT_EQ(K, K.transpose());
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 12, 12>> eigen(K);
    const Eigen::Matrix<double, 12, 1> lambda = eigen.eigenvalues();  // ascending
    const double tolerance = 1e-10 * lambda[11];
    for (int k = 0; k < 6; ++k) EXPECT_LT(std::abs(lambda[k]), tolerance) << k;
    for (int k = 6; k < 12; ++k) EXPECT_GT(lambda[k], tolerance) << k;
  }
}

TEST(ElementStiffness, EqualsVolumeTimesBTransposeCB) {
  std::srand(3);
  for (int trial = 0; trial < 10; ++trial) {
    const Eigen::Matrix<double, 4, 3> X = RandomTet();
    const Eigen::Matrix<double, 6, 12> B = StrainDisplacement(X);
    const Eigen::Matrix<double, 12, 12> reference =
        TetVolume(X) * B.transpose() * IsotropicElasticity(kE, kNu) * B;
    const Eigen::Matrix<double, 12, 12> K = ElementStiffness(X, kE, kNu);
    EXPECT_LT((K - reference).norm(), 1e-12 * reference.norm());
  }
}

TEST(ElementStiffness, ScalesLinearlyWithLengthAndWithYoungsModulus) {
  std::srand(4);
  const Eigen::Matrix<double, 4, 3> X = RandomTet();
  const Eigen::Matrix<double, 12, 12> K = ElementStiffness(X, kE, kNu);
  EXPECT_LT((ElementStiffness(1000.0 * X, kE, kNu) - 1000.0 * K).norm(), 1e-12 * 1000 * K.norm());
  EXPECT_LT((ElementStiffness(X, 1e6 * kE, kNu) - 1e6 * K).norm(), 1e-12 * 1e6 * K.norm());
}

TEST(ElementStiffness, LinearDisplacementGivesTheExactConstantStressOnAJitteredBox) {
  TetMesh mesh = testing::MakeBoxMesh({0, 0, 0}, {2, 1, 1}, 4, 2, 2);
  testing::JitterNodes(&mesh, 0.08, 11);
  Eigen::Matrix3d A;
  A << 0.01, 0.02, -0.03, 0.005, -0.02, 0.01, 0.015, 0.0, 0.025;
  const Eigen::Vector3d c(0.1, -0.2, 0.3);
  // Analytic stress of u = A x + c: eps = sym(A), sigma = lambda tr(eps) I + 2 mu eps.
  const Eigen::Matrix3d eps = 0.5 * (A + A.transpose());
  const double lambda = kE * kNu / ((1 + kNu) * (1 - 2 * kNu)), mu = kE / (2 * (1 + kNu));
  const Eigen::Matrix3d sigma = lambda * eps.trace() * Eigen::Matrix3d::Identity() + 2 * mu * eps;
  Eigen::Matrix<double, 6, 1> sigma_voigt;
  sigma_voigt << sigma(0, 0), sigma(1, 1), sigma(2, 2), sigma(1, 2), sigma(0, 2), sigma(0, 1);
  const Eigen::Matrix<double, 6, 6> C = IsotropicElasticity(kE, kNu);
  for (int t = 0; t < mesh.num_tets(); ++t) {
    const Eigen::Matrix<double, 4, 3> X = TetCorners(mesh, t);
    const Eigen::Matrix<double, 6, 1> stress = C * StrainDisplacement(X) * LinearField(X, A, c);
    EXPECT_LT((stress - sigma_voigt).norm(), 1e-9 * sigma_voigt.norm()) << "tet " << t;
  }
}

TEST(ElementStiffness, AssembledForcesOfALinearFieldVanishAtInteriorNodes) {
  TetMesh mesh = testing::MakeBoxMesh({0, 0, 0}, {2, 1, 1}, 4, 3, 3);
  testing::JitterNodes(&mesh, 0.05, 12);
  const DofMap dofs = MakeDofMap(mesh.num_nodes(), std::vector<bool>(mesh.num_nodes(), false));
  const StiffnessAssembler assembler(mesh, dofs, kE, kNu);
  Eigen::SparseMatrix<double> K;
  assembler.Assemble(Eigen::VectorXd::Ones(mesh.num_tets()), &K);
  Eigen::Matrix3d A;
  A << 0.01, 0.02, -0.03, 0.005, -0.02, 0.01, 0.015, 0.0, 0.025;
  Eigen::VectorXd u(3 * mesh.num_nodes());
  for (int n = 0; n < mesh.num_nodes(); ++n) u.segment<3>(3 * n) = A * mesh.V.row(n).transpose();
  const Eigen::VectorXd f = K.selfadjointView<Eigen::Lower>() * u;
  // Interior nodes of the unjittered lattice lie strictly inside (0,2)x(0,1)x(0,1).
  const TetMesh lattice = testing::MakeBoxMesh({0, 0, 0}, {2, 1, 1}, 4, 3, 3);
  int interior = 0;
  for (int n = 0; n < mesh.num_nodes(); ++n) {
    const Eigen::Vector3d x = lattice.V.row(n);
    const bool on_boundary =
        (x.array() < 1e-12).any() || x.x() > 2 - 1e-12 || x.y() > 1 - 1e-12 || x.z() > 1 - 1e-12;
    if (on_boundary) continue;
    ++interior;
    EXPECT_LT(f.segment<3>(3 * n).norm(), 1e-10 * f.lpNorm<Eigen::Infinity>()) << "node " << n;
  }
  EXPECT_GT(interior, 0);
  EXPECT_GT(f.lpNorm<Eigen::Infinity>(), 0.0);
}

}  // namespace
}  // namespace symmat
