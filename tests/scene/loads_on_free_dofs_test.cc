#include "symmat/scene/loads_on_free_dofs.h"

#include <gtest/gtest.h>

#include "symmat/fem/dof_map.h"
#include "symmat/fem/fixed_regions.h"
#include "symmat/symmetry/builtin_groups.h"
#include "tests/support/test_meshes.h"

namespace symmat {
namespace {

// A bar [-2, 2] x [-0.5, 0.5]^2, mirror x = 0, held at both end faces (|x| >= 1.9).
struct BarHeldAtItsEnds {
  TetMesh mesh =
      testing::MakeBoxMesh(Eigen::Vector3d(-2, -0.5, -0.5), Eigen::Vector3d(2, 0.5, 0.5), 8, 2, 2);
  Reflection mirror{Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX()};
  std::unique_ptr<StaticSetup> setup;
  BarHeldAtItsEnds() {
    std::vector<FixedRegion> regions;
    std::string error;
    EXPECT_TRUE(
        ParseFixedRegions("box:-2.1,-1,-1,-1.9,1,1;box:1.9,-1,-1,2.1,1,1", &regions, &error))
        << error;
    setup = StaticSetup::Create(mesh, mirror, regions, MaterialParameters(), nullptr, &error);
    EXPECT_TRUE(setup) << error;
  }
};

TEST(DiscretizeLoadsOnFreeDofs, LeavesOutLoadsThatActOnFixedDofsOnly) {
  BarHeldAtItsEnds bar;
  // outward:2 acts on |x| >= 1.96, the fixed end faces only; the others reach free nodes.
  const std::vector<std::string> names = {"outward:50", "outward:2", "down_ends:2", "gravity"};
  Eigen::MatrixXd forces;
  std::vector<std::string> kept, skipped;
  std::string error;
  ASSERT_TRUE(DiscretizeLoadsOnFreeDofs(*bar.setup, names, LoadIntegration::kNodal, &forces, &kept,
                                        &skipped, &error))
      << error;
  EXPECT_EQ(kept, (std::vector<std::string>{"outward:50", "gravity"}));
  EXPECT_EQ(skipped, (std::vector<std::string>{"outward:2", "down_ends:2"}));
  ASSERT_EQ(forces.rows(), 3 * bar.mesh.num_nodes());
  ASSERT_EQ(forces.cols(), 2);
  // The kept columns are the loads themselves, on every dof.
  Eigen::MatrixXd expected;
  ASSERT_TRUE(DiscretizeNamedLoads({"outward:50", "gravity"}, bar.mesh, bar.mirror,
                                   bar.setup->nodal_volumes(), bar.setup->boundary_areas(),
                                   LoadIntegration::kNodal, &expected, &error));
  EXPECT_EQ(forces, expected);
  EXPECT_GT(RestrictRows(bar.setup->dofs(), forces).col(0).squaredNorm(), 0);
}

TEST(DiscretizeLoadsOnFreeDofs, NamesABadLoad) {
  BarHeldAtItsEnds bar;
  Eigen::MatrixXd forces;
  std::vector<std::string> kept, skipped;
  std::string error;
  EXPECT_FALSE(DiscretizeLoadsOnFreeDofs(*bar.setup, {"outward:50", "spin"},
                                         LoadIntegration::kNodal, &forces, &kept, &skipped,
                                         &error));
  EXPECT_NE(error.find("spin"), std::string::npos) << error;
}

}  // namespace
}  // namespace symmat
