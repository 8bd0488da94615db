// A small asymmetric scene for the dynamics tests: the mirrored box of the energy tests
// (jittered after mirroring, so the mesh is not symmetric) with the slab |x| <= 0.15 fixed.
#ifndef SYMMAT_TESTS_DYNAMICS_DYNAMICS_FIXTURE_H_
#define SYMMAT_TESTS_DYNAMICS_DYNAMICS_FIXTURE_H_

#include <memory>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "symmat/fem/fixed_regions.h"
#include "symmat/scene/static_setup.h"
#include "symmat/symmetry/builtin_groups.h"
#include "symmat/symmetry/symmetric_loads.h"
#include "tests/symmetry/symmetric_meshes.h"

namespace symmat {
namespace testing {

struct DynamicsScene {
  TetMesh mesh;
  Reflection mirror{Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX()};
  std::unique_ptr<StaticSetup> setup;

  explicit DynamicsScene(ConstraintModel constraints = ConstraintModel::kDirichlet)
      : mesh(MirroredHalfBox(4, 2, 2, 0.0)) {
    JitterNodes(&mesh, 0.02, 17);
    std::vector<FixedRegion> regions;
    std::string error;
    EXPECT_TRUE(ParseFixedRegions("slab:0,0,0:1,0,0:0.15", &regions, &error)) << error;
    setup = StaticSetup::Create(mesh, mirror, regions, MaterialParameters{}, nullptr, &error,
                                constraints);
    EXPECT_TRUE(setup) << error;
  }

  // Nodal forces 3 #V of the named symmetric load.
  Eigen::VectorXd Load(const std::string& name) const {
    SymmetricLoad load;
    std::string error;
    EXPECT_TRUE(MakeSymmetricLoad(name, mesh, mirror, &load, &error)) << error;
    return DiscretizeLoad(mesh, load.density, setup->nodal_volumes());
  }
};

inline Eigen::VectorXd UniformVector(int n, unsigned seed, double lo, double hi) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(lo, hi);
  Eigen::VectorXd x(n);
  for (int i = 0; i < n; ++i) x[i] = u(rng);
  return x;
}

}  // namespace testing
}  // namespace symmat

#endif  // SYMMAT_TESTS_DYNAMICS_DYNAMICS_FIXTURE_H_
