#include "symmat/energy/asymmetry_energy.h"

#include <cmath>

#include <gtest/gtest.h>

#include "tests/energy/energy_fixture.h"

namespace symmat {
namespace {

using testing::EnergyScene;
using testing::RandomDirection;
using testing::RandomInterior;

double Value(AsymmetryEnergy* energy, const Eigen::VectorXd& s) {
  double value = 0;
  std::string error;
  EXPECT_TRUE(energy->Evaluate(s, &value, nullptr, &error)) << error;
  return value;
}

TEST(AsymmetryEnergy, IsOneAtUnitScales) {
  EnergyScene scene;
  ASSERT_TRUE(scene.energy);
  EXPECT_GT(scene.energy->reference_value(), 0);
  EXPECT_NEAR(Value(scene.energy.get(), Eigen::VectorXd::Ones(scene.num_tets())), 1.0, 1e-13);
  // And something else elsewhere.
  EXPECT_GT(std::abs(Value(scene.energy.get(), RandomInterior(scene.num_tets(), 1)) - 1.0), 1e-3);
}

TEST(AsymmetryEnergy, GradientMatchesCentralDifferencesAlongRandomDirections) {
  EnergyScene scene;
  ASSERT_TRUE(scene.energy);
  for (unsigned trial = 0; trial < 4; ++trial) {
    const Eigen::VectorXd s = RandomInterior(scene.num_tets(), 10 + trial);
    const Eigen::VectorXd d = RandomDirection(scene.num_tets(), 20 + trial);
    double value = 0;
    Eigen::VectorXd gradient;
    std::string error;
    ASSERT_TRUE(scene.energy->Evaluate(s, &value, &gradient, &error)) << error;
    ASSERT_EQ(gradient.size(), scene.num_tets());
    const double h = 1e-5;
    const double fd =
        (Value(scene.energy.get(), s + h * d) - Value(scene.energy.get(), s - h * d)) / (2 * h);
    const double analytic = gradient.dot(d);
    EXPECT_NEAR(analytic, fd, 1e-5 * std::abs(fd)) << "trial " << trial;
    EXPECT_GT(std::abs(fd), 1e-6 * value);
  }
}

TEST(AsymmetryEnergy, GradientMatchesCentralDifferencesPerElement) {
  EnergyScene scene;
  ASSERT_TRUE(scene.energy);
  const Eigen::VectorXd s = RandomInterior(scene.num_tets(), 3);
  double value = 0;
  Eigen::VectorXd gradient;
  std::string error;
  ASSERT_TRUE(scene.energy->Evaluate(s, &value, &gradient, &error)) << error;
  const double scale = gradient.lpNorm<Eigen::Infinity>();
  for (int e = 0; e < scene.num_tets(); e += 17) {
    Eigen::VectorXd sp = s, sm = s;
    const double h = 1e-5;
    sp[e] += h;
    sm[e] -= h;
    const double fd = (Value(scene.energy.get(), sp) - Value(scene.energy.get(), sm)) / (2 * h);
    EXPECT_NEAR(gradient[e], fd, 1e-5 * std::abs(fd) + 1e-8 * scale) << "element " << e;
  }
}

TEST(AsymmetryEnergy, ResidualsSquaredNormEqualsTheValue) {
  EnergyScene scene;
  ASSERT_TRUE(scene.energy);
  for (unsigned trial = 0; trial < 3; ++trial) {
    const Eigen::VectorXd s = trial == 0 ? Eigen::VectorXd::Ones(scene.num_tets())
                                         : RandomInterior(scene.num_tets(), trial);
    Eigen::VectorXd r(scene.energy->num_residuals());
    std::string error;
    ASSERT_TRUE(scene.energy->EvaluateResiduals(s, r.data(), nullptr, &error)) << error;
    const double value = Value(scene.energy.get(), s);
    EXPECT_NEAR(r.squaredNorm(), value, 1e-12 * value);
  }
}

TEST(AsymmetryEnergy, ResidualJacobianGivesTheGradient) {
  EnergyScene scene;
  ASSERT_TRUE(scene.energy);
  const Eigen::VectorXd s = RandomInterior(scene.num_tets(), 4);
  const int m = scene.energy->num_residuals(), n = scene.num_tets();
  Eigen::VectorXd r(m);
  Eigen::MatrixXd J(m, n);
  std::string error;
  ASSERT_TRUE(scene.energy->EvaluateResiduals(s, r.data(), J.data(), &error)) << error;
  double value = 0;
  Eigen::VectorXd gradient;
  ASSERT_TRUE(scene.energy->Evaluate(s, &value, &gradient, &error)) << error;
  const Eigen::VectorXd from_jacobian = 2.0 * J.transpose() * r;
  EXPECT_LT((from_jacobian - gradient).norm(), 1e-9 * gradient.norm());
}

TEST(AsymmetryEnergy, GaussNewtonDiagonalWithManyProbesApproachesTheExactDiagonal) {
  EnergyScene scene;
  ASSERT_TRUE(scene.energy);
  const Eigen::VectorXd s = Eigen::VectorXd::Ones(scene.num_tets());
  const int m = scene.energy->num_residuals(), n = scene.num_tets();
  Eigen::VectorXd r(m);
  Eigen::MatrixXd J(m, n);
  std::string error;
  ASSERT_TRUE(scene.energy->EvaluateResiduals(s, r.data(), J.data(), &error)) << error;
  const Eigen::VectorXd exact = 2.0 * J.colwise().squaredNorm().transpose();
  Eigen::VectorXd estimate, rough;
  ASSERT_TRUE(scene.energy->GaussNewtonDiagonal(s, 400, 5, &estimate, &error)) << error;
  ASSERT_TRUE(scene.energy->GaussNewtonDiagonal(s, 4, 5, &rough, &error)) << error;
  ASSERT_EQ(estimate.size(), n);
  EXPECT_GE(estimate.minCoeff(), 0.0);
  const double error_400 = (estimate - exact).norm() / exact.norm();
  const double error_4 = (rough - exact).norm() / exact.norm();
  EXPECT_LT(error_400, 0.15);
  EXPECT_LT(error_400, error_4);
  // Element by element, most are close.
  int close = 0;
  for (int e = 0; e < n; ++e) close += std::abs(estimate[e] - exact[e]) <= 0.3 * exact[e];
  EXPECT_GT(close, 0.9 * n);
  // Deterministic per seed.
  Eigen::VectorXd again;
  ASSERT_TRUE(scene.energy->GaussNewtonDiagonal(s, 400, 5, &again, &error)) << error;
  EXPECT_EQ(again, estimate);
}

TEST(AsymmetryEnergy, IsUnchangedWhenLengthsAreScaledByAThousand) {
  EnergyScene base;
  ASSERT_TRUE(base.energy);
  // The same training forces (free-dof vectors) on the scaled mesh: F(s) scales uniformly, the
  // normalized value must not.
  EnergyScene scaled(1000.0, 1e4, 6, &base.training);
  ASSERT_TRUE(scaled.energy);
  ASSERT_EQ(scaled.setup->dofs().num_free(), base.setup->dofs().num_free());
  EXPECT_GT(std::abs(std::log10(scaled.energy->reference_value() / base.energy->reference_value())),
            1.0);
  for (unsigned trial = 0; trial < 2; ++trial) {
    const Eigen::VectorXd s = RandomInterior(base.num_tets(), 30 + trial);
    double v0 = 0, v1 = 0;
    Eigen::VectorXd g0, g1;
    std::string error;
    ASSERT_TRUE(base.energy->Evaluate(s, &v0, &g0, &error)) << error;
    ASSERT_TRUE(scaled.energy->Evaluate(s, &v1, &g1, &error)) << error;
    EXPECT_NEAR(v1, v0, 1e-8 * v0);
    EXPECT_LT((g1 - g0).norm(), 1e-8 * g0.norm());
  }
}

TEST(AsymmetryEnergy, IsUnchangedWhenTheModulusIsScaledByAMillion) {
  EnergyScene base;
  ASSERT_TRUE(base.energy);
  EnergyScene stiff(1.0, 1e10, 6, &base.training);
  ASSERT_TRUE(stiff.energy);
  EXPECT_GT(std::abs(std::log10(stiff.energy->reference_value() / base.energy->reference_value())),
            6.0);
  const Eigen::VectorXd s = RandomInterior(base.num_tets(), 40);
  double v0 = 0, v1 = 0;
  Eigen::VectorXd g0, g1;
  std::string error;
  ASSERT_TRUE(base.energy->Evaluate(s, &v0, &g0, &error)) << error;
  ASSERT_TRUE(stiff.energy->Evaluate(s, &v1, &g1, &error)) << error;
  EXPECT_NEAR(v1, v0, 1e-8 * v0);
  EXPECT_LT((g1 - g0).norm(), 1e-8 * g0.norm());
}

TEST(AsymmetryEnergy, IsUnchangedWhenTheTrainingForcesAreRecomputedInScaledUnits) {
  // The whole chain (training modes, weights 1 / lambda) recomputed in other units.
  EnergyScene base;
  EnergyScene scaled(1000.0, 1e10);
  ASSERT_TRUE(base.energy && scaled.energy);
  const Eigen::VectorXd s = RandomInterior(base.num_tets(), 50);
  double v0 = 0, v1 = 0;
  Eigen::VectorXd g0, g1;
  std::string error;
  ASSERT_TRUE(base.energy->Evaluate(s, &v0, &g0, &error)) << error;
  ASSERT_TRUE(scaled.energy->Evaluate(s, &v1, &g1, &error)) << error;
  EXPECT_NEAR(v1, v0, 1e-6 * v0);
  EXPECT_LT((g1 - g0).norm(), 1e-6 * g0.norm());
}

TEST(AsymmetryEnergy, ResponseGramOfFurtherForcesIsTheirAsymmetryInThisEnergysUnits) {
  EnergyScene scene;
  ASSERT_TRUE(scene.energy);
  const AsymmetryOperator& op = scene.setup->volume_operator();
  // Two further forces: combinations of the training forces, so that they have asymmetry.
  Eigen::MatrixXd further(scene.training.F.rows(), 2);
  further << scene.training.F.col(1) - scene.training.F.col(4), scene.training.F.col(2);
  AsymmetryEnergy alone(scene.mesh, &scene.setup->assembler(), scene.S_free, op.row_weights,
                        further, Eigen::VectorXd::Ones(2));
  std::string error;
  ASSERT_TRUE(alone.Initialize(&error)) << error;
  const Eigen::VectorXd s = RandomInterior(scene.num_tets(), 71, 0.05, 1.0);
  const double expected =
      Value(&alone, s) * alone.reference_value() / scene.energy->reference_value();
  // At the s the energy was last evaluated at (its factorization reused) and at another one.
  const double value = Value(scene.energy.get(), s);
  EXPECT_NEAR(scene.energy->last_asymmetry(), value, 1e-14);
  Eigen::MatrixXd gram;
  ASSERT_TRUE(scene.energy->ResponseGram(s, further, &gram, &error)) << error;
  ASSERT_EQ(gram.rows(), 2);
  EXPECT_NEAR(gram.trace(), expected, 1e-10 * expected);
  EXPECT_NEAR(gram(0, 1), gram(1, 0), 1e-12 * gram.trace());
  Value(scene.energy.get(), Eigen::VectorXd::Ones(scene.num_tets()));
  ASSERT_TRUE(scene.energy->ResponseGram(s, further, &gram, &error)) << error;
  EXPECT_NEAR(gram.trace(), expected, 1e-10 * expected);
  // ... and the kept forces' own asymmetry is now the one at s again.
  EXPECT_NEAR(scene.energy->last_asymmetry(), value, 1e-12 * value);
}

TEST(AsymmetryEnergy, ReportsAStiffnessThatIsNotPositiveDefinite) {
  EnergyScene scene;
  ASSERT_TRUE(scene.energy);
  Eigen::VectorXd s = Eigen::VectorXd::Constant(scene.num_tets(), -1.0);
  double value = 0;
  Eigen::VectorXd gradient;
  std::string error;
  EXPECT_FALSE(scene.energy->Evaluate(s, &value, &gradient, &error));
  EXPECT_FALSE(error.empty());
  // And recovers at a valid point.
  error.clear();
  EXPECT_TRUE(
      scene.energy->Evaluate(Eigen::VectorXd::Ones(scene.num_tets()), &value, &gradient, &error))
      << error;
  EXPECT_NEAR(value, 1.0, 1e-13);
}

// A scene whose energy also guards two of its own training forces and one load that is not.
struct GuardedScene {
  EnergyScene scene;
  Eigen::MatrixXd guards;
  double weight = 3.0;
  std::unique_ptr<AsymmetryEnergy> energy;
  GuardedScene() {
    const AsymmetryOperator& op = scene.setup->volume_operator();
    guards.resize(scene.training.F.rows(), 3);
    guards << scene.training.F.col(0), scene.training.F.col(3),
        scene.training.F.col(1) + scene.training.F.col(2);
    energy =
        std::make_unique<AsymmetryEnergy>(scene.mesh, &scene.setup->assembler(), scene.S_free,
                                          op.row_weights, scene.training.F, scene.training.weights);
    energy->SetGuardLoads(guards, weight);
    std::string error;
    EXPECT_TRUE(energy->Initialize(&error)) << error;
  }
  // A_j(s) / A_j(1) of guard j, from an energy whose only force is that guard.
  double Ratio(int j, const Eigen::VectorXd& s) {
    const AsymmetryOperator& op = scene.setup->volume_operator();
    AsymmetryEnergy single(scene.mesh, &scene.setup->assembler(), scene.S_free, op.row_weights,
                           Eigen::MatrixXd(guards.col(j)), Eigen::VectorXd::Ones(1));
    std::string error;
    EXPECT_TRUE(single.Initialize(&error)) << error;
    return Value(&single, s);
  }
};

TEST(AsymmetryEnergy, GuardPenaltyIsTheHingeOfEachGuardsOwnRatio) {
  GuardedScene g;
  const int n = g.scene.num_tets();
  EXPECT_NEAR(Value(g.energy.get(), Eigen::VectorXd::Ones(n)), 1.0, 1e-13);
  EXPECT_EQ(g.energy->last_guard_penalty(), 0.0);
  int grown = 0;
  for (unsigned trial = 0; trial < 3; ++trial) {
    const Eigen::VectorXd s = RandomInterior(n, 60 + trial, 0.05, 1.0);
    const double value = Value(g.energy.get(), s);
    double penalty = 0;
    for (int j = 0; j < 3; ++j) {
      const double ratio = g.Ratio(j, s);
      EXPECT_NEAR(g.energy->last_guard_ratios()[j], ratio, 1e-10 * ratio);
      penalty += std::pow(std::max(0.0, ratio - 1), 2) / 3;
      grown += ratio > 1;
    }
    EXPECT_NEAR(g.energy->last_guard_penalty(), penalty, 1e-10 * penalty + 1e-300);
    EXPECT_NEAR(value, Value(g.scene.energy.get(), s) + g.weight * penalty, 1e-10 * value);
  }
  EXPECT_GT(grown, 0);  // the hinge is active somewhere, so the checks above test it
}

TEST(AsymmetryEnergy, RejectsAGuardLoadWithNoAsymmetryNamingIt) {
  EnergyScene scene;
  ASSERT_TRUE(scene.energy);
  const AsymmetryOperator& op = scene.setup->volume_operator();
  AsymmetryEnergy energy(scene.mesh, &scene.setup->assembler(), scene.S_free, op.row_weights,
                         scene.training.F, scene.training.weights);
  Eigen::MatrixXd guards = Eigen::MatrixXd::Zero(scene.training.F.rows(), 2);
  guards.col(0) = scene.training.F.col(0);
  energy.SetGuardLoads(guards, 1.0);
  std::string error;
  EXPECT_FALSE(energy.Initialize(&error));
  EXPECT_NE(error.find("guard load 2 of 2 gives no asymmetry"), std::string::npos) << error;
}

TEST(AsymmetryEnergy, GradientWithGuardsMatchesCentralDifferences) {
  GuardedScene g;
  const int n = g.scene.num_tets();
  int active = 0;
  for (unsigned trial = 0; trial < 4; ++trial) {
    const Eigen::VectorXd s = RandomInterior(n, 70 + trial, 0.05, 1.0);
    const Eigen::VectorXd d = RandomDirection(n, 80 + trial);
    double value = 0;
    Eigen::VectorXd gradient;
    std::string error;
    ASSERT_TRUE(g.energy->Evaluate(s, &value, &gradient, &error)) << error;
    active += g.energy->last_guard_penalty() > 0;
    const double h = 1e-6;
    const double fd =
        (Value(g.energy.get(), s + h * d) - Value(g.energy.get(), s - h * d)) / (2 * h);
    EXPECT_NEAR(gradient.dot(d), fd, 1e-5 * std::abs(fd)) << "trial " << trial;
  }
  EXPECT_GT(active, 0);
}

// What the optimizer does when it moves left-out directions into training and when it turns
// the guards on: the same energy object, its forces or guards replaced, Initialize() again on
// its analysis of K; it must then be, to the last bit, an energy made with them from the start.
TEST(AsymmetryEnergy, ForcesAndGuardsReplacedAfterInitializeGiveTheEnergyMadeWithThem) {
  GuardedScene g;
  const int n = g.scene.num_tets();
  const AsymmetryOperator& op = g.scene.setup->volume_operator();
  const Eigen::MatrixXd forces = g.scene.training.F.leftCols(4);
  const Eigen::VectorXd weights = g.scene.training.weights.head(4);
  AsymmetryEnergy fresh(g.scene.mesh, &g.scene.setup->assembler(), g.scene.S_free, op.row_weights,
                        forces, weights);
  fresh.SetGuardLoads(g.guards, g.weight);
  std::string error;
  ASSERT_TRUE(fresh.Initialize(&error)) << error;

  // The unguarded scene energy, evaluated once, then given the guards and the four forces.
  AsymmetryEnergy& reused = *g.scene.energy;
  const Eigen::VectorXd s = RandomInterior(n, 91, 0.05, 1.0);
  Value(&reused, s);
  reused.SetGuardLoads(g.guards, g.weight);
  reused.SetForces(forces, weights);
  ASSERT_TRUE(reused.Initialize(&error)) << error;
  EXPECT_EQ(reused.reference_value(), fresh.reference_value());
  double v_reused = 0, v_fresh = 0;
  Eigen::VectorXd g_reused, g_fresh;
  ASSERT_TRUE(reused.Evaluate(s, &v_reused, &g_reused, &error)) << error;
  ASSERT_TRUE(fresh.Evaluate(s, &v_fresh, &g_fresh, &error)) << error;
  EXPECT_EQ(v_reused, v_fresh);
  EXPECT_EQ(g_reused, g_fresh);
  EXPECT_EQ(reused.last_guard_ratios(), fresh.last_guard_ratios());
  EXPECT_GT(reused.last_guard_penalty(), 0);  // the guards count in both
}

}  // namespace
}  // namespace symmat
