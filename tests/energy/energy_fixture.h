// A small asymmetric scene for the energy tests: a box mirrored about x = 0 and jittered after
// mirroring (so the mesh is not symmetric), the slab |x| <= 0.15 fixed, the volume operator's
// S on the free dofs and a few training forces.
#ifndef SYMMAT_TESTS_ENERGY_ENERGY_FIXTURE_H_
#define SYMMAT_TESTS_ENERGY_ENERGY_FIXTURE_H_

#include <memory>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "symmat/energy/asymmetry_energy.h"
#include "symmat/energy/training_forces.h"
#include "symmat/fem/fixed_regions.h"
#include "symmat/scene/static_setup.h"
#include "symmat/symmetry/builtin_groups.h"
#include "tests/symmetry/symmetric_meshes.h"

namespace symmat {
namespace testing {

inline TetMesh AsymmetricMirroredBox(double length_scale = 1.0) {
  TetMesh mesh = MirroredHalfBox(4, 2, 2, /*jitter=*/0.0);
  JitterNodes(&mesh, 0.02, 17);
  mesh.V *= length_scale;
  return mesh;
}

struct EnergyScene {
  TetMesh mesh;
  Reflection mirror{Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX()};
  std::unique_ptr<StaticSetup> setup;
  Eigen::SparseMatrix<double> S_free;
  TrainingForces training;
  std::unique_ptr<AsymmetryEnergy> energy;

  // length_scale, modulus: to test unit invariance. forces: if not null, use these training
  // forces instead of computing them.
  explicit EnergyScene(double length_scale = 1.0, double modulus = 1e4, int num_forces = 6,
                       const TrainingForces* forces = nullptr)
      : mesh(AsymmetricMirroredBox(length_scale)) {
    std::vector<FixedRegion> regions;
    std::string error;
    EXPECT_TRUE(ParseFixedRegions("slab:0,0,0:1,0,0:" + std::to_string(0.15 * length_scale),
                                  &regions, &error))
        << error;
    MaterialParameters material;
    material.youngs_modulus = modulus;
    setup = StaticSetup::Create(mesh, mirror, regions, material, nullptr, &error);
    EXPECT_TRUE(setup) << error;
    if (!setup) return;
    const AsymmetryOperator& op = setup->volume_operator();
    S_free = RestrictColumns(setup->dofs(), op.S);
    if (forces != nullptr) {
      training = *forces;
    } else {
      TrainingForceOptions options;
      options.num_forces = num_forces;
      EXPECT_TRUE(ComputeTrainingForces(setup->assembler(), S_free, op.row_weights,
                                        setup->FreeDofVolumes(), options, &training, &error))
          << error;
    }
    energy = std::make_unique<AsymmetryEnergy>(mesh, &setup->assembler(), S_free, op.row_weights,
                                               training.F, training.weights);
    EXPECT_TRUE(energy->Initialize(&error)) << error;
  }
  int num_tets() const { return mesh.num_tets(); }
};

inline Eigen::VectorXd RandomInterior(int n, unsigned seed, double lo = 0.3, double hi = 0.9) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(lo, hi);
  Eigen::VectorXd s(n);
  for (int i = 0; i < n; ++i) s[i] = u(rng);
  return s;
}

inline Eigen::VectorXd RandomDirection(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal;
  Eigen::VectorXd d(n);
  for (int i = 0; i < n; ++i) d[i] = normal(rng);
  return d / d.norm();
}

}  // namespace testing
}  // namespace symmat

#endif  // SYMMAT_TESTS_ENERGY_ENERGY_FIXTURE_H_
