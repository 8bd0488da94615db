#include "symmat/solver/stiffness_safeguard.h"

#include <random>

#include <gtest/gtest.h>

#include "symmat/fem/fixed_regions.h"
#include "symmat/scene/evaluate_loads.h"
#include "symmat/scene/scene_config.h"
#include "symmat/solver/optimize_stiffness.h"
#include "symmat/symmetry/builtin_groups.h"
#include "symmat/symmetry/parse_symmetry.h"
#include "symmat/symmetry/symmetric_loads.h"
#include "tests/symmetry/symmetric_meshes.h"

namespace symmat {
namespace {

// A shipped scene with its mesh, group and setup.
struct SceneSetup {
  SceneConfig config;
  TetMesh mesh;
  std::unique_ptr<SymmetryGroup> group;
  std::unique_ptr<StaticSetup> setup;

  explicit SceneSetup(const std::string& file) {
    std::string error;
    EXPECT_TRUE(ReadSceneConfig(testing::ScenePath(file), &config, &error)) << error;
    EXPECT_TRUE(ReadMesh(config.mesh_path, &mesh, nullptr, &error)) << error;
    EXPECT_TRUE(ParseSymmetry(config.symmetry, &group, &error)) << error;
    std::vector<FixedRegion> regions;
    EXPECT_TRUE(ParseFixedRegions(config.fix, &regions, &error)) << error;
    setup = StaticSetup::Create(mesh, *group, regions, config.material, nullptr, &error);
    EXPECT_TRUE(setup) << error;
  }
};

// The smallest ratio l2_rel(1) / l2_rel(s) over the loads, on both measures of the safeguard.
double WorstRatio(const StaticSetup& setup, const std::vector<std::string>& names,
                  const Eigen::VectorXd& s) {
  Eigen::MatrixXd loads;
  std::string error;
  EXPECT_TRUE(DiscretizeNamedLoads(names, setup.mesh(), setup.group(), setup.nodal_volumes(),
                                   setup.boundary_areas(), setup.load_integration(), &loads,
                                   &error))
      << error;
  std::vector<LoadEvaluation> before, after;
  EXPECT_TRUE(EvaluateLoads(setup, Eigen::VectorXd::Ones(s.size()), loads, &before, &error));
  EXPECT_TRUE(EvaluateLoads(setup, s, loads, &after, &error));
  double worst = 1e300;
  for (size_t j = 0; j < before.size(); ++j) {
    worst = std::min({worst, before[j].boundary.l2_rel / after[j].boundary.l2_rel,
                      before[j].all_boundary.l2_rel / after[j].all_boundary.l2_rel});
  }
  return worst;
}

TEST(StiffnessSafeguard, StepsBackAsFarAsItMustAndNoFurther) {
  const SceneSetup scene("cuboid_1k.json");
  ASSERT_TRUE(scene.setup);
  // Scales drawn at random make the answer more asymmetric than s = 1 does.
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> uniform(0.3, 1.0);
  Eigen::VectorXd random_s(scene.mesh.num_tets());
  for (int e = 0; e < random_s.size(); ++e) random_s[e] = uniform(rng);
  Eigen::VectorXd s = random_s;
  StiffnessSafeguardOptions options;
  options.num_validation_loads = 3;
  options.steps = 8;
  StiffnessSafeguardResult result;
  std::string error;
  ASSERT_TRUE(ApplyStiffnessSafeguard(*scene.setup, options, &s, &result, &error)) << error;
  ASSERT_EQ(result.validation_loads.size(), 9u);
  EXPECT_EQ(result.validation_loads.front(), "random:501");
  EXPECT_EQ(result.validation_loads[5], "field:503");
  EXPECT_EQ(result.validation_loads.back(), "surface:503");
  ASSERT_LT(result.step, 1.0);
  const Eigen::VectorXd ones = Eigen::VectorXd::Ones(s.size());
  EXPECT_LT((s - (ones + result.step * (random_s - ones))).norm(), 1e-12);
  // What it kept passes, and the next step up does not.
  if (result.step > 0) {
    EXPECT_GE(WorstRatio(*scene.setup, result.validation_loads, s), 1.0);
    EXPECT_NEAR(result.worst_ratio, WorstRatio(*scene.setup, result.validation_loads, s), 1e-12);
  }
  const Eigen::VectorXd next = ones + (result.step + 1.0 / options.steps) * (random_s - ones);
  EXPECT_LT(WorstRatio(*scene.setup, result.validation_loads, next), 1.0);
  // It names the validation loads that the scales it was given made worse, and only those.
  std::vector<std::string> worse;
  for (const std::string& name : result.validation_loads)
    if (WorstRatio(*scene.setup, {name}, random_s) < 1.0) worse.push_back(name);
  EXPECT_FALSE(worse.empty());
  EXPECT_EQ(result.worse_at_optimum, worse);
}

TEST(StiffnessSafeguard, ValidatesOnTheFamiliesItIsGiven) {
  const SceneSetup scene("cuboid_1k.json");
  ASSERT_TRUE(scene.setup);
  Eigen::VectorXd s = Eigen::VectorXd::Ones(scene.mesh.num_tets());
  StiffnessSafeguardOptions options;
  options.num_validation_loads = 2;
  options.kinds = {"tip", "surface"};
  StiffnessSafeguardResult result;
  std::string error;
  ASSERT_TRUE(ApplyStiffnessSafeguard(*scene.setup, options, &s, &result, &error)) << error;
  EXPECT_EQ(result.validation_loads,
            (std::vector<std::string>{"tip:501", "tip:502", "surface:501", "surface:502"}));
  EXPECT_EQ(result.step, 1.0);  // s = 1 is as asymmetric as s = 1
}

TEST(StiffnessSafeguard, KeepsScalesThatLeaveASymmetricMeshSymmetric) {
  // A mesh symmetric by construction and scales symmetric under its mirror: every answer stays
  // symmetric to rounding, which the safeguard must not read as worse.
  const TetMesh mesh = testing::MirroredHalfBox();
  const Reflection mirror(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX());
  std::vector<FixedRegion> regions;
  std::string error;
  ASSERT_TRUE(ParseFixedRegions("slab:0,0,0:1,0,0:0.3", &regions, &error)) << error;
  const auto setup =
      StaticSetup::Create(mesh, mirror, regions, MaterialParameters(), nullptr, &error);
  ASSERT_TRUE(setup) << error;
  Eigen::VectorXd s(mesh.num_tets());
  for (int t = 0; t < mesh.num_tets(); ++t) {
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    for (int j = 0; j < 4; ++j) centroid += mesh.V.row(mesh.T(t, j)).transpose() / 4;
    s[t] = 0.5 + 0.4 * std::cos(3 * centroid.x());  // even in x
  }
  const Eigen::VectorXd symmetric_s = s;
  StiffnessSafeguardResult result;
  ASSERT_TRUE(ApplyStiffnessSafeguard(*setup, StiffnessSafeguardOptions(), &s, &result, &error))
      << error;
  EXPECT_EQ(result.step, 1.0);
  EXPECT_EQ(result.worst_ratio, 1.0);
  EXPECT_EQ(s, symmetric_s);
}

TEST(StiffnessSafeguard, IsOffWithoutValidationLoadsAndRejectsZeroStepsOrTooManyLoads) {
  const SceneSetup scene("cuboid_1k.json");
  ASSERT_TRUE(scene.setup);
  Eigen::VectorXd s = Eigen::VectorXd::Constant(scene.mesh.num_tets(), 0.5);
  StiffnessSafeguardOptions options;
  options.num_validation_loads = 0;
  StiffnessSafeguardResult result;
  std::string error;
  ASSERT_TRUE(ApplyStiffnessSafeguard(*scene.setup, options, &s, &result, &error));
  EXPECT_TRUE(result.validation_loads.empty());
  EXPECT_EQ(result.step, 1.0);
  EXPECT_EQ(s, Eigen::VectorXd::Constant(scene.mesh.num_tets(), 0.5));
  options.num_validation_loads = 2;
  options.steps = 0;
  EXPECT_FALSE(ApplyStiffnessSafeguard(*scene.setup, options, &s, &result, &error));
  EXPECT_NE(error.find("steps must be at least 1"), std::string::npos) << error;
  options.steps = 10;
  options.num_validation_loads = 501;  // random:1001 would be a held-out load
  EXPECT_FALSE(ApplyStiffnessSafeguard(*scene.setup, options, &s, &result, &error));
  EXPECT_NE(error.find("at most 500 validation loads"), std::string::npos) << error;
}

TEST(StiffnessSafeguard, KeepsTheTenfoldGradedCuboidsUnseenLoadsFromGettingWorse) {
  // scenes/cuboid_graded10_4k: 93 tets, one through the section, on the coarse half. Unguarded,
  // the optimizer makes loads it never saw more asymmetric there (BUILD_NOTES.md, "The hard
  // case"); with the safeguard none of the held-out ones gets worse.
  const SceneSetup scene("cuboid_graded10_4k.json");
  ASSERT_TRUE(scene.setup);
  // The training of session 9, without the smooth probes: after 30 iterations it makes loads it
  // never saw worse there, the case the safeguard was built for.
  StiffnessOptimizationOptions options;
  options.max_iterations = 30;
  options.progress = false;
  options.end_pull_guards.clear();
  options.num_smooth_probe_loads = 0;
  const std::vector<std::string> held_out = {"random:1001", "random:1009", "down_ends"};
  StiffnessOptimizationResult result;
  std::string error;
  options.safeguard.num_validation_loads = 0;
  ASSERT_TRUE(OptimizeStiffness(*scene.setup, options, &result, &error)) << error;
  EXPECT_LT(WorstRatio(*scene.setup, held_out, result.s), 1.0);  // without it, worse
  options.safeguard = StiffnessSafeguardOptions();
  ASSERT_TRUE(OptimizeStiffness(*scene.setup, options, &result, &error)) << error;
  EXPECT_LT(result.safeguard.step, 1.0);
  EXPECT_GE(WorstRatio(*scene.setup, held_out, result.s), 1.0);
  // It names the validation loads that got worse at the optimizer's s.
  EXPECT_FALSE(result.safeguard.worse_at_optimum.empty());
}

}  // namespace
}  // namespace symmat
