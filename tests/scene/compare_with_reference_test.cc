#include "symmat/scene/compare_with_reference.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "symmat/fem/fixed_regions.h"
#include "symmat/mesh/boundary_surface.h"
#include "tests/symmetry/symmetric_meshes.h"

namespace symmat {
namespace {

const Eigen::Vector3d kLo(-1, -0.25, -0.25), kHi(1, 0.25, 0.25);

// The box [kLo, kHi] with every node moved by a seeded offset of up to a tenth of the cell size
// in each coordinate that keeps it on its faces: the box's boundary stays symmetric about x = 0,
// its nodes do not.
// nx cells along x, nx / 4 along y and z (cubes).
TetMesh JitteredBox(int nx, unsigned seed) {
  TetMesh mesh = testing::MakeBoxMesh(kLo, kHi, nx, nx / 4, nx / 4);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> offset(-0.1, 0.1);
  const double cell = 2.0 / nx;
  for (int n = 0; n < mesh.num_nodes(); ++n) {
    for (int c = 0; c < 3; ++c) {
      const double d = offset(rng) * cell;
      const double x = mesh.V(n, c);
      if (std::abs(x - kLo[c]) > 1e-9 && std::abs(x - kHi[c]) > 1e-9) mesh.V(n, c) += d;
    }
  }
  return mesh;
}

Eigen::VectorXd LinearField(const TetMesh& mesh, const Eigen::Matrix3d& A,
                            const Eigen::Vector3d& b) {
  Eigen::VectorXd u(3 * mesh.num_nodes());
  for (int n = 0; n < mesh.num_nodes(); ++n)
    u.segment<3>(3 * n) = A * mesh.V.row(n).transpose() + b;
  return u;
}

std::unique_ptr<StaticSetup> MirrorSetup(const TetMesh& mesh, const SymmetryGroup& mirror) {
  std::vector<FixedRegion> regions;
  std::string error;
  EXPECT_TRUE(ParseFixedRegions("slab:0,0,0:1,0,0:0.3", &regions, &error)) << error;
  auto setup = StaticSetup::Create(mesh, mirror, regions, MaterialParameters(), nullptr, &error);
  EXPECT_TRUE(setup) << error;
  return setup;
}

TEST(InterpolateAtNodes, ReproducesALinearFieldGivenOnAnotherMesh) {
  const TetMesh reference = testing::MakeBoxMesh(kLo, kHi, 5, 3, 3);
  const TetMesh mesh = JitteredBox(8, 1);
  const PointLocator locator(reference, ExtractBoundarySurface(reference).F);
  Eigen::Matrix3d A;
  A << 1, 2, -1, 0.5, 0, 3, -2, 1, 0.25;
  const Eigen::Vector3d b(0.1, -0.2, 0.3);
  double distance = -1;
  const Eigen::VectorXd u =
      InterpolateAtNodes(locator, LinearField(reference, A, b), mesh, &distance);
  EXPECT_LT((u - LinearField(mesh, A, b)).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT(distance, 1e-12);
}

TEST(InterpolateAtNodes, ReportsHowFarANodeLiesOutsideTheReferenceMesh) {
  const TetMesh reference = testing::MakeBoxMesh({-0.9, -0.25, -0.25}, kHi, 5, 3, 3);
  const TetMesh mesh = testing::MakeBoxMesh(kLo, kHi, 4, 2, 2);
  const PointLocator locator(reference, ExtractBoundarySurface(reference).F);
  double distance = 0;
  InterpolateAtNodes(locator, Eigen::VectorXd::Zero(3 * reference.num_nodes()), mesh, &distance);
  EXPECT_NEAR(distance, 0.1, 1e-12);
}

TEST(CompareWithReference, MeasuresTheErrorAndTheFactorThatBestRemovesIt) {
  const Reflection mirror(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX());
  const TetMesh mesh = JitteredBox(6, 2);
  const auto setup = MirrorSetup(mesh, mirror);
  ASSERT_TRUE(setup);
  const Eigen::VectorXd r = testing::SymmetricNodalField(mesh, mirror, 7);
  const ReferenceComparison same = CompareWithReference(*setup, r, r, 0.5);
  EXPECT_NEAR(same.relative_error, 0, 1e-7);
  EXPECT_NEAR(same.best_scale, 1, 1e-12);
  EXPECT_EQ(same.largest_distance, 0.5);
  // Twice the reference: the error is the reference itself, and a factor 1/2 removes it.
  const ReferenceComparison twice = CompareWithReference(*setup, 2 * r, r);
  EXPECT_NEAR(twice.relative_error, 1, 1e-12);
  EXPECT_NEAR(twice.best_scale, 0.5, 1e-12);
  EXPECT_NEAR(twice.relative_error_scaled, 0, 1e-6);
  // The floor is the reference measured like an answer on this mesh.
  EXPECT_EQ(twice.floor.l2_rel, MeasureAsymmetry(setup->boundary_operator(), r).l2_rel);
  EXPECT_EQ(twice.floor_all.l2_rel, MeasureAsymmetry(setup->all_boundary_operator(), r).l2_rel);
}

// The floor of the measurement for a smooth symmetric field is its linear interpolation error at
// the images of the samples: zero for a linear field on any mesh, zero for any field on an
// exactly symmetric mesh, and O(h^2) for a quadratic one on a mesh whose nodes are not symmetric.
TEST(CompareWithReference, TheFloorIsTheInterpolationErrorOfTheMeasurement) {
  const Reflection mirror(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX());
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  A(0, 0) = 1;  // u = (x, 0, 0) + c e_y: symmetric under x -> -x
  const TetMesh coarse = JitteredBox(8, 3), fine = JitteredBox(16, 4);
  const auto coarse_setup = MirrorSetup(coarse, mirror), fine_setup = MirrorSetup(fine, mirror);
  ASSERT_TRUE(coarse_setup && fine_setup);
  const Eigen::VectorXd linear = LinearField(coarse, A, Eigen::Vector3d(0, 1, 0));
  EXPECT_LT(CompareWithReference(*coarse_setup, linear, linear).floor.l2_rel, 1e-12);

  const TetMesh symmetric = testing::MirroredHalfBox(4, 2, 2);
  const auto symmetric_setup = MirrorSetup(symmetric, mirror);
  ASSERT_TRUE(symmetric_setup);
  const Eigen::VectorXd on_symmetric = testing::SymmetricNodalField(symmetric, mirror, 5);
  EXPECT_LT(CompareWithReference(*symmetric_setup, on_symmetric, on_symmetric).floor.l2_rel, 1e-12);

  const double coarse_floor =
      CompareWithReference(*coarse_setup, linear, testing::SymmetricNodalField(coarse, mirror, 5))
          .floor.l2_rel;
  const double fine_floor =
      CompareWithReference(*fine_setup, Eigen::VectorXd::Zero(3 * fine.num_nodes()),
                           testing::SymmetricNodalField(fine, mirror, 5))
          .floor.l2_rel;
  EXPECT_GT(coarse_floor, 1e-4);
  EXPECT_GT(coarse_floor / fine_floor, 2.5);  // h halved: about 4
}

}  // namespace
}  // namespace symmat
