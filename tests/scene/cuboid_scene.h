// The scene the tests of the static step share: scenes/cuboid_1k.msh under its mirror x = 0,
// held on the slab |x| <= 0.3 (exact Dirichlet unless asked otherwise), the default material.
#ifndef SYMMAT_TESTS_SCENE_CUBOID_SCENE_H_
#define SYMMAT_TESTS_SCENE_CUBOID_SCENE_H_

#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "symmat/fem/fixed_regions.h"
#include "symmat/scene/static_setup.h"
#include "symmat/symmetry/builtin_groups.h"
#include "tests/symmetry/symmetric_meshes.h"

namespace symmat {
namespace testing {

struct CuboidScene {
  TetMesh mesh = ReadSceneMesh("cuboid_1k.msh");
  Reflection mirror{Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX()};
  std::unique_ptr<StaticSetup> setup;

  explicit CuboidScene(ConstraintModel constraints = ConstraintModel::kDirichlet) {
    std::vector<FixedRegion> regions;
    std::string error;
    EXPECT_TRUE(ParseFixedRegions("slab:0,0,0:1,0,0:0.3", &regions, &error)) << error;
    setup = StaticSetup::Create(mesh, mirror, regions, MaterialParameters(), nullptr, &error,
                                constraints);
    EXPECT_TRUE(setup) << error;
  }
};

}  // namespace testing
}  // namespace symmat

#endif  // SYMMAT_TESTS_SCENE_CUBOID_SCENE_H_
