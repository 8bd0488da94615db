#include "symmat/dynamics/mass_objective.h"

#include <cmath>
#include <functional>

#include <gtest/gtest.h>

#include "symmat/dynamics/acceleration_report.h"
#include "symmat/dynamics/mass_parameterization.h"
#include "symmat/dynamics/optimize_mass.h"
#include "symmat/dynamics/rest_acceleration.h"
#include "symmat/fem/dof_map.h"
#include "tests/dynamics/dynamics_fixture.h"

namespace symmat {
namespace testing {
namespace {

struct MassProblem {
  DynamicsScene scene;
  Eigen::VectorXd s;
  std::unique_ptr<RestAccelerationSystem> system;
  std::unique_ptr<MassParameterization> parameterization;
  std::unique_ptr<MassObjective> objective;

  explicit MassProblem(double weight_hinge = 0) {
    const StaticSetup& setup = *scene.setup;
    s = UniformVector(scene.mesh.num_tets(), 5, 0.5, 1.0);
    system = std::make_unique<RestAccelerationSystem>(setup, s, 0.01);
    std::string error;
    EXPECT_TRUE(system->Initialize(&error)) << error;
    parameterization =
        std::make_unique<MassParameterization>(system->lumped_mass(), setup.node_is_fixed());
    Eigen::MatrixXd loads(3 * scene.mesh.num_nodes(), 3);
    loads << scene.Load("random:1"), scene.Load("random:2"), scene.Load("bump:3");
    const AsymmetryOperator& op = setup.volume_operator();
    objective = std::make_unique<MassObjective>(
        system.get(), parameterization.get(), RestrictColumns(setup.dofs(), op.S), op.row_weights,
        RestrictRows(setup.dofs(), loads), setup.FreeDofVolumes(), /*weight_fidelity=*/2.0,
        /*weight_reg=*/0.5, weight_hinge);
    EXPECT_TRUE(objective->Initialize(&error)) << error;
  }
};

// Central difference of J along d at q, against gradient . d.
double DirectionalError(const MassObjective& objective, const Eigen::VectorXd& q,
                        const Eigen::VectorXd& d, const Eigen::VectorXd& gradient) {
  const double step = 1e-5;
  double plus = 0, minus = 0;
  std::string error;
  EXPECT_TRUE(objective.EvaluateObjective(q + step * d, &plus, nullptr, nullptr, &error)) << error;
  EXPECT_TRUE(objective.EvaluateObjective(q - step * d, &minus, nullptr, nullptr, &error)) << error;
  const double fd = (plus - minus) / (2 * step);
  return std::abs(fd - gradient.dot(d)) / std::max(std::abs(fd), 1e-12);
}

TEST(MassParameterization, KeepsFreeMassExactlyAndFixedNodesAtOne) {
  DynamicsScene scene;
  const Eigen::VectorXd m = scene.setup->nodal_volumes();
  const MassParameterization p(m, scene.setup->node_is_fixed());
  ASSERT_GT(scene.setup->num_fixed_nodes(), 0);
  const Eigen::VectorXd r = p.MassScale(UniformVector(p.num_parameters(), 3, 0.2, 5.0));
  EXPECT_NEAR(p.FreeMass(r) / p.reference_free_mass(), 1.0, 1e-14);
  for (int n = 0; n < scene.mesh.num_nodes(); ++n) {
    if (scene.setup->node_is_fixed()[n]) EXPECT_EQ(r[n], 1.0);
  }
  // Invariant to the scale of q, and the identity at q = 1.
  const Eigen::VectorXd q = UniformVector(p.num_parameters(), 4, 0.5, 2.0);
  EXPECT_LT((p.MassScale(q) - p.MassScale(3.0 * q)).norm(), 1e-12);
  EXPECT_LT((p.MassScale(Eigen::VectorXd::Ones(p.num_parameters())).array() - 1).abs().maxCoeff(),
            1e-14);
}

TEST(MassObjective, IsOneAtUnitMassWithNoFidelityOrRegularizerCost) {
  MassProblem problem;
  double value = 0;
  MassObjectiveTerms terms;
  std::string error;
  ASSERT_TRUE(problem.objective->EvaluateObjective(
      Eigen::VectorXd::Ones(problem.objective->NumParameters()), &value, nullptr, &terms, &error))
      << error;
  EXPECT_NEAR(terms.asymmetry, 1.0, 1e-12);
  EXPECT_NEAR(terms.fidelity, 0.0, 1e-20);
  EXPECT_NEAR(terms.regularizer, 0.0, 1e-20);
}

TEST(MassObjective, AdjointGradientMatchesCentralDifferences) {
  MassProblem problem;
  const int n = problem.objective->NumParameters();
  for (unsigned seed : {1u, 2u, 3u}) {
    const Eigen::VectorXd q = UniformVector(n, 10 + seed, 0.4, 2.5);
    double value = 0;
    Eigen::VectorXd gradient;
    std::string error;
    ASSERT_TRUE(problem.objective->EvaluateObjective(q, &value, &gradient, nullptr, &error))
        << error;
    const Eigen::VectorXd d = UniformVector(n, 20 + seed, -1, 1).normalized();
    EXPECT_LT(DirectionalError(*problem.objective, q, d, gradient), 1e-5) << "seed " << seed;
  }
}

TEST(MassObjective, AdjointGradientWithTheHingeMatchesCentralDifferences) {
  MassProblem problem(/*weight_hinge=*/50.0);
  MassProblem plain;
  const int n = problem.objective->NumParameters();
  int active = 0;
  for (unsigned seed : {4u, 5u, 6u}) {
    const Eigen::VectorXd q = UniformVector(n, 10 + seed, 0.3, 3.0);
    double value = 0, plain_value = 0;
    Eigen::VectorXd gradient;
    MassObjectiveTerms terms, plain_terms;
    std::string error;
    ASSERT_TRUE(problem.objective->EvaluateObjective(q, &value, &gradient, &terms, &error))
        << error;
    ASSERT_TRUE(plain.objective->EvaluateObjective(q, &plain_value, nullptr, &plain_terms, &error))
        << error;
    EXPECT_NEAR(value, plain_value + 50.0 * terms.hinge, 1e-12 * value);
    active += terms.hinge > 0;
    const Eigen::VectorXd d = UniformVector(n, 20 + seed, -1, 1).normalized();
    EXPECT_LT(DirectionalError(*problem.objective, q, d, gradient), 1e-5) << "seed " << seed;
  }
  EXPECT_GT(active, 0);  // some load grew, so the hinge's gradient was tested
  double value = 0;
  MassObjectiveTerms terms;
  std::string error;
  ASSERT_TRUE(problem.objective->EvaluateObjective(Eigen::VectorXd::Ones(n), &value, nullptr,
                                                   &terms, &error));
  EXPECT_EQ(terms.hinge, 0.0);
}

TEST(MassObjective, DirectionalCheckRejectsAGradientWithoutTheNormalization) {
  // The same check fails for dJ/dr read as dJ/dq (the chain rule of the mass-preserving
  // normalization dropped), so the check above can fail.
  MassProblem problem;
  const int n = problem.objective->NumParameters();
  const Eigen::VectorXd q = UniformVector(n, 31, 0.4, 2.5);
  double value = 0;
  Eigen::VectorXd gradient;
  std::string error;
  ASSERT_TRUE(problem.objective->EvaluateObjective(q, &value, &gradient, nullptr, &error)) << error;
  // Undo the projection: a wrong gradient that differs by a component along the masses.
  const Eigen::VectorXd wrong =
      gradient + 0.1 * gradient.norm() * Eigen::VectorXd::Ones(n).normalized();
  const Eigen::VectorXd d =
      Eigen::VectorXd::Ones(n).normalized() + 0.1 * UniformVector(n, 32, -1, 1).normalized();
  EXPECT_GT(DirectionalError(*problem.objective, q, d, wrong), 1e-3);
  EXPECT_LT(DirectionalError(*problem.objective, q, d, gradient), 1e-5);
}

TEST(OptimizeMass, LowersTheTrainingAsymmetryAndKeepsTheFreeMass) {
  DynamicsScene scene;
  MassOptimizationOptions options;
  options.num_random_loads = 6;
  options.num_bump_loads = 4;
  options.max_iterations = 30;
  options.progress = false;
  MassOptimizationResult result;
  std::string error;
  ASSERT_TRUE(OptimizeMass(*scene.setup, Eigen::VectorXd::Ones(scene.mesh.num_tets()), options,
                           &result, &error))
      << error;
  EXPECT_LT(result.final_terms.asymmetry, 0.95 * result.initial_terms.asymmetry);
  EXPECT_NEAR(result.free_mass_after / result.free_mass_before, 1.0, 1e-12);
  EXPECT_EQ(result.time_step, 0.01);
  for (int n = 0; n < scene.mesh.num_nodes(); ++n) {
    if (scene.setup->node_is_fixed()[n]) EXPECT_EQ(result.r[n], 1.0);
  }
  // The random and bump loads, then the band loads (a mirror keeps all nine).
  ASSERT_EQ(result.training_loads.size(), 6u + 4u + 9u);
  EXPECT_EQ(result.training_loads[10], "band:0");
  // The two sample sets are two objectives with their own optimum (the optimizers' r, without
  // the safeguard), each keeping the free mass.
  options.num_validation_loads = 0;
  MassOptimizationResult boundary, volume;
  ASSERT_TRUE(OptimizeMass(*scene.setup, Eigen::VectorXd::Ones(scene.mesh.num_tets()), options,
                           &boundary, &error));
  options.samples = SampleSet::kAllNodes;
  ASSERT_TRUE(OptimizeMass(*scene.setup, Eigen::VectorXd::Ones(scene.mesh.num_tets()), options,
                           &volume, &error));
  EXPECT_LT(volume.final_terms.asymmetry, 0.95 * volume.initial_terms.asymmetry);
  EXPECT_GT((volume.r - boundary.r).norm(), 1e-6);
  EXPECT_NEAR(volume.free_mass_after / volume.free_mass_before, 1.0, 1e-12);
}

TEST(OptimizeMass, TheSafeguardKeepsEveryValidationLoadTheFrequenciesAndTheSizeOfA) {
  DynamicsScene scene;
  const Eigen::VectorXd s = Eigen::VectorXd::Ones(scene.mesh.num_tets());
  MassOptimizationOptions options;
  options.num_random_loads = 6;
  options.num_bump_loads = 4;
  options.max_iterations = 30;
  options.progress = false;
  options.num_validation_loads = 0;
  MassOptimizationResult unguarded, guarded;
  std::string error;
  ASSERT_TRUE(OptimizeMass(*scene.setup, s, options, &unguarded, &error)) << error;
  EXPECT_EQ(unguarded.step, 1.0);
  EXPECT_TRUE(unguarded.validation_loads.empty());
  EXPECT_GT((unguarded.r.array() - 1).abs().maxCoeff(), 1e-3);

  options.num_validation_loads = 3;
  options.validation_end_pulls = {20, 60};
  ASSERT_TRUE(OptimizeMass(*scene.setup, s, options, &guarded, &error)) << error;
  // The seeded loads, then the end loads the mirror has (no spin) beyond the fixed slab.
  const std::vector<std::string> expected = {
      "random:501", "random:502",   "random:503",   "bump:501",   "bump:502",
      "bump:503",   "down_ends:20", "down_ends:60", "outward:20", "outward:60"};
  ASSERT_EQ(guarded.validation_loads, expected);
  const int num_validation = static_cast<int>(expected.size());
  // One of t = k / num_safeguard_steps.
  const double k = guarded.step * options.num_safeguard_steps;
  EXPECT_NEAR(k, std::round(k), 1e-12) << guarded.step;
  EXPECT_GE(guarded.step, 0.0);
  EXPECT_LE(guarded.step, 1.0);
  // Checked again from scratch: no validation load worse, frequencies and max |a| kept.
  Eigen::MatrixXd loads(3 * scene.mesh.num_nodes(), num_validation);
  for (int j = 0; j < num_validation; ++j) loads.col(j) = scene.Load(guarded.validation_loads[j]);
  MassStateReport before, after;
  ASSERT_TRUE(ReportMassState(*scene.setup, s, Eigen::VectorXd::Ones(scene.mesh.num_nodes()), 0.01,
                              loads, 5, &before, &error))
      << error;
  ASSERT_TRUE(ReportMassState(*scene.setup, s, guarded.r, 0.01, loads, 5, &after, &error)) << error;
  for (int j = 0; j < num_validation; ++j) {
    EXPECT_GE(before.loads[j].l2_rel / after.loads[j].l2_rel,
              options.min_validation_ratio * (1 - 1e-12))
        << guarded.validation_loads[j];
  }
  EXPECT_LE((after.omega.array() / before.omega.array() - 1).abs().maxCoeff(),
            options.max_frequency_change);
  for (int j = 0; j < num_validation; ++j) {
    EXPECT_LE(std::abs(after.loads[j].max_displacement / before.loads[j].max_displacement - 1),
              options.max_acceleration_change)
        << j;
  }
  EXPECT_NEAR(after.free_mass / before.free_mass, 1.0, 1e-12);
}

TEST(LargestPerLoadAccelerationChange, SeesTheLoadWhoseLargestAccelerationMovesMost) {
  MassStateReport before, after;
  before.loads.resize(2);
  after.loads.resize(2);
  // Load 0 has small accelerations that grow by 5%; load 1 has the largest |a| over all loads,
  // which falls by 1%: the largest |a| over all loads moves by 1% only.
  before.loads[0].max_displacement = 2.0;
  after.loads[0].max_displacement = 2.1;
  before.loads[1].max_displacement = 10.0;
  after.loads[1].max_displacement = 9.9;
  EXPECT_NEAR(LargestPerLoadAccelerationChange(before, after), 0.05, 1e-12);
  EXPECT_NEAR(LargestPerLoadAccelerationChange(after, before), 0.1 / 2.1, 1e-12);
  EXPECT_EQ(LargestPerLoadAccelerationChange(before, before), 0.0);
}

TEST(LargestFrequencyChange, IsTheLargestRelativeChangeOfOneFrequency) {
  MassStateReport before, after;
  before.omega = Eigen::Vector3d(1.0, 2.0, 4.0);
  after.omega = Eigen::Vector3d(1.01, 1.9, 4.0);  // +1%, -5%, 0
  EXPECT_NEAR(LargestFrequencyChange(before, after), 0.05, 1e-12);
  EXPECT_EQ(LargestFrequencyChange(before, before), 0.0);
}

TEST(OptimizeMass, RejectsBadOptionsNamingThem) {
  DynamicsScene scene;
  const Eigen::VectorXd s = Eigen::VectorXd::Ones(scene.mesh.num_tets());
  const auto error_of = [&](const std::function<void(MassOptimizationOptions*)>& change) {
    MassOptimizationOptions options;
    change(&options);
    MassOptimizationResult result;
    std::string error;
    EXPECT_FALSE(OptimizeMass(*scene.setup, s, options, &result, &error));
    return error;
  };
  EXPECT_NE(error_of([](MassOptimizationOptions* o) { o->time_step = 0; }).find("time step"),
            std::string::npos);
  EXPECT_NE(error_of([](MassOptimizationOptions* o) {
              o->num_safeguard_steps = 0;
            }).find("num_safeguard_steps"),
            std::string::npos);
  EXPECT_NE(error_of([](MassOptimizationOptions* o) {
              o->max_acceleration_change = -0.01;
            }).find("max_acceleration_change"),
            std::string::npos);
  EXPECT_NE(error_of([](MassOptimizationOptions* o) {
              o->max_frequency_change = std::nan("");
            }).find("max_frequency_change"),
            std::string::npos);
  EXPECT_NE(error_of([](MassOptimizationOptions* o) {
              o->validation_end_pulls = {20, 0};
            }).find("validation_end_pulls"),
            std::string::npos);
}

TEST(OptimizeMass, RejectsTrainingSeedsThatReachTheValidationLoads) {
  DynamicsScene scene;
  MassOptimizationOptions options;
  options.first_seed = 480;
  MassOptimizationResult result;
  std::string error;
  EXPECT_FALSE(OptimizeMass(*scene.setup, Eigen::VectorXd::Ones(scene.mesh.num_tets()), options,
                            &result, &error));
  EXPECT_NE(error.find("validation"), std::string::npos) << error;
}

TEST(OptimizeMass, RejectsTrainingSeedsThatReachTheHeldOutLoads) {
  DynamicsScene scene;
  MassOptimizationOptions options;
  options.first_seed = 990;
  MassOptimizationResult result;
  std::string error;
  EXPECT_FALSE(OptimizeMass(*scene.setup, Eigen::VectorXd::Ones(scene.mesh.num_tets()), options,
                            &result, &error));
  EXPECT_NE(error.find("held-out"), std::string::npos) << error;
}

}  // namespace
}  // namespace testing
}  // namespace symmat
