#include "symmat/fem/nodal_weights.h"

#include <gtest/gtest.h>

#include "symmat/mesh/boundary_surface.h"
#include "tests/support/test_meshes.h"

namespace symmat {
namespace {

TEST(NodalWeights, TetVolumesAndNodalVolumesSumToTheVolumeOfTheBox) {
  const TetMesh mesh = testing::MakeBoxMesh({-1, 0, 2}, {2, 1, 4}, 5, 3, 4);
  const double volume = 3.0 * 1.0 * 2.0;
  EXPECT_NEAR(TetVolumes(mesh).sum(), volume, 1e-12 * volume);
  EXPECT_NEAR(NodalVolumes(mesh).sum(), volume, 1e-12 * volume);
  EXPECT_GT(NodalVolumes(mesh).minCoeff(), 0.0);
}

TEST(NodalWeights, NodalVolumesOfAJitteredMeshSumToItsTetVolumes) {
  TetMesh mesh = testing::MakeBoxMesh({0, 0, 0}, {1, 1, 1}, 4, 4, 4);
  testing::JitterNodes(&mesh, 0.05, 3);
  const double volume = TetVolumes(mesh).sum();
  EXPECT_NEAR(NodalVolumes(mesh).sum(), volume, 1e-12 * volume);
}

TEST(NodalWeights, LumpedMassIsDensityTimesNodalVolume) {
  const TetMesh mesh = testing::MakeBoxMesh({0, 0, 0}, {1, 2, 1}, 2, 3, 2);
  EXPECT_LT((LumpedMass(mesh, 7.5) - 7.5 * NodalVolumes(mesh)).norm(), 1e-15);
}

TEST(NodalWeights, BoundaryAreasSumToTheSurfaceAreaOfABoxAndVanishInside) {
  const TetMesh mesh = testing::MakeBoxMesh({0, 0, 0}, {3, 1, 2}, 6, 2, 4);
  const Eigen::MatrixX3i F = ExtractBoundarySurface(mesh).F;
  EXPECT_EQ(F.rows(), 2 * 2 * (6 * 2 + 2 * 4 + 6 * 4));
  const Eigen::VectorXd areas = BoundaryNodeAreas(mesh, F);
  const double surface = 2.0 * (3 * 1 + 1 * 2 + 3 * 2);
  EXPECT_NEAR(areas.sum(), surface, 1e-12 * surface);
  for (int n = 0; n < mesh.num_nodes(); ++n) {
    const Eigen::Vector3d x = mesh.V.row(n);
    const bool inside = x.x() > 1e-9 && x.x() < 3 - 1e-9 && x.y() > 1e-9 && x.y() < 1 - 1e-9 &&
                        x.z() > 1e-9 && x.z() < 2 - 1e-9;
    if (inside) {
      EXPECT_EQ(areas[n], 0.0) << "node " << n;
    } else {
      EXPECT_GT(areas[n], 0.0) << "node " << n;
    }
  }
}

}  // namespace
}  // namespace symmat
