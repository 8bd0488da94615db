#include "symmat/solver/optimize_stiffness.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include <gtest/gtest.h>

#include "symmat/energy/asymmetry_energy.h"
#include "symmat/fem/fixed_regions.h"
#include "symmat/scene/evaluate_loads.h"
#include "symmat/scene/scene_config.h"
#include "symmat/solver/training_set.h"
#include "symmat/symmetry/load_resultant.h"
#include "symmat/symmetry/parse_symmetry.h"
#include "symmat/symmetry/symmetric_loads.h"
#include "tests/symmetry/symmetric_meshes.h"

namespace symmat {
namespace {

// scenes/cuboid_1k.json, optionally with lengths scaled by `length` and the modulus by `modulus`.
struct Cuboid {
  SceneConfig config;
  TetMesh mesh;
  std::unique_ptr<SymmetryGroup> group;
  std::unique_ptr<StaticSetup> setup;

  explicit Cuboid(double length = 1.0, double modulus = 1.0) {
    std::string error;
    EXPECT_TRUE(ReadSceneConfig(testing::ScenePath("cuboid_1k.json"), &config, &error)) << error;
    EXPECT_TRUE(ReadMesh(config.mesh_path, &mesh, nullptr, &error)) << error;
    mesh.V *= length;
    // reflection:0,0,0:1,0,0 and slab:0,0,0:1,0,0:0.3, in scaled lengths.
    EXPECT_EQ(config.symmetry, "reflection:0,0,0:1,0,0");
    EXPECT_EQ(config.fix, "slab:0,0,0:1,0,0:0.3");
    EXPECT_TRUE(ParseSymmetry("reflection:0,0,0:1,0,0", &group, &error)) << error;
    std::vector<FixedRegion> regions;
    EXPECT_TRUE(
        ParseFixedRegions("slab:0,0,0:1,0,0:" + std::to_string(0.3 * length), &regions, &error))
        << error;
    MaterialParameters material = config.material;
    material.youngs_modulus *= modulus;
    setup = StaticSetup::Create(mesh, *group, regions, material, nullptr, &error);
    EXPECT_TRUE(setup) << error;
  }
};

StiffnessOptimizationOptions FastOptions(int iterations) {
  StiffnessOptimizationOptions options;
  options.max_iterations = iterations;
  options.progress = false;
  options.training.num_forces = 10;
  options.num_probe_loads = 5;
  options.num_smooth_probe_loads = 0;  // the tests count the columns: 10 modes, 5 bumps
  return options;
}

// Boundary l2_rel of held-out loads at s.
std::vector<double> HeldOutAsymmetry(const Cuboid& c, const Eigen::VectorXd& s) {
  const std::vector<std::string> names = {"random:7",  "random:8", "random:9",
                                          "down_ends", "outward",  "gravity"};
  Eigen::MatrixXd loads(3 * c.mesh.num_nodes(), names.size());
  for (size_t j = 0; j < names.size(); ++j) {
    SymmetricLoad load;
    std::string error;
    EXPECT_TRUE(MakeSymmetricLoad(names[j], c.mesh, *c.group, &load, &error)) << error;
    loads.col(j) = DiscretizeLoad(c.mesh, load.density, c.setup->nodal_volumes());
  }
  std::vector<LoadEvaluation> evaluations;
  std::string error;
  EXPECT_TRUE(EvaluateLoads(*c.setup, s, loads, &evaluations, &error)) << error;
  std::vector<double> l2;
  for (const LoadEvaluation& e : evaluations) l2.push_back(e.boundary.l2_rel);
  return l2;
}

void ExpectWithinBounds(const Eigen::VectorXd& s, const StiffnessOptimizationOptions& options) {
  EXPECT_GE(s.minCoeff(), options.s_min);
  EXPECT_LE(s.maxCoeff(), options.s_max);
}

TEST(OptimizeStiffness, LowersTheObjectiveAndTheAsymmetryOfHeldOutLoads) {
  const Cuboid c;
  ASSERT_TRUE(c.setup);
  const StiffnessOptimizationOptions options = FastOptions(30);
  StiffnessOptimizationResult result;
  std::string error;
  ASSERT_TRUE(OptimizeStiffness(*c.setup, options, &result, &error)) << error;
  EXPECT_TRUE(result.summary.success) << result.summary.message;
  ASSERT_EQ(result.s.size(), c.mesh.num_tets());
  ExpectWithinBounds(result.s, options);
  EXPECT_NEAR(result.summary.initial_objective, 1.0, 1e-12);
  EXPECT_LT(result.summary.final_objective, 0.7 * result.summary.initial_objective);
  EXPECT_LT(result.final_asymmetry, 0.7);
  EXPECT_NEAR(result.final_asymmetry + options.weight_reg * result.final_regularizer +
                  options.guard_weight * result.final_guard_penalty,
              result.summary.final_objective, 1e-9);
  // Modes and probe loads, compressed, with the directions moved back during the run.
  EXPECT_EQ(result.compression.num_before, 10 + 5);
  EXPECT_EQ(result.training.F.cols(),
            result.compression.num_after + result.compression.num_promoted);
  const std::vector<double> before = HeldOutAsymmetry(c, Eigen::VectorXd::Ones(c.mesh.num_tets()));
  const std::vector<double> after = HeldOutAsymmetry(c, result.s);
  for (size_t j = 0; j < before.size(); ++j) {
    EXPECT_LT(after[j], before[j])
        << "held-out load " << j << ": " << before[j] << " -> " << after[j];
  }
}

// F(s) / F(1) of the whole training set (no compression) and of the kept one at s, both in
// units of the whole set's F(1).
struct WholeAndKept {
  double whole = 0, kept = 0;
};
WholeAndKept AsymmetryOfTheSets(const Cuboid& c, const StiffnessOptimizationOptions& options,
                                const StiffnessOptimizationResult& result) {
  const AsymmetryOperator& op = c.setup->volume_operator();
  const Eigen::SparseMatrix<double> S_free = RestrictColumns(c.setup->dofs(), op.S);
  StiffnessOptimizationOptions whole_options = options;
  whole_options.force_compression = 0;
  TrainingForces whole;
  ForceCompression unused;
  std::string error;
  EXPECT_TRUE(BuildTrainingSet(*c.setup, op, S_free, whole_options, &whole, &unused, &error))
      << error;
  AsymmetryEnergy whole_energy(c.mesh, &c.setup->assembler(), S_free, op.row_weights, whole.F,
                               whole.weights);
  AsymmetryEnergy kept_energy(c.mesh, &c.setup->assembler(), S_free, op.row_weights,
                              result.training.F, result.training.weights);
  EXPECT_TRUE(whole_energy.Initialize(&error)) << error;
  EXPECT_TRUE(kept_energy.Initialize(&error)) << error;
  WholeAndKept values;
  EXPECT_TRUE(whole_energy.Evaluate(result.s, &values.whole, nullptr, &error)) << error;
  EXPECT_TRUE(kept_energy.Evaluate(result.s, &values.kept, nullptr, &error)) << error;
  values.kept *= kept_energy.reference_value() / whole_energy.reference_value();
  return values;
}

TEST(OptimizeStiffness, MovesTheDirectionsCompressionLeftOutBackWhenTheyGrow) {
  const Cuboid c;
  ASSERT_TRUE(c.setup);
  // A coarse compression: the directions left out carry 5% of F(1) at s = 1, so as the kept
  // ones fall they soon carry more than 5% of those.
  StiffnessOptimizationOptions options = FastOptions(40);
  options.force_compression = 0.05;
  options.compression_check_ratio = 0.05;
  options.compression_check_interval = 5;
  options.end_pull_guards.clear();
  StiffnessOptimizationResult watched;
  std::string error;
  ASSERT_TRUE(OptimizeStiffness(*c.setup, options, &watched, &error)) << error;
  EXPECT_TRUE(watched.summary.success) << watched.summary.message;
  EXPECT_GT(watched.compression.num_promoted, 0);
  EXPECT_LT(watched.compression.num_after + watched.compression.num_promoted, 15);
  EXPECT_EQ(watched.training.F.cols(),
            watched.compression.num_after + watched.compression.num_promoted);
  // One budget for the runs, whose histories follow one another.
  EXPECT_LE(watched.summary.iterations, options.max_iterations);
  EXPECT_NE(watched.summary.message.find("left out"), std::string::npos) << watched.summary.message;
  ExpectWithinBounds(watched.s, options);
  // The reported ratio is the true one: the whole set's asymmetry is the kept set's times
  // 1 + ratio at the result.
  const WholeAndKept sets = AsymmetryOfTheSets(c, options, watched);
  EXPECT_NEAR(sets.whole, sets.kept * (1 + watched.compression.left_out_ratio), 1e-9 * sets.whole);

  // Unwatched, the same compression leaves the directions out for good, and they end up
  // carrying more than the watch allows.
  options.compression_check_ratio = 0;
  StiffnessOptimizationResult unwatched;
  ASSERT_TRUE(OptimizeStiffness(*c.setup, options, &unwatched, &error)) << error;
  EXPECT_EQ(unwatched.compression.num_promoted, 0);
  EXPECT_EQ(unwatched.summary.iterations, options.max_iterations);
  EXPECT_GT(unwatched.compression.left_out_ratio, 0.05);
  const WholeAndKept unwatched_sets = AsymmetryOfTheSets(c, options, unwatched);
  EXPECT_NEAR(unwatched_sets.whole,
              unwatched_sets.kept * (1 + unwatched.compression.left_out_ratio),
              1e-9 * unwatched_sets.whole);
  // What the watch buys: the whole training set ends less asymmetric.
  EXPECT_LT(sets.whole, unwatched_sets.whole);
}

TEST(OptimizeStiffness, AGuardLoadDoesNotGetMoreAsymmetric) {
  const Cuboid c;
  ASSERT_TRUE(c.setup);
  // tip:3 gets more asymmetric in 30 unguarded iterations (its ratio is reported with weight 0).
  StiffnessOptimizationOptions options = FastOptions(30);
  options.end_pull_guards.clear();
  options.guard_activation = GuardActivation::kAlways;
  options.guard_loads = {"tip:3", "band:4"};
  options.guard_weight = 0;
  StiffnessOptimizationResult free_run, guarded;
  std::string error;
  ASSERT_TRUE(OptimizeStiffness(*c.setup, options, &free_run, &error)) << error;
  ASSERT_EQ(free_run.guard_ratios.size(), 2);
  EXPECT_GT(free_run.guard_ratios[0], 1.05);
  EXPECT_EQ(free_run.final_guard_penalty, std::pow(free_run.guard_ratios[0] - 1, 2) / 2);
  options.guard_weight = 10;
  ASSERT_TRUE(OptimizeStiffness(*c.setup, options, &guarded, &error)) << error;
  EXPECT_LT(guarded.guard_ratios[0], 1.02);
  EXPECT_LT(guarded.guard_ratios[1], 1.0);
  EXPECT_NEAR(guarded.final_asymmetry + options.weight_reg * guarded.final_regularizer +
                  options.guard_weight * guarded.final_guard_penalty,
              guarded.summary.final_objective, 1e-9);
  // The trust region has no guard penalty: refused, not ignored.
  options.solver = StiffnessSolver::kTrustRegion;
  EXPECT_FALSE(OptimizeStiffness(*c.setup, options, &guarded, &error));
  EXPECT_NE(error.find("guard loads need the L-BFGS-B solver"), std::string::npos) << error;
}

// GuardActivation::kOnViolation runs unguarded first, then guarded from that result only if a
// guard load got more asymmetric.
TEST(OptimizeStiffness, GuardsSwitchedOnOnViolationHoldTheLoadThatGotWorse) {
  const Cuboid c;
  ASSERT_TRUE(c.setup);
  StiffnessOptimizationOptions options = FastOptions(30);
  EXPECT_EQ(options.guard_activation, GuardActivation::kOnViolation);  // the default
  options.end_pull_guards.clear();
  StiffnessOptimizationResult unguarded, on_violation;
  std::string error;
  ASSERT_TRUE(OptimizeStiffness(*c.setup, options, &unguarded, &error)) << error;
  EXPECT_FALSE(unguarded.guards_activated);
  // tip:3 gets more asymmetric in the 30 unguarded iterations (test above): the guards go on.
  options.guard_loads = {"tip:3", "band:4"};
  options.guard_weight = 10;
  ASSERT_TRUE(OptimizeStiffness(*c.setup, options, &on_violation, &error)) << error;
  EXPECT_TRUE(on_violation.summary.success) << on_violation.summary.message;
  EXPECT_TRUE(on_violation.guards_activated);
  EXPECT_EQ(on_violation.guard_activation_iteration, unguarded.summary.iterations);
  EXPECT_GT(on_violation.summary.iterations, unguarded.summary.iterations);
  EXPECT_LE(on_violation.summary.iterations, 2 * options.max_iterations);
  // The history holds both runs, each from its initial value; the second run starts where the
  // first ended, with the hinge added to the objective.
  const std::vector<double>& history = on_violation.summary.objective_history;
  ASSERT_EQ(history.size(), static_cast<size_t>(on_violation.summary.iterations + 2));
  const int junction = on_violation.guard_activation_iteration;
  EXPECT_EQ(history[junction], unguarded.summary.final_objective);
  EXPECT_GT(history[junction + 1], history[junction]);
  EXPECT_EQ(history.back(), on_violation.summary.final_objective);
  ASSERT_EQ(on_violation.guard_ratios.size(), 2);
  EXPECT_LT(on_violation.guard_ratios[0], 1.02);
  EXPECT_NEAR(on_violation.final_asymmetry + options.weight_reg * on_violation.final_regularizer +
                  options.guard_weight * on_violation.final_guard_penalty,
              on_violation.summary.final_objective, 1e-9);
  ExpectWithinBounds(on_violation.s, options);
  EXPECT_FALSE(on_violation.guards_restarted);

  // With a heavy hinge the unguarded result is worse than s = 1 under the guarded objective: the
  // second run starts from s = 1, and the result is no worse than that start.
  options.guard_weight = 1e3;
  StiffnessOptimizationResult heavy;
  ASSERT_TRUE(OptimizeStiffness(*c.setup, options, &heavy, &error)) << error;
  EXPECT_TRUE(heavy.guards_activated);
  EXPECT_TRUE(heavy.guards_restarted);
  EXPECT_NEAR(heavy.summary.objective_history[heavy.guard_activation_iteration + 1], 1.0, 1e-12);
  EXPECT_LT(heavy.summary.final_objective, 1.0);
  EXPECT_LT(heavy.guard_ratios[0], 1.01);
  options.guard_weight = 10;

  // A time budget that the unguarded run uses up leaves no second run.
  options.max_seconds = 1e-6;
  StiffnessOptimizationResult out_of_time;
  ASSERT_TRUE(OptimizeStiffness(*c.setup, options, &out_of_time, &error)) << error;
  EXPECT_EQ(out_of_time.summary.iterations, 1);
  EXPECT_FALSE(out_of_time.guards_activated);
  EXPECT_EQ(out_of_time.guard_ratios.size(), 2);
  options.max_seconds = 0;

  // A guard that the unguarded run does not make worse leaves that run as it is, bit for bit,
  // and its ratio is still reported.
  options.guard_loads = {"band:4"};
  StiffnessOptimizationResult not_needed;
  ASSERT_TRUE(OptimizeStiffness(*c.setup, options, &not_needed, &error)) << error;
  EXPECT_FALSE(not_needed.guards_activated);
  EXPECT_EQ(not_needed.s, unguarded.s);
  EXPECT_EQ(not_needed.summary.iterations, unguarded.summary.iterations);
  ASSERT_EQ(not_needed.guard_ratios.size(), 1);
  EXPECT_LT(not_needed.guard_ratios[0], 1.0);
  EXPECT_EQ(not_needed.final_guard_penalty, 0.0);
}

TEST(OptimizeStiffness, GuardsThePullsOnTheEndsAskedForAndSkipsThoseOnFixedEnds) {
  const Cuboid c;
  ASSERT_TRUE(c.setup);
  StiffnessOptimizationOptions options = FastOptions(5);
  EXPECT_EQ(options.end_pull_guards, StiffnessOptimizationOptions::kEndPullGuards);  // the default
  StiffnessOptimizationResult result;
  std::string error;
  ASSERT_TRUE(OptimizeStiffness(*c.setup, options, &result, &error)) << error;
  const std::vector<std::string> pulls = {"outward:10", "outward:15", "outward:20", "outward:30",
                                          "outward:35", "outward:45", "outward:60"};
  EXPECT_EQ(result.guard_names, pulls);
  EXPECT_EQ(result.guard_ratios.size(), 7);
  // User guard loads come after them.
  options.guard_loads = {"band:4"};
  ASSERT_TRUE(OptimizeStiffness(*c.setup, options, &result, &error)) << error;
  ASSERT_EQ(result.guard_names.size(), 8u);
  EXPECT_EQ(result.guard_names.back(), "band:4");
  // Clamped at both ends (x beyond +-1.75 of +-2), the pull on the outer 10% loads no free dof.
  std::vector<FixedRegion> ends;
  ASSERT_TRUE(ParseFixedRegions("box:-2.1,-1,-1,-1.75,1,1;box:1.75,-1,-1,2.1,1,1", &ends, &error));
  const std::unique_ptr<StaticSetup> bridge =
      StaticSetup::Create(c.mesh, *c.group, ends, c.config.material, nullptr, &error);
  ASSERT_TRUE(bridge) << error;
  options.guard_loads.clear();
  ASSERT_TRUE(OptimizeStiffness(*bridge, options, &result, &error)) << error;
  EXPECT_EQ(result.guard_names, std::vector<std::string>(pulls.begin() + 1, pulls.end()));
  EXPECT_EQ(result.skipped_end_pulls, std::vector<std::string>{"outward:10"});
  // The trust region has no guard penalty: it runs without the end pulls.
  options.solver = StiffnessSolver::kTrustRegion;
  options.samples = TrainingSamples::kDomainBoundary;
  options.training.num_forces = 4;
  options.max_iterations = 1;
  ASSERT_TRUE(OptimizeStiffness(*c.setup, options, &result, &error)) << error;
  EXPECT_TRUE(result.guard_names.empty());
}

// bird_2k: after 100 iterations the pull on the wing tips (`outward`, the 25% member of the
// guarded family, itself not guarded) is 2.5x more asymmetric without the end-pull guards and no
// more asymmetric with them, whether they act from the start or after the unguarded run
// (BUILD_NOTES.md, "End-pull guards").
TEST(OptimizeStiffness, EndPullGuardsKeepTheHeldOutPullOnTheWingTipsFromGettingWorse) {
  SceneConfig config;
  std::string error;
  ASSERT_TRUE(ReadSceneConfig(testing::ScenePath("bird_2k.json"), &config, &error)) << error;
  TetMesh mesh;
  ASSERT_TRUE(ReadMesh(config.mesh_path, &mesh, nullptr, &error)) << error;
  std::unique_ptr<SymmetryGroup> group;
  ASSERT_TRUE(ParseSymmetry(config.symmetry, &group, &error)) << error;
  std::vector<FixedRegion> regions;
  ASSERT_TRUE(ParseFixedRegions(config.fix, &regions, &error)) << error;
  const std::unique_ptr<StaticSetup> setup =
      StaticSetup::Create(mesh, *group, regions, config.material, nullptr, &error);
  ASSERT_TRUE(setup) << error;
  Eigen::MatrixXd outward;
  ASSERT_TRUE(DiscretizeNamedLoads({"outward"}, mesh, *group, setup->nodal_volumes(),
                                   setup->boundary_areas(), setup->load_integration(), &outward,
                                   &error));
  auto outward_l2_rel = [&](const Eigen::VectorXd& s) {
    std::vector<LoadEvaluation> evaluation;
    EXPECT_TRUE(EvaluateLoads(*setup, s, outward, &evaluation, &error)) << error;
    return evaluation[0].boundary.l2_rel;
  };
  const double before = outward_l2_rel(Eigen::VectorXd::Ones(mesh.num_tets()));
  StiffnessOptimizationOptions options;
  options.max_iterations = 100;
  options.progress = false;
  StiffnessOptimizationResult on_violation, always, unguarded;
  ASSERT_TRUE(OptimizeStiffness(*setup, options, &on_violation, &error)) << error;
  options.guard_activation = GuardActivation::kAlways;
  ASSERT_TRUE(OptimizeStiffness(*setup, options, &always, &error)) << error;
  options.end_pull_guards.clear();
  ASSERT_TRUE(OptimizeStiffness(*setup, options, &unguarded, &error)) << error;
  EXPECT_GT(outward_l2_rel(unguarded.s), 2 * before);
  EXPECT_TRUE(on_violation.guards_activated);
  EXPECT_EQ(on_violation.guard_activation_iteration, 100);
  EXPECT_LT(outward_l2_rel(on_violation.s), before);
  EXPECT_LT(outward_l2_rel(always.s), before);
}

TEST(OptimizeStiffness, TrustRegionSolverAlsoLowersTheObjectiveWithinBounds) {
  const Cuboid c;
  ASSERT_TRUE(c.setup);
  // Few forces and boundary samples keep the dense Jacobian small (rows(S) solves each). Starting
  // on the upper bound s = 1, Levenberg-Marquardt rejects its first few steps (ceres-solver issue
  // 1056), and each costs about 2 s here (dense normal equations of #T = 1046), so 6 iterations.
  StiffnessOptimizationOptions options = FastOptions(6);
  options.solver = StiffnessSolver::kTrustRegion;
  options.samples = TrainingSamples::kDomainBoundary;
  options.training.num_forces = 4;
  StiffnessOptimizationResult result;
  std::string error;
  ASSERT_TRUE(OptimizeStiffness(*c.setup, options, &result, &error)) << error;
  EXPECT_TRUE(result.summary.success) << result.summary.message;
  ExpectWithinBounds(result.s, options);
  EXPECT_NEAR(result.summary.initial_objective, 1.0, 1e-9);
  EXPECT_LT(result.summary.final_objective, 0.9 * result.summary.initial_objective);
  EXPECT_LT(result.final_asymmetry, 1.0);
}

// Both solvers minimize the same objective from s = 1; where its minimum is interior they must
// reach the same one. The L-BFGS-B path has known-answer tests of its own
// (bounded_lbfgs_test.cc), so this checks the residual form and Ceres against it. (With bounds
// active at the minimum Ceres' projected Levenberg-Marquardt steps stall above it: BUILD_NOTES.md,
// "Choices measured".)
// A box of 144 tets under the mirror x = 0, fixed on x = 0: its Kuhn split is not
// mirror-symmetric. Small enough for the trust region's dense Jacobian.
struct SmallBox {
  TetMesh mesh = testing::MakeBoxMesh({-1, -0.25, -0.25}, {1, 0.25, 0.25}, 6, 2, 2);
  std::unique_ptr<SymmetryGroup> mirror;
  std::unique_ptr<StaticSetup> setup;
  SmallBox() {
    std::vector<FixedRegion> regions;
    std::string error;
    EXPECT_TRUE(ParseSymmetry("reflection:0,0,0:1,0,0", &mirror, &error)) << error;
    EXPECT_TRUE(ParseFixedRegions("slab:0,0,0:1,0,0:0.2", &regions, &error)) << error;
    setup = StaticSetup::Create(mesh, *mirror, regions, MaterialParameters(), nullptr, &error);
    EXPECT_TRUE(setup) << error;
  }
};

// Few forces on the boundary samples, no guards, no safeguard.
StiffnessOptimizationOptions SmallBoxOptions(int iterations) {
  StiffnessOptimizationOptions options = FastOptions(iterations);
  options.training.num_forces = 4;
  options.num_probe_loads = 2;
  options.samples = TrainingSamples::kDomainBoundary;
  options.end_pull_guards.clear();
  options.safeguard.num_validation_loads = 0;
  return options;
}

TEST(OptimizeStiffness, TrustRegionAndLbfgsbReachTheSameInteriorMinimumOnASmallBox) {
  const SmallBox box;
  ASSERT_TRUE(box.setup);
  const StaticSetup* setup = box.setup.get();
  std::string error;
  StiffnessOptimizationOptions options = SmallBoxOptions(300);
  options.tolerance = 1e-12;
  // s = 1 inside the box and a strong regularizer: the minimum is interior.
  options.s_max = 2.0;
  options.weight_reg = 10.0;
  StiffnessOptimizationResult lbfgsb, trust_region;
  ASSERT_TRUE(OptimizeStiffness(*setup, options, &lbfgsb, &error)) << error;
  options.solver = StiffnessSolver::kTrustRegion;
  options.max_iterations = 100;
  ASSERT_TRUE(OptimizeStiffness(*setup, options, &trust_region, &error)) << error;
  EXPECT_GT(lbfgsb.s.minCoeff(), options.s_min);
  EXPECT_LT(lbfgsb.s.maxCoeff(), options.s_max);
  EXPECT_LT(lbfgsb.summary.final_objective, 0.9);
  EXPECT_NEAR(trust_region.summary.final_objective, lbfgsb.summary.final_objective,
              1e-8 * lbfgsb.summary.final_objective);
  EXPECT_LT((trust_region.s - lbfgsb.s).lpNorm<Eigen::Infinity>(), 1e-4);
}

// Progress lines while either solver runs, and an objective history of the iterates: for the
// trust region's rejected steps (Ceres reports the rejected candidate's cost) the objective
// stays where the iterate is, so neither history ever rises.
TEST(OptimizeStiffness, ReportsTheIteratesObjectiveWhileEitherSolverRuns) {
  const SmallBox box;
  ASSERT_TRUE(box.setup);
  for (StiffnessSolver solver : {StiffnessSolver::kLbfgsb, StiffnessSolver::kTrustRegion}) {
    StiffnessOptimizationOptions options = SmallBoxOptions(25);
    options.solver = solver;
    options.progress = true;
    StiffnessOptimizationResult result;
    std::string error;
    ::testing::internal::CaptureStderr();
    const bool ok = OptimizeStiffness(*box.setup, options, &result, &error);
    const std::string printed = ::testing::internal::GetCapturedStderr();
    ASSERT_TRUE(ok) << error;
    const std::vector<double>& history = result.summary.objective_history;
    ASSERT_GE(history.size(), 10u);
    for (size_t k = 1; k < history.size(); ++k) EXPECT_LE(history[k], history[k - 1]) << k;
    // Every iteration up to 10: the lines of iterations 1 and 10, with their columns.
    for (const char* line : {"  iter    1  objective ", "  iter   10  objective "})
      EXPECT_NE(printed.find(line), std::string::npos) << line << "\n" << printed;
    EXPECT_NE(printed.find("active bounds"), std::string::npos) << printed;
  }
}

TEST(OptimizeStiffness, GivesTheSameScalesWhenLengthsAndModulusAreRescaled) {
  const StiffnessOptimizationOptions options = FastOptions(20);
  std::string error;
  const Cuboid base;
  StiffnessOptimizationResult reference;
  ASSERT_TRUE(OptimizeStiffness(*base.setup, options, &reference, &error)) << error;
  for (const auto& [length, modulus] :
       std::vector<std::pair<double, double>>{{1000.0, 1.0}, {1.0, 1e6}}) {
    const Cuboid scaled(length, modulus);
    ASSERT_TRUE(scaled.setup);
    StiffnessOptimizationResult result;
    ASSERT_TRUE(OptimizeStiffness(*scaled.setup, options, &result, &error)) << error;
    EXPECT_EQ(result.summary.iterations, reference.summary.iterations)
        << "length x" << length << ", E x" << modulus;
    EXPECT_LT((result.s - reference.s).norm(), 1e-6 * reference.s.norm())
        << "length x" << length << ", E x" << modulus
        << ": |ds|_inf = " << (result.s - reference.s).lpNorm<Eigen::Infinity>();
  }
}

TEST(OptimizeStiffness, IntegratesTheProbeLoadsAsAsked) {
  const Cuboid c;
  ASSERT_TRUE(c.setup);
  StiffnessOptimizationOptions options = FastOptions(1);
  options.probe_integration = LoadIntegration::kConsistent;
  options.force_compression = 0;  // keep the training forces as they are
  StiffnessOptimizationResult result;
  std::string error;
  ASSERT_TRUE(OptimizeStiffness(*c.setup, options, &result, &error)) << error;
  ASSERT_EQ(result.training.F.cols(), 10 + 5);
  Eigen::MatrixXd bumps(3 * c.mesh.num_nodes(), 5);
  for (int j = 0; j < 5; ++j) {
    SymmetricLoad load;
    ASSERT_TRUE(MakeSymmetricLoad("bump:" + std::to_string(j + 1), c.mesh, *c.group, &load, &error))
        << error;
    bumps.col(j) = IntegrateBodyForce(c.mesh, load.density);
  }
  EXPECT_TRUE(result.training.F.rightCols(5).isApprox(RestrictRows(c.setup->dofs(), bumps), 1e-14));
}

// By default the probes are the lumped bumps as they are; balance_probes takes the asymmetric
// part of their resultants out.
TEST(OptimizeStiffness, BalancesTheProbesResultantsWhenAsked) {
  const Cuboid c;
  ASSERT_TRUE(c.setup);
  std::string error;
  Eigen::MatrixXd bumps(3 * c.mesh.num_nodes(), 5);
  for (int j = 0; j < 5; ++j) {
    SymmetricLoad load;
    ASSERT_TRUE(MakeSymmetricLoad("bump:" + std::to_string(j + 1), c.mesh, *c.group, &load, &error))
        << error;
    bumps.col(j) = DiscretizeLoad(c.mesh, load.density, c.setup->nodal_volumes());
  }
  StiffnessOptimizationOptions options = FastOptions(1);
  options.force_compression = 0;  // keep the training forces as they are
  ASSERT_FALSE(options.balance_probes);
  for (const bool balance : {false, true}) {
    options.balance_probes = balance;
    StiffnessOptimizationResult result;
    ASSERT_TRUE(OptimizeStiffness(*c.setup, options, &result, &error)) << error;
    ASSERT_EQ(result.training.F.cols(), 10 + 5);
    const Eigen::MatrixXd trained = ExpandRows(c.setup->dofs(), result.training.F.rightCols(5));
    const Eigen::MatrixXd expected =
        balance ? BalancedActingLoads(*c.setup, bumps) : ActingLoads(*c.setup, bumps);
    EXPECT_TRUE(trained.isApprox(expected, 1e-14)) << "balance_probes " << balance;
    // cuboid_1k's mesh gives some bump a resultant 1e-4 or more asymmetric; balanced, none is.
    double largest = 0;
    for (int j = 0; j < 5; ++j) {
      const ResultantAsymmetry r = MeasureResultantAsymmetry(c.mesh, *c.group, trained.col(j));
      largest = std::max({largest, r.force, r.moment});
    }
    if (balance) {
      EXPECT_LT(largest, 1e-12);
    } else {
      EXPECT_GT(largest, 1e-4);
    }
  }
}

// Known loads weighted by 1 / |u_i(1)|^2 count by their squared relative asymmetry; weighted by
// 1 / A_i(1) each counts alike, A_i(1) w_i the same for all, however asymmetric it starts.
TEST(OptimizeStiffness, WeightsKnownLoadsByTheirResponseOrByTheirOwnAsymmetry) {
  const Cuboid c;
  ASSERT_TRUE(c.setup);
  std::string error;
  Eigen::MatrixXd known;
  ASSERT_TRUE(DiscretizeNamedLoads({"outward", "random:3", "down_ends"}, c.mesh, *c.group,
                                   c.setup->nodal_volumes(), c.setup->boundary_areas(),
                                   c.setup->load_integration(), &known, &error))
      << error;
  std::vector<LoadEvaluation> at_one;  // the training operator is the volume one by default
  ASSERT_TRUE(
      EvaluateLoads(*c.setup, Eigen::VectorXd::Ones(c.mesh.num_tets()), known, &at_one, &error));
  StiffnessOptimizationOptions options = FastOptions(1);
  options.num_probe_loads = 0;
  options.force_compression = 0;  // keep the training forces as they are
  options.known_loads = known;
  StiffnessOptimizationResult by_response, by_asymmetry;
  ASSERT_TRUE(OptimizeStiffness(*c.setup, options, &by_response, &error)) << error;
  options.known_weights_by_asymmetry = true;
  ASSERT_TRUE(OptimizeStiffness(*c.setup, options, &by_asymmetry, &error)) << error;
  const Eigen::VectorXd w_response = by_response.training.weights.tail(3);
  const Eigen::VectorXd w_asymmetry = by_asymmetry.training.weights.tail(3);
  for (int j = 0; j < 3; ++j) {
    EXPECT_NEAR(w_response[j] * at_one[j].volume.magnitude,
                w_response[0] * at_one[0].volume.magnitude,
                1e-9 * w_response[0] * at_one[0].volume.magnitude)
        << j;
    EXPECT_NEAR(w_asymmetry[j] * at_one[j].volume.asymmetry,
                w_asymmetry[0] * at_one[0].volume.asymmetry,
                1e-9 * w_asymmetry[0] * at_one[0].volume.asymmetry)
        << j;
  }
  // The loads start unequally asymmetric, so the two weightings differ.
  EXPECT_GT(
      std::abs(std::log(w_asymmetry[1] / w_asymmetry[0]) - std::log(w_response[1] / w_response[0])),
      0.1);
  // The modes keep their weights either way.
  EXPECT_EQ(by_response.training.weights.head(10), by_asymmetry.training.weights.head(10));
}

TEST(OptimizeStiffness, IsDeterministic) {
  const Cuboid c;
  ASSERT_TRUE(c.setup);
  const StiffnessOptimizationOptions options = FastOptions(15);
  StiffnessOptimizationResult a, b;
  std::string error;
  ASSERT_TRUE(OptimizeStiffness(*c.setup, options, &a, &error)) << error;
  ASSERT_TRUE(OptimizeStiffness(*c.setup, options, &b, &error)) << error;
  EXPECT_EQ(a.s, b.s);  // bit-identical
  EXPECT_EQ(a.summary.objective_history, b.summary.objective_history);
}

TEST(OptimizeStiffness, RejectsInvalidBoundsWithAMessage) {
  const Cuboid c;
  ASSERT_TRUE(c.setup);
  StiffnessOptimizationResult result;
  for (const auto& [s_min, s_max] :
       std::vector<std::pair<double, double>>{{0.5, 0.2}, {0.0, 1.0}, {0.01, 0.9}}) {
    StiffnessOptimizationOptions options = FastOptions(6);
    options.s_min = s_min;
    options.s_max = s_max;
    std::string error;
    EXPECT_FALSE(OptimizeStiffness(*c.setup, options, &result, &error)) << s_min << " " << s_max;
    EXPECT_NE(error.find("s_min"), std::string::npos) << error;
  }
  StiffnessOptimizationOptions options = FastOptions(6);
  options.weight_reg = -1;
  std::string error;
  EXPECT_FALSE(OptimizeStiffness(*c.setup, options, &result, &error));
  EXPECT_NE(error.find("weight_reg"), std::string::npos) << error;
}

TEST(OptimizeStiffness, ReportsTooManyTrainingForces) {
  const Cuboid c;
  ASSERT_TRUE(c.setup);
  StiffnessOptimizationOptions options = FastOptions(6);
  options.training.num_forces = 3 * c.mesh.num_nodes();
  StiffnessOptimizationResult result;
  std::string error;
  EXPECT_FALSE(OptimizeStiffness(*c.setup, options, &result, &error));
  EXPECT_NE(error.find("training forces"), std::string::npos) << error;
}

}  // namespace
}  // namespace symmat
