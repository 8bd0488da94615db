#include "symmat/mesh/validate_mesh.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "tests/support/test_meshes.h"

namespace symmat {
namespace {

TetMesh Box() {
  return testing::MakeBoxMesh(Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones(), 2, 2, 2);
}

// Validates and expects failure; returns the message.
std::string Error(TetMesh mesh) {
  MeshValidationReport report;
  std::string error;
  EXPECT_FALSE(ValidateMesh("box.msh", &mesh, &report, &error));
  return error;
}

bool Contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(ValidateMesh, AcceptsAGoodMeshWithoutWarnings) {
  TetMesh mesh = Box();
  const TetMesh original = mesh;
  MeshValidationReport report;
  std::string error;
  ASSERT_TRUE(ValidateMesh("box.msh", &mesh, &report, &error)) << error;
  EXPECT_TRUE(report.warnings.empty());
  EXPECT_EQ(report.num_reoriented, 0);
  EXPECT_TRUE(mesh.T == original.T);
}

TEST(ValidateMesh, RejectsEmptyMesh) {
  TetMesh mesh = Box();
  mesh.T.resize(0, 4);
  EXPECT_PRED2(Contains, Error(mesh), "box.msh: the mesh has no tetrahedra");
}

TEST(ValidateMesh, RejectsNonFiniteCoordinatesNamingTheNode) {
  TetMesh mesh = Box();
  mesh.V(5, 1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_PRED2(Contains, Error(mesh), "box.msh: node 5 has a non-finite coordinate");
  mesh = Box();
  mesh.V(7, 2) = std::numeric_limits<double>::infinity();
  EXPECT_PRED2(Contains, Error(mesh), "node 7 has a non-finite coordinate");
}

TEST(ValidateMesh, RejectsIndicesOutOfRangeNamingTheElement) {
  TetMesh mesh = Box();
  mesh.T(3, 2) = mesh.num_nodes();
  EXPECT_PRED2(Contains, Error(mesh), "box.msh: element 3 references node 27, but the mesh has 27");
  mesh = Box();
  mesh.T(4, 0) = -1;
  EXPECT_PRED2(Contains, Error(mesh), "element 4 references node -1");
}

TEST(ValidateMesh, RejectsRepeatedNodeInATet) {
  TetMesh mesh = Box();
  mesh.T(6, 3) = mesh.T(6, 1);
  EXPECT_PRED2(Contains, Error(mesh),
               "box.msh: element 6 uses node " + std::to_string(mesh.T(6, 1)) + " twice");
}

TEST(ValidateMesh, RejectsZeroVolumeRelativeToSize) {
  // A sliver whose height is 1e-14 of its size is degenerate at any scale...
  for (double scale : {1e-8, 1.0, 1e8}) {
    TetMesh mesh;
    mesh.V.resize(4, 3);
    mesh.V << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0.3, 0.3, 1e-14;
    mesh.V *= scale;
    mesh.T.resize(1, 4);
    mesh.T << 0, 1, 2, 3;
    EXPECT_PRED2(Contains, Error(mesh), "box.msh: element 0 is degenerate (zero volume)");
    // ...while a flat but valid one, 1e-6 thick, is accepted at any scale.
    mesh.V(3, 2) = 1e-6 * scale;
    MeshValidationReport report;
    std::string error;
    EXPECT_TRUE(ValidateMesh("box.msh", &mesh, &report, &error)) << error;
  }
}

TEST(ValidateMesh, ReorientsInvertedTetsWithAWarning) {
  TetMesh mesh = Box();
  std::swap(mesh.T(3, 0), mesh.T(3, 1));
  std::swap(mesh.T(10, 2), mesh.T(10, 3));
  MeshValidationReport report;
  std::string error;
  ASSERT_TRUE(ValidateMesh("box.msh", &mesh, &report, &error)) << error;
  EXPECT_EQ(report.num_reoriented, 2);
  ASSERT_EQ(report.warnings.size(), 1u);
  EXPECT_PRED2(Contains, report.warnings[0],
               "box.msh: reoriented 2 inverted elements (first: element 3)");
  for (int t = 0; t < mesh.num_tets(); ++t) EXPECT_GT(testing::SignedTetVolume(mesh, t), 0) << t;
}

TEST(ValidateMesh, LeavesMeshUnchangedOnError) {
  TetMesh mesh = Box();
  std::swap(mesh.T(3, 0), mesh.T(3, 1));
  mesh.T(20, 0) = 1000;
  const TetMesh before = mesh;
  MeshValidationReport report;
  std::string error;
  EXPECT_FALSE(ValidateMesh("box.msh", &mesh, &report, &error));
  EXPECT_TRUE(mesh.T == before.T);
}

TEST(ValidateMesh, WarnsAboutDuplicateAndUnreferencedNodesWithoutChangingThem) {
  TetMesh mesh = Box();
  const int n = mesh.num_nodes();
  mesh.V.conservativeResize(n + 3, 3);
  mesh.V.row(n) = mesh.V.row(4);
  mesh.V.row(n + 1) = mesh.V.row(9) + Eigen::RowVector3d(1e-13, 0, 0);  // within 1e-12 * diag
  mesh.V.row(n + 2) = mesh.V.row(9) + Eigen::RowVector3d(1e-9, 0, 0);   // distinct
  const TetMesh before = mesh;
  MeshValidationReport report;
  std::string error;
  ASSERT_TRUE(ValidateMesh("box.msh", &mesh, &report, &error)) << error;
  EXPECT_EQ(report.num_duplicate_nodes, 2);
  EXPECT_EQ(report.num_unreferenced_nodes, 3);
  ASSERT_EQ(report.warnings.size(), 2u);
  EXPECT_PRED2(Contains, report.warnings[0],
               "box.msh: 2 duplicate nodes (first: node 27 coincides with node 4)");
  EXPECT_PRED2(Contains, report.warnings[1],
               "box.msh: 3 nodes are not used by any element (first: node 27)");
  EXPECT_TRUE(mesh.V == before.V);
  EXPECT_TRUE(mesh.T == before.T);
}

TEST(ValidateMesh, FindsDuplicatesInALargeMeshQuickly) {
  TetMesh mesh = testing::MakeBoxMesh(Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones(), 40, 40, 40);
  MeshValidationReport report;
  std::string error;
  ASSERT_TRUE(ValidateMesh("big.msh", &mesh, &report, &error)) << error;
  EXPECT_EQ(report.num_duplicate_nodes, 0);
  EXPECT_EQ(mesh.num_tets(), 6 * 40 * 40 * 40);
}

}  // namespace
}  // namespace symmat
