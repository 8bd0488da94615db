#include "symmat/mesh/boundary_surface.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "tests/support/test_meshes.h"

namespace symmat {
namespace {

Eigen::Vector3d Row(const TetMesh& mesh, int n) { return mesh.V.row(n).transpose(); }

TEST(BoundarySurface, BoxHasTwoTrianglesPerBoundarySquare) {
  const int nx = 2, ny = 3, nz = 4;
  TetMesh mesh =
      testing::MakeBoxMesh(Eigen::Vector3d(-1, 0, 2), Eigen::Vector3d(1, 3, 3), nx, ny, nz);
  testing::JitterNodes(&mesh, 0.02, 5);
  const BoundarySurface surface = ExtractBoundarySurface(mesh);
  EXPECT_EQ(surface.F.rows(), 2 * 2 * (nx * ny + ny * nz + nx * nz));
  EXPECT_EQ(surface.face_tet.size(), surface.F.rows());
  // All nodes but the (nx-1)(ny-1)(nz-1) interior ones, sorted and unique.
  EXPECT_EQ(static_cast<int>(surface.nodes.size()),
            mesh.num_nodes() - (nx - 1) * (ny - 1) * (nz - 1));
  EXPECT_TRUE(std::is_sorted(surface.nodes.begin(), surface.nodes.end()));
  EXPECT_TRUE(std::adjacent_find(surface.nodes.begin(), surface.nodes.end()) ==
              surface.nodes.end());
}

TEST(BoundarySurface, NormalsPointOutward) {
  TetMesh mesh = testing::MakeBoxMesh(Eigen::Vector3d::Zero(), Eigen::Vector3d(1, 2, 3), 3, 2, 2);
  testing::JitterNodes(&mesh, 0.03, 11);
  const BoundarySurface surface = ExtractBoundarySurface(mesh);
  Eigen::Vector3d total = Eigen::Vector3d::Zero();
  double total_area = 0;
  for (Eigen::Index f = 0; f < surface.F.rows(); ++f) {
    const Eigen::Vector3d a = Row(mesh, surface.F(f, 0)), b = Row(mesh, surface.F(f, 1)),
                          c = Row(mesh, surface.F(f, 2));
    const Eigen::Vector3d area_normal = 0.5 * (b - a).cross(c - a);
    total += area_normal;
    total_area += area_normal.norm();
    const int t = surface.face_tet(f);
    Eigen::Vector3d tet_centroid = Eigen::Vector3d::Zero();
    for (int j = 0; j < 4; ++j) tet_centroid += Row(mesh, mesh.T(t, j)) / 4;
    EXPECT_GT(area_normal.dot((a + b + c) / 3 - tet_centroid), 0) << "face " << f;
  }
  // A closed surface: the area-weighted normals cancel.
  EXPECT_LT(total.norm(), 1e-12 * total_area);
}

TEST(BoundarySurface, SingleTetIsAllBoundary) {
  TetMesh mesh;
  mesh.V.resize(4, 3);
  mesh.V << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1;
  mesh.T.resize(1, 4);
  mesh.T << 0, 1, 2, 3;
  const BoundarySurface surface = ExtractBoundarySurface(mesh);
  ASSERT_EQ(surface.F.rows(), 4);
  EXPECT_EQ(surface.nodes, (std::vector<int>{0, 1, 2, 3}));
  EXPECT_EQ(surface.face_tet, Eigen::VectorXi::Zero(4));
}

}  // namespace
}  // namespace symmat
