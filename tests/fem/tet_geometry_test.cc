#include "symmat/fem/tet_geometry.h"

#include <gtest/gtest.h>

#include "tests/support/test_meshes.h"

namespace symmat {
namespace {

Eigen::Matrix<double, 4, 3> UnitCornerTet() {
  Eigen::Matrix<double, 4, 3> X;
  X << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1;
  return X;
}

TEST(TetGeometry, TheUnitCornerTetHasVolumeOneSixthAndSwappingTwoCornersFlipsTheSign) {
  Eigen::Matrix<double, 4, 3> X = UnitCornerTet();
  EXPECT_DOUBLE_EQ(TetVolume(X), 1.0 / 6.0);
  X.row(1).swap(X.row(2));
  EXPECT_DOUBLE_EQ(TetVolume(X), -1.0 / 6.0);
}

TEST(TetGeometry, ShapeGradientsReproduceTheGradientOfAnyLinearFunction) {
  std::srand(7);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Matrix<double, 4, 3> X = Eigen::Matrix<double, 4, 3>::Random();
    const Eigen::Vector3d g = Eigen::Vector3d::Random();
    const double c = 0.3;
    // f(x) = c + g.x at the corners; grad f = sum_i f(x_i) grad lambda_i.
    const Eigen::Vector4d f = (X * g).array() + c;
    const Eigen::Matrix<double, 4, 3> G = TetShapeGradients(X);
    EXPECT_LT((G.transpose() * f - g).norm(), 1e-9 * (1.0 + g.norm()) * G.norm());
    EXPECT_LT(G.colwise().sum().norm(), 1e-12 * G.norm());
    // lambda_i(x_j) = delta_ij: G (x_j - x_0) = e_j - e_0.
    for (int j = 1; j < 4; ++j) {
      Eigen::Vector4d expected = Eigen::Vector4d::Zero();
      expected[j] = 1;
      expected[0] = -1;
      EXPECT_LT((G * (X.row(j) - X.row(0)).transpose() - expected).norm(), 1e-9 * G.norm());
    }
  }
}

TEST(TetGeometry, TetCornersGathersTheNodesOfTheTet) {
  const TetMesh mesh = testing::MakeBoxMesh({0, 0, 0}, {1, 2, 3}, 2, 2, 2);
  for (int t = 0; t < mesh.num_tets(); ++t) {
    const Eigen::Matrix<double, 4, 3> X = TetCorners(mesh, t);
    for (int i = 0; i < 4; ++i) EXPECT_EQ(X.row(i), mesh.V.row(mesh.T(t, i)));
    EXPECT_DOUBLE_EQ(TetVolume(X), testing::SignedTetVolume(mesh, t));
    EXPECT_GT(TetVolume(X), 0.0);
  }
}

}  // namespace
}  // namespace symmat
