#include "symmat/symmetry/load_resultant.h"

#include <random>

#include <gtest/gtest.h>

#include "symmat/fem/nodal_weights.h"
#include "symmat/symmetry/builtin_groups.h"
#include "symmat/symmetry/symmetric_loads.h"
#include "tests/symmetry/symmetric_meshes.h"

namespace symmat {
namespace {

// The same force on every node.
Eigen::VectorXd Uniform(const TetMesh& mesh, const Eigen::Vector3d& force) {
  return force.replicate(mesh.num_nodes(), 1);
}

// The box [-1,1] x [-0.25,0.25]^2 with every node jittered: symmetric in shape, not in its nodes.
TetMesh JitteredBox() {
  TetMesh mesh = testing::MakeBoxMesh({-1, -0.25, -0.25}, {1, 0.25, 0.25}, 8, 2, 2);
  testing::JitterSomeNodes(&mesh, 0.04, 7, [](const Eigen::Vector3d& x) {
    return std::abs(x.x()) < 1 - 1e-12 && std::abs(x.y()) < 0.25 - 1e-12 &&
           std::abs(x.z()) < 0.25 - 1e-12;
  });
  return mesh;
}

TEST(ComputeResultant, SumsTheForcesAndTheirMomentsAboutTheCentre) {
  const TetMesh mesh = JitteredBox();
  Eigen::VectorXd f = Eigen::VectorXd::Zero(3 * mesh.num_nodes());
  // Two nodes: (0, 0, 1) at x_a and (1, 0, 0) at x_b.
  const int a = 3, b = mesh.num_nodes() - 2;
  f.segment<3>(3 * a) = Eigen::Vector3d::UnitZ();
  f.segment<3>(3 * b) = Eigen::Vector3d::UnitX();
  const Eigen::Vector3d c(0.5, -0.1, 0.2);
  const Eigen::Vector3d xa = mesh.V.row(a).transpose(), xb = mesh.V.row(b).transpose();
  const LoadResultant r = ComputeResultant(mesh, f, c);
  EXPECT_TRUE(r.force.isApprox(Eigen::Vector3d(1, 0, 1), 1e-15));
  const Eigen::Vector3d moment =
      (xa - c).cross(Eigen::Vector3d::UnitZ()) + (xb - c).cross(Eigen::Vector3d::UnitX());
  EXPECT_LT((r.moment - moment).norm(), 1e-15);
}

TEST(SymmetrizeResultant, KeepsWhatTheGroupAllowsAndAveragesTheRestAway) {
  const LoadResultant r{Eigen::Vector3d(1, 2, 3), Eigen::Vector3d(4, 5, 6)};
  // Mirror x = 0 (det T = -1): the force keeps its components in the plane, the moment (a
  // pseudovector) only its component along the normal.
  const LoadResultant mirrored =
      SymmetrizeResultant(Reflection(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX()), r);
  EXPECT_TRUE(mirrored.force.isApprox(Eigen::Vector3d(0, 2, 3), 1e-15));
  EXPECT_TRUE(mirrored.moment.isApprox(Eigen::Vector3d(4, 0, 0), 1e-15));
  // C3 about z: both keep only their z components.
  const LoadResultant rotated =
      SymmetrizeResultant(CyclicRotation(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), 3), r);
  EXPECT_LT((rotated.force - Eigen::Vector3d(0, 0, 3)).norm(), 1e-14);
  EXPECT_LT((rotated.moment - Eigen::Vector3d(0, 0, 6)).norm(), 1e-14);
}

TEST(ResultantAsymmetry, IsAllOfAForceAlongTheMirrorNormalAndNoneOfOneInItsPlane) {
  const TetMesh mesh = JitteredBox();
  const Reflection mirror({0, 0, 0}, {1, 0, 0});
  // T F = -F for a force along the normal: its symmetric part is zero.
  EXPECT_NEAR(MeasureResultantAsymmetry(mesh, mirror, Uniform(mesh, {1, 0, 0})).force, 1, 1e-12);
  EXPECT_NEAR(MeasureResultantAsymmetry(mesh, mirror, Uniform(mesh, {0, 0, 1})).force, 0, 1e-12);
  // Four-fold about z keeps only forces along z.
  const CyclicRotation c4({0, 0, 0}, {0, 0, 1}, 4);
  EXPECT_NEAR(MeasureResultantAsymmetry(mesh, c4, Uniform(mesh, {0, 1, 0})).force, 1, 1e-12);
  EXPECT_NEAR(MeasureResultantAsymmetry(mesh, c4, Uniform(mesh, {0, 0, 1})).force, 0, 1e-12);
  EXPECT_EQ(
      MeasureResultantAsymmetry(mesh, mirror, Eigen::VectorXd::Zero(3 * mesh.num_nodes())).force,
      0);
}

TEST(ResultantAsymmetry, IsRoundingOnlyForASymmetricLoadOnASymmetricMesh) {
  const TetMesh mesh = testing::MirroredHalfBox();
  const Reflection mirror({0, 0, 0}, {1, 0, 0});
  const Eigen::VectorXd volumes = NodalVolumes(mesh);
  for (const std::string name : {"outward", "down_ends", "random:3"}) {
    SymmetricLoad load;
    std::string error;
    ASSERT_TRUE(MakeSymmetricLoad(name, mesh, mirror, &load, &error)) << error;
    const Eigen::VectorXd f = DiscretizeLoad(mesh, load.density, volumes);
    const ResultantAsymmetry a = MeasureResultantAsymmetry(mesh, mirror, f);
    EXPECT_LT(a.force, 1e-12) << name;
    EXPECT_LT(a.moment, 1e-12) << name;
    Eigen::MatrixXd balanced = f;
    BalanceResultants(mesh, mirror, &balanced);
    EXPECT_LT((balanced.col(0) - f).norm(), 1e-12 * f.norm()) << name;
  }
}

TEST(BalanceResultants, LeavesASymmetricResultantWhereTheLoadActs) {
  const TetMesh mesh = JitteredBox();
  const Reflection mirror({0, 0, 0}, {1, 0, 0});
  // Random forces on the nodes of the right end only (x > 0.5).
  std::mt19937 rng(5);
  std::normal_distribution<double> normal;
  Eigen::MatrixXd loads = Eigen::MatrixXd::Zero(3 * mesh.num_nodes(), 2);
  for (int n = 0; n < mesh.num_nodes(); ++n) {
    if (mesh.V(n, 0) <= 0.5) continue;
    for (int c = 0; c < 3; ++c) loads(3 * n + c, 0) = normal(rng);
  }
  loads(3 * (mesh.num_nodes() - 1) + 2, 1) = 1;  // one node's force: not all six can be met
  const Eigen::MatrixXd original = loads;
  ASSERT_GT(MeasureResultantAsymmetry(mesh, mirror, loads.col(0)).force, 0.01);
  BalanceResultants(mesh, mirror, &loads);
  const ResultantAsymmetry a = MeasureResultantAsymmetry(mesh, mirror, loads.col(0));
  EXPECT_LT(a.force, 1e-12);
  EXPECT_LT(a.moment, 1e-12);
  for (int n = 0; n < mesh.num_nodes(); ++n) {
    if (mesh.V(n, 0) <= 0.5) EXPECT_EQ(loads.col(0).segment<3>(3 * n).norm(), 0) << n;
  }
  // On one node the correction is a least-squares one: finite, on that node only.
  EXPECT_TRUE(loads.col(1).allFinite());
  EXPECT_EQ((loads.col(1) - original.col(1)).head(3 * (mesh.num_nodes() - 1)).norm(), 0);
}

}  // namespace
}  // namespace symmat
