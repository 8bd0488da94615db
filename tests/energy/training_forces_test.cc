#include "symmat/energy/training_forces.h"

#include <gtest/gtest.h>

#include "tests/energy/energy_fixture.h"

namespace symmat {
namespace {

using testing::EnergyScene;

struct TrainingInputs {
  EnergyScene scene{1.0, 1e4, 1};
  const AsymmetryOperator& op() const { return scene.setup->volume_operator(); }
  bool Compute(const TrainingForceOptions& options, TrainingForces* forces,
               std::string* error) const {
    return ComputeTrainingForces(scene.setup->assembler(), scene.S_free, op().row_weights,
                                 scene.setup->FreeDofVolumes(), options, forces, error);
  }
};

TEST(ComputeTrainingForces, ReturnsPositiveIncreasingEigenvaluesWithInverseWeights) {
  const TrainingInputs in;
  TrainingForceOptions options;
  options.num_forces = 12;
  TrainingForces forces;
  std::string error;
  ASSERT_TRUE(in.Compute(options, &forces, &error)) << error;
  ASSERT_EQ(forces.eigenvalues.size(), 12);
  ASSERT_EQ(forces.F.cols(), 12);
  EXPECT_EQ(forces.F.rows(), in.scene.setup->dofs().num_free());
  EXPECT_GT(forces.eigenvalues[0], 0);
  for (int i = 1; i < 12; ++i) EXPECT_GE(forces.eigenvalues[i], forces.eigenvalues[i - 1]);
  for (int i = 0; i < 12; ++i) EXPECT_NEAR(forces.weights[i] * forces.eigenvalues[i], 1.0, 1e-12);
  EXPECT_EQ(forces.num_dofs, in.scene.setup->dofs().num_free());  // kDensity: every free dof
}

TEST(ComputeTrainingForces, GivesModesNearlyInTheKernelOfS) {
  const TrainingInputs in;
  TrainingForceOptions options;
  options.num_forces = 8;
  TrainingForces forces;
  std::string error;
  ASSERT_TRUE(in.Compute(options, &forces, &error)) << error;
  const Eigen::VectorXd volumes = in.scene.setup->FreeDofVolumes();
  const Eigen::VectorXd sqrt_w = in.op().row_weights.cwiseSqrt();
  Eigen::SparseMatrix<double> K;
  in.scene.setup->assembler().Assemble(Eigen::VectorXd::Ones(in.scene.num_tets()), &K);
  const Eigen::SparseMatrix<double> K_full = K.selfadjointView<Eigen::Lower>();
  double largest = 0;
  Eigen::MatrixXd Z(volumes.size(), 8);
  for (int j = 0; j < 8; ++j) {
    const Eigen::VectorXd z = forces.F.col(j).cwiseQuotient(volumes);  // kDensity: f = W_v z
    Z.col(j) = z;
    const double residual =
        sqrt_w.cwiseProduct(in.scene.S_free * z).norm() / std::sqrt(z.dot(volumes.cwiseProduct(z)));
    largest = std::max(largest, residual);
    // The penalty only adds energy: the plain Rayleigh quotient is at most lambda, and most of it.
    const double rayleigh = z.dot(K_full * z) / z.dot(volumes.cwiseProduct(z));
    EXPECT_LE(rayleigh, forces.eigenvalues[j] * (1 + 1e-8));
    EXPECT_GE(rayleigh, 0.5 * forces.eigenvalues[j]);
  }
  EXPECT_NEAR(largest, forces.max_kernel_residual, 1e-9 * largest + 1e-15);
  EXPECT_LT(forces.max_kernel_residual, 0.05);
  // W_v-orthonormal modes.
  const Eigen::MatrixXd gram = Z.transpose() * volumes.asDiagonal() * Z;
  EXPECT_LT((gram - Eigen::MatrixXd::Identity(8, 8)).norm(), 1e-8);
  // A random field is far from the kernel.
  const Eigen::VectorXd r = Eigen::VectorXd::Random(volumes.size());
  const double random_residual =
      sqrt_w.cwiseProduct(in.scene.S_free * r).norm() / std::sqrt(r.dot(volumes.cwiseProduct(r)));
  EXPECT_GT(random_residual, 20 * forces.max_kernel_residual);
}

TEST(ComputeTrainingForces, AStifferPenaltyBringsTheModesCloserToTheKernel) {
  const TrainingInputs in;
  TrainingForceOptions options;
  options.num_forces = 6;
  TrainingForces soft, stiff;
  std::string error;
  options.penalty = 1e2;
  ASSERT_TRUE(in.Compute(options, &soft, &error)) << error;
  options.penalty = 1e6;
  ASSERT_TRUE(in.Compute(options, &stiff, &error)) << error;
  EXPECT_LT(stiff.max_kernel_residual, 0.1 * soft.max_kernel_residual);
}

TEST(ComputeTrainingForces, NodalModelPutsForcesOnlyOnDofsThatSTouches) {
  const TrainingInputs in;
  TrainingForceOptions options;
  options.num_forces = 5;
  options.model = ForceModel::kNodal;
  TrainingForces forces;
  std::string error;
  ASSERT_TRUE(in.Compute(options, &forces, &error)) << error;
  std::vector<bool> touched(in.scene.S_free.cols(), false);
  for (int c = 0; c < in.scene.S_free.outerSize(); ++c)
    for (Eigen::SparseMatrix<double>::InnerIterator it(in.scene.S_free, c); it; ++it)
      touched[it.col()] = true;
  int count = 0;
  for (bool t : touched) count += t;
  EXPECT_EQ(forces.num_dofs, count);
  for (int i = 0; i < forces.F.rows(); ++i) {
    if (!touched[i]) EXPECT_EQ(forces.F.row(i).norm(), 0.0);
  }
}

TEST(ComputeTrainingForces, RefusesAsManyForcesAsDofs) {
  const TrainingInputs in;
  TrainingForceOptions options;
  TrainingForces forces;
  std::string error;
  options.num_forces = in.scene.setup->dofs().num_free();
  EXPECT_FALSE(in.Compute(options, &forces, &error));
  EXPECT_NE(error.find("training forces"), std::string::npos) << error;
  options.num_forces = in.scene.setup->dofs().num_free() + 10;
  EXPECT_FALSE(in.Compute(options, &forces, &error));
  options.num_forces = 0;
  error.clear();
  EXPECT_FALSE(in.Compute(options, &forces, &error));
  EXPECT_NE(error.find("at least 1"), std::string::npos) << error;
}

}  // namespace
}  // namespace symmat
