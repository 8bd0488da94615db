#include "symmat/dynamics/corotational.h"

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "tests/dynamics/dynamics_fixture.h"

namespace symmat {
namespace testing {
namespace {

Eigen::Matrix3d LargeRotation() {
  return Eigen::AngleAxisd(1.1, Eigen::Vector3d(1, -2, 0.5).normalized()).toRotationMatrix();
}

TEST(PolarRotation, RecoversTheRotationOfAStretchedRotation) {
  const Eigen::Matrix3d Q = LargeRotation();
  Eigen::Matrix3d P;
  P << 1.3, 0.1, 0.0, 0.1, 0.8, 0.2, 0.0, 0.2, 1.1;  // symmetric positive definite stretch
  EXPECT_LT((PolarRotation(Q * P) - Q).norm(), 1e-12);
  EXPECT_NEAR(
      PolarRotation(-Eigen::Matrix3d::Identity() * 0.5 + Eigen::Matrix3d::Zero()).determinant(),
      1.0, 1e-12);
}

TEST(Corotational, RigidRotationGivesNoElasticForce) {
  DynamicsScene scene;
  const Eigen::VectorXd s = UniformVector(scene.mesh.num_tets(), 2, 0.3, 1.0);
  const CorotationalElasticity model(scene.mesh, scene.setup->assembler(), s);
  const Eigen::Matrix3d Q = LargeRotation();
  const Eigen::Vector3d t(0.3, -0.2, 0.7);
  Eigen::VectorXd u(3 * scene.mesh.num_nodes());
  for (int n = 0; n < scene.mesh.num_nodes(); ++n) {
    const Eigen::Vector3d X = scene.mesh.V.row(n).transpose();
    u.segment<3>(3 * n) = Q * X + t - X;
  }
  Eigen::VectorXd forces;
  model.Evaluate(u, &forces, nullptr);
  // Scale: the force the linear model would give for the same displacement.
  Eigen::SparseMatrix<double> K;
  scene.setup->assembler().Assemble(s, &K);
  Eigen::VectorXd free(K.rows());
  for (int i = 0; i < K.rows(); ++i) free[i] = u[scene.setup->dofs().free_to_full[i]];
  const double linear = (K.selfadjointView<Eigen::Lower>() * free).norm();
  EXPECT_LT(forces.norm(), 1e-10 * linear);
  EXPECT_LT(model.Energy(u), 1e-20 * linear * u.norm());
}

void ExpectTheLinearForceAndStiffnessForSmallDisplacements(ConstraintModel constraints) {
  DynamicsScene scene(constraints);
  const Eigen::VectorXd s = UniformVector(scene.mesh.num_tets(), 3, 0.3, 1.0);
  const CorotationalElasticity model(scene.mesh, scene.setup->assembler(), s);
  Eigen::SparseMatrix<double> K, KR;
  scene.setup->assembler().Assemble(s, &K);
  const DofMap& dofs = scene.setup->dofs();
  const Eigen::VectorXd free = 1e-6 * UniformVector(dofs.num_free(), 4, -1, 1);
  const Eigen::VectorXd u = Expand(dofs, free);
  Eigen::VectorXd forces;
  model.Evaluate(u, &forces, &KR);
  const Eigen::VectorXd linear = -(K.selfadjointView<Eigen::Lower>() * free);
  EXPECT_LT((Restrict(dofs, forces) - linear).norm(), 1e-5 * linear.norm());
  EXPECT_LT((Eigen::MatrixXd(KR) - Eigen::MatrixXd(K)).norm(), 1e-5 * Eigen::MatrixXd(K).norm());
  // At a large displacement the two differ: the comparison above can fail (shown without point
  // springs, whose linear force would dominate the difference).
  if (constraints != ConstraintModel::kDirichlet) return;
  Eigen::VectorXd large_forces;
  model.Evaluate(Expand(dofs, 1e5 * free), &large_forces, nullptr);
  EXPECT_GT((Restrict(dofs, large_forces) - 1e5 * linear).norm(), 1e-3 * 1e5 * linear.norm());
}

TEST(Corotational, SmallDisplacementsGiveTheLinearForceAndStiffness) {
  ExpectTheLinearForceAndStiffnessForSmallDisplacements(ConstraintModel::kDirichlet);
}

TEST(Corotational, SmallDisplacementsGiveTheLinearForceAndStiffnessWithPointConstraints) {
  // The springs of the point constraints are in both (linear, not rotated).
  ExpectTheLinearForceAndStiffnessForSmallDisplacements(ConstraintModel::kPointPairs);
}

TEST(Corotational, TheForceIsMinusTheGradientOfTheEnergyWithPointConstraints) {
  DynamicsScene scene(ConstraintModel::kPointPairs);
  ASSERT_FALSE(scene.setup->constraint_points().empty());
  const Eigen::VectorXd s = UniformVector(scene.mesh.num_tets(), 5, 0.3, 1.0);
  const CorotationalElasticity model(scene.mesh, scene.setup->assembler(), s);
  const Eigen::VectorXd u = 0.05 * UniformVector(3 * scene.mesh.num_nodes(), 6, -1, 1);
  const Eigen::VectorXd d = UniformVector(3 * scene.mesh.num_nodes(), 7, -1, 1);
  Eigen::VectorXd forces;
  model.Evaluate(u, &forces, nullptr);
  const double h = 1e-6;
  const double fd = (model.Energy(u + h * d) - model.Energy(u - h * d)) / (2 * h);
  EXPECT_NEAR(-forces.dot(d), fd, 1e-5 * std::abs(fd));
}

}  // namespace
}  // namespace testing
}  // namespace symmat
