#include "symmat/symmetry/point_locator.h"

#include <random>

#include <gtest/gtest.h>

#include "symmat/mesh/boundary_surface.h"
#include "tests/symmetry/symmetric_meshes.h"

namespace symmat {
namespace {

Eigen::Vector3d Interpolate(const TetMesh& mesh, const PointLocation& at,
                            const Eigen::MatrixX3d& field) {
  Eigen::Vector3d value = Eigen::Vector3d::Zero();
  for (int j = 0; j < 4; ++j) value += at.weights[j] * field.row(at.nodes[j]).transpose();
  return value;
}

// Compares Locate with LocateBruteForce at random points in the mesh's bounding box grown by
// 30% on every side; returns how many of the points were inside.
int CompareWithBruteForce(const TetMesh& mesh, int num_points, unsigned seed) {
  const BoundarySurface boundary = ExtractBoundarySurface(mesh);
  const PointLocator locator(mesh, boundary.F);
  const Eigen::Vector3d lo = mesh.V.colwise().minCoeff(), hi = mesh.V.colwise().maxCoeff();
  const Eigen::Vector3d margin = 0.3 * (hi - lo);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  // A smooth nodal field to compare interpolated values with.
  Eigen::MatrixX3d field(mesh.num_nodes(), 3);
  for (int n = 0; n < mesh.num_nodes(); ++n) {
    const Eigen::Vector3d x = mesh.V.row(n).transpose();
    field.row(n) << std::sin(x.x() + 2 * x.y()), x.z() * x.x(), std::cos(3 * x.y() - x.z());
  }
  const double size = (hi - lo).norm();
  int inside = 0;
  for (int trial = 0; trial < num_points; ++trial) {
    Eigen::Vector3d y;
    for (int c = 0; c < 3; ++c) y[c] = lo[c] - margin[c] + u(rng) * (hi[c] - lo[c] + 2 * margin[c]);
    const PointLocation fast = locator.Locate(y), slow = locator.LocateBruteForce(y);
    EXPECT_EQ(fast.inside, slow.inside) << y.transpose();
    EXPECT_NEAR(fast.weights.sum(), 1.0, 1e-12);
    if (fast.element != slow.element || fast.inside != slow.inside) {
      EXPECT_LT((Interpolate(mesh, fast, field) - Interpolate(mesh, slow, field)).norm(), 1e-12)
          << "different elements " << fast.element << " and " << slow.element << " at "
          << y.transpose();
    } else {
      EXPECT_LT((fast.weights - slow.weights).norm(), 1e-12);
    }
    EXPECT_NEAR(fast.distance, slow.distance, 1e-12 * size);
    Eigen::Vector3d reconstructed = Eigen::Vector3d::Zero();
    for (int j = 0; j < 4; ++j)
      reconstructed += fast.weights[j] * mesh.V.row(fast.nodes[j]).transpose();
    if (fast.inside) {
      ++inside;
      EXPECT_EQ(fast.distance, 0.0);
      EXPECT_GE(fast.weights.minCoeff(), -1e-10);
      EXPECT_LT((reconstructed - y).norm(), 1e-12 * size);
    } else {
      EXPECT_EQ(fast.weights[3], 0.0);
      EXPECT_EQ(fast.nodes[3], fast.nodes[2]);
      EXPECT_GT(fast.distance, 0.0);
      EXPECT_NEAR((reconstructed - y).norm(), fast.distance, 1e-12 * size);
    }
  }
  return inside;
}

TEST(PointLocator, AgreesWithTheBruteForceScanOnAJitteredBox) {
  TetMesh mesh = testing::MakeBoxMesh({-1, -0.5, -0.3}, {1, 0.5, 0.3}, 8, 4, 3);
  testing::JitterNodes(&mesh, 0.03, 5);
  const int inside = CompareWithBruteForce(mesh, 2000, 21);
  // About half of the grown box is mesh: both branches were exercised.
  EXPECT_GT(inside, 300);
  EXPECT_LT(inside, 1700);
}

TEST(PointLocator, AgreesWithTheBruteForceScanOnAGmshSceneMesh) {
  const TetMesh mesh = testing::ReadSceneMesh("cross_2k.msh");
  ASSERT_GT(mesh.num_tets(), 0);
  const int inside = CompareWithBruteForce(mesh, 1500, 22);
  EXPECT_GT(inside, 50);
}

TEST(PointLocator, LocatesEveryNodeInATetThatHasIt) {
  TetMesh mesh = testing::MakeBoxMesh({0, 0, 0}, {1, 1, 1}, 3, 3, 3);
  testing::JitterNodes(&mesh, 0.02, 6);
  const PointLocator locator(mesh, ExtractBoundarySurface(mesh).F);
  for (int n = 0; n < mesh.num_nodes(); ++n) {
    const PointLocation at = locator.Locate(mesh.V.row(n).transpose());
    ASSERT_TRUE(at.inside) << "node " << n;
    int j = 0;
    while (j < 4 && at.nodes[j] != n) ++j;
    ASSERT_LT(j, 4) << "node " << n << " is not a corner of tet " << at.element;
    EXPECT_NEAR(at.weights[j], 1.0, 1e-12);
  }
}

TEST(PointLocator, ProjectsAnOutsidePointOntoTheNearestFace) {
  const TetMesh mesh = testing::MakeBoxMesh({0, 0, 0}, {1, 1, 1}, 2, 2, 2);
  const PointLocator locator(mesh, ExtractBoundarySurface(mesh).F);
  const PointLocation at = locator.Locate({0.3, 0.6, 1.25});
  EXPECT_FALSE(at.inside);
  EXPECT_NEAR(at.distance, 0.25, 1e-14);
  Eigen::Vector3d foot = Eigen::Vector3d::Zero();
  for (int j = 0; j < 3; ++j) foot += at.weights[j] * mesh.V.row(at.nodes[j]).transpose();
  EXPECT_LT((foot - Eigen::Vector3d(0.3, 0.6, 1.0)).norm(), 1e-14);
  // Far away, past a corner: the corner itself.
  const PointLocation corner = locator.Locate({5, 6, 7});
  EXPECT_NEAR(corner.distance, Eigen::Vector3d(4, 5, 6).norm(), 1e-12);
}

}  // namespace
}  // namespace symmat
