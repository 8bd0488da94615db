#include "symmat/energy/regularizer.h"

#include <gtest/gtest.h>

#include "tests/energy/energy_fixture.h"

namespace symmat {
namespace {

TEST(Regularizer, IsTheVolumeWeightedMeanSquaredDistanceFromOne) {
  const Eigen::Vector3d volumes(1, 2, 5);
  const Regularizer regularizer(volumes);
  EXPECT_EQ(regularizer.Value(Eigen::Vector3d::Ones()), 0.0);
  EXPECT_NEAR(regularizer.Value(Eigen::Vector3d(0, 1, 1)), 1.0 / 8, 1e-15);
  EXPECT_NEAR(regularizer.Value(Eigen::Vector3d(0.5, 0.5, 0.5)), 0.25, 1e-15);
  EXPECT_NEAR(regularizer.relative_volume(2), 5.0 / 8, 1e-15);
  EXPECT_LT((regularizer.HessianDiagonal() - Eigen::Vector3d(2, 4, 10) / 8).norm(), 1e-15);
  // Unitless: volumes in other units give the same value.
  EXPECT_NEAR(Regularizer(1e9 * volumes).Value(Eigen::Vector3d(0, 0.3, 0.7)),
              regularizer.Value(Eigen::Vector3d(0, 0.3, 0.7)), 1e-15);
}

TEST(Regularizer, AddGradientMatchesCentralDifferences) {
  const Eigen::VectorXd volumes = testing::RandomInterior(20, 1, 0.1, 2.0);
  const Regularizer regularizer(volumes);
  const Eigen::VectorXd s = testing::RandomInterior(20, 2);
  Eigen::VectorXd gradient = Eigen::VectorXd::Constant(20, 0.5);  // AddGradient adds
  regularizer.AddGradient(s, 0.1, &gradient);
  for (int e = 0; e < 20; ++e) {
    Eigen::VectorXd sp = s, sm = s;
    sp[e] += 1e-6;
    sm[e] -= 1e-6;
    const double fd = 0.1 * (regularizer.Value(sp) - regularizer.Value(sm)) / 2e-6;
    EXPECT_NEAR(gradient[e] - 0.5, fd, 1e-9);
  }
}

}  // namespace
}  // namespace symmat
