#include "symmat/energy/asymmetry_residual.h"

#include <ceres/gradient_checker.h>
#include <ceres/numeric_diff_options.h>
#include <gtest/gtest.h>

#include "symmat/energy/regularizer.h"
#include "tests/energy/energy_fixture.h"

namespace symmat {
namespace {

using testing::EnergyScene;
using testing::RandomInterior;

// Forwards to a cost function but scales its Jacobians by `factor`: a deliberately wrong
// derivative, to show that the checker catches one.
class ScaledJacobian : public ceres::CostFunction {
 public:
  ScaledJacobian(const ceres::CostFunction* inner, double factor) : inner_(inner), factor_(factor) {
    set_num_residuals(inner->num_residuals());
    *mutable_parameter_block_sizes() = inner->parameter_block_sizes();
  }
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    if (!inner_->Evaluate(parameters, residuals, jacobians)) return false;
    if (jacobians == nullptr) return true;
    for (size_t k = 0; k < parameter_block_sizes().size(); ++k) {
      if (jacobians[k] == nullptr) continue;
      for (int i = 0; i < num_residuals() * parameter_block_sizes()[k]; ++i)
        jacobians[k][i] *= factor_;
    }
    return true;
  }

 private:
  const ceres::CostFunction* inner_;
  double factor_;
};

std::vector<const double*> BlockPointers(const Eigen::VectorXd& s) {
  std::vector<const double*> blocks(s.size());
  for (int e = 0; e < s.size(); ++e) blocks[e] = &s[e];
  return blocks;
}

TEST(AsymmetryResidual, PassesCeresGradientCheckerAtARandomInteriorPoint) {
  EnergyScene scene(1.0, 1e4, 3);
  ASSERT_TRUE(scene.energy);
  std::string error;
  const auto residual = AsymmetryResidual::Create(scene.energy.get(), 100'000'000, &error);
  ASSERT_TRUE(residual) << error;
  EXPECT_EQ(residual->num_residuals(), scene.energy->num_residuals());
  EXPECT_EQ(static_cast<int>(residual->parameter_block_sizes().size()), scene.num_tets());
  const Eigen::VectorXd s = RandomInterior(scene.num_tets(), 61);
  const ceres::GradientChecker checker(
      residual.get(), static_cast<const std::vector<const ceres::Manifold*>*>(nullptr),
      ceres::NumericDiffOptions());
  ceres::GradientChecker::ProbeResults results;
  const bool ok = checker.Probe(BlockPointers(s).data(), 1e-5, &results);
  EXPECT_TRUE(ok) << "worst relative error " << results.maximum_relative_error;
}

TEST(AsymmetryResidual, GradientCheckerRejectsAJacobianScaledByTenPercent) {
  EnergyScene scene(1.0, 1e4, 3);
  ASSERT_TRUE(scene.energy);
  std::string error;
  const auto residual = AsymmetryResidual::Create(scene.energy.get(), 100'000'000, &error);
  ASSERT_TRUE(residual) << error;
  const ScaledJacobian wrong(residual.get(), 1.1);
  const Eigen::VectorXd s = RandomInterior(scene.num_tets(), 62);
  const ceres::GradientChecker checker(
      &wrong, static_cast<const std::vector<const ceres::Manifold*>*>(nullptr),
      ceres::NumericDiffOptions());
  ceres::GradientChecker::ProbeResults results;
  EXPECT_FALSE(checker.Probe(BlockPointers(s).data(), 1e-5, &results));
  EXPECT_GT(results.maximum_relative_error, 0.05);
}

TEST(AsymmetryResidual, CreateRefusesAJacobianAboveTheLimit) {
  EnergyScene scene(1.0, 1e4, 3);
  ASSERT_TRUE(scene.energy);
  const int64_t entries = static_cast<int64_t>(scene.energy->num_residuals()) * scene.num_tets();
  std::string error;
  EXPECT_FALSE(AsymmetryResidual::Create(scene.energy.get(), entries - 1, &error));
  EXPECT_NE(error.find("dense Jacobian"), std::string::npos) << error;
  EXPECT_TRUE(AsymmetryResidual::Create(scene.energy.get(), entries, &error));
}

TEST(AsymmetryResidual, ResidualsMatchTheEnergy) {
  EnergyScene scene(1.0, 1e4, 3);
  ASSERT_TRUE(scene.energy);
  std::string error;
  const auto residual = AsymmetryResidual::Create(scene.energy.get(), 100'000'000, &error);
  ASSERT_TRUE(residual) << error;
  const Eigen::VectorXd s = RandomInterior(scene.num_tets(), 63);
  Eigen::VectorXd r(residual->num_residuals());
  ASSERT_TRUE(residual->Evaluate(BlockPointers(s).data(), r.data(), nullptr));
  double value = 0;
  ASSERT_TRUE(scene.energy->Evaluate(s, &value, nullptr, &error)) << error;
  EXPECT_NEAR(r.squaredNorm(), value, 1e-12 * value);
}

TEST(RegularizerResidual, PassesCeresGradientChecker) {
  const RegularizerResidual residual(0.1, 0.03);
  const ceres::GradientChecker checker(
      &residual, static_cast<const std::vector<const ceres::Manifold*>*>(nullptr),
      ceres::NumericDiffOptions());
  for (double s : {0.01, 0.4, 1.0, 1.7}) {
    const double* parameters[] = {&s};
    ceres::GradientChecker::ProbeResults results;
    EXPECT_TRUE(checker.Probe(parameters, 1e-8, &results)) << results.error_log;
    EXPECT_NEAR(results.residuals[0] * results.residuals[0], 0.1 * 0.03 * (s - 1) * (s - 1), 1e-15);
  }
  const ScaledJacobian wrong(&residual, 1.1);
  const ceres::GradientChecker wrong_checker(
      &wrong, static_cast<const std::vector<const ceres::Manifold*>*>(nullptr),
      ceres::NumericDiffOptions());
  const double s = 0.5;
  const double* parameters[] = {&s};
  EXPECT_FALSE(wrong_checker.Probe(parameters, 1e-8, nullptr));
}

}  // namespace
}  // namespace symmat
