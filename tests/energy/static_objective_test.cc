#include "symmat/energy/static_objective.h"

#include <gtest/gtest.h>

#include "tests/energy/energy_fixture.h"

namespace symmat {
namespace {

using testing::EnergyScene;
using testing::RandomDirection;
using testing::RandomInterior;

TEST(StaticObjective, GradientMatchesCentralDifferencesAlongRandomDirections) {
  EnergyScene scene;
  ASSERT_TRUE(scene.energy);
  const Regularizer regularizer(scene.setup->tet_volumes());
  const StaticObjective objective(scene.energy.get(), &regularizer, 0.1);
  ASSERT_EQ(objective.NumParameters(), scene.num_tets());
  auto cost = [&](const Eigen::VectorXd& s) {
    double c = 0;
    EXPECT_TRUE(objective.Evaluate(s.data(), &c, nullptr)) << objective.last_error();
    return c;
  };
  for (unsigned trial = 0; trial < 3; ++trial) {
    const Eigen::VectorXd s = RandomInterior(scene.num_tets(), 70 + trial);
    const Eigen::VectorXd d = RandomDirection(scene.num_tets(), 80 + trial);
    double c = 0;
    Eigen::VectorXd gradient(scene.num_tets());
    ASSERT_TRUE(objective.Evaluate(s.data(), &c, gradient.data())) << objective.last_error();
    const double h = 1e-5;
    const double fd = (cost(s + h * d) - cost(s - h * d)) / (2 * h);
    EXPECT_NEAR(gradient.dot(d), fd, 1e-5 * std::abs(fd));
  }
}

TEST(StaticObjective, IsTheAsymmetryPlusTheWeightedRegularizer) {
  EnergyScene scene;
  ASSERT_TRUE(scene.energy);
  const Regularizer regularizer(scene.setup->tet_volumes());
  const StaticObjective objective(scene.energy.get(), &regularizer, 0.25);
  const Eigen::VectorXd ones = Eigen::VectorXd::Ones(scene.num_tets());
  double c = 0;
  ASSERT_TRUE(objective.Evaluate(ones.data(), &c, nullptr));
  EXPECT_NEAR(c, 1.0, 1e-13);
  const Eigen::VectorXd s = RandomInterior(scene.num_tets(), 90);
  ASSERT_TRUE(objective.Evaluate(s.data(), &c, nullptr));
  double asymmetry = 0;
  std::string error;
  ASSERT_TRUE(scene.energy->Evaluate(s, &asymmetry, nullptr, &error));
  EXPECT_NEAR(objective.last_asymmetry(), asymmetry, 1e-14);
  EXPECT_NEAR(c, asymmetry + 0.25 * regularizer.Value(s), 1e-13);
}

TEST(StaticObjective, ReportsAnInfeasiblePointAsAFailedEvaluationWithAReason) {
  EnergyScene scene;
  ASSERT_TRUE(scene.energy);
  const Regularizer regularizer(scene.setup->tet_volumes());
  const StaticObjective objective(scene.energy.get(), &regularizer, 0.1);
  const Eigen::VectorXd s = Eigen::VectorXd::Constant(scene.num_tets(), -0.5);
  double c = 0;
  Eigen::VectorXd gradient(scene.num_tets());
  EXPECT_FALSE(objective.Evaluate(s.data(), &c, gradient.data()));
  EXPECT_FALSE(objective.last_error().empty());
}

}  // namespace
}  // namespace symmat
