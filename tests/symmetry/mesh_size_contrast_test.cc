#include "symmat/symmetry/mesh_size_contrast.h"

#include <gtest/gtest.h>

#include "symmat/mesh/boundary_surface.h"
#include "symmat/symmetry/builtin_groups.h"
#include "tests/support/test_meshes.h"
#include "tests/symmetry/symmetric_meshes.h"

namespace symmat {
namespace {

MeshSizeContrast Measure(const TetMesh& mesh, const SymmetryGroup& group) {
  const PointLocator locator(mesh, ExtractBoundarySurface(mesh).F);
  return MeasureMeshSizeContrast(mesh, locator, group);
}

TEST(MeshSizeContrast, IsOneOnAMeshThatIsSymmetricByConstruction) {
  const MeshSizeContrast c = Measure(testing::MirroredHalfBox(),
                                     Reflection(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX()));
  EXPECT_NEAR(c.median, 1.0, 1e-9);
  EXPECT_NEAR(c.max, 1.0, 1e-9);
  const MeshSizeContrast r =
      Measure(testing::RotatedQuadrantBox(),
              CyclicRotation(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), 4));
  EXPECT_NEAR(r.max, 1.0, 1e-9);
}

TEST(MeshSizeContrast, IsTheRatioOfTheElementSizesOfTwoHalvesMeshedApart) {
  const Reflection mirror(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX());
  const MeshSizeContrast c = Measure(testing::TwoStructuredHalves(2, 6), mirror);
  // Away from x = 0 a node and its image lie in halves of sizes in the ratio 3; images of nodes
  // on the plane itself may land in either half (contrast 1 or 3).
  EXPECT_NEAR(c.median, 3.0, 1e-9);
  EXPECT_NEAR(c.percentile95, 3.0, 1e-9);
  EXPECT_NEAR(c.max, 3.0, 1e-9);
  EXPECT_GE(c.max_node, 0);
  EXPECT_NEAR(Measure(testing::TwoStructuredHalves(3, 3), mirror).max, 1.0, 1e-9);
}

}  // namespace
}  // namespace symmat
