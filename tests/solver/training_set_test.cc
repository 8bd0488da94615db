#include "symmat/solver/training_set.h"

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "symmat/scene/evaluate_loads.h"
#include "symmat/symmetry/symmetric_loads.h"
#include "tests/scene/cuboid_scene.h"

namespace symmat {
namespace {

using testing::CuboidScene;

// A_i(1) of every training force: the weighted squared asymmetry on the training operator (the
// volume one by default) of its answer at s = 1.
Eigen::VectorXd AsymmetriesAtOne(const StaticSetup& setup, const Eigen::MatrixXd& F_free) {
  std::vector<LoadEvaluation> at_one;
  std::string error;
  EXPECT_TRUE(EvaluateLoads(setup, Eigen::VectorXd::Ones(setup.mesh().num_tets()),
                            ExpandRows(setup.dofs(), F_free), &at_one, &error))
      << error;
  Eigen::VectorXd a(at_one.size());
  for (size_t i = 0; i < at_one.size(); ++i) a[i] = at_one[i].volume.asymmetry;
  return a;
}

// BuildTrainingSet with the default training operator (every node of Omega_1).
bool Build(const CuboidScene& scene, const StiffnessOptimizationOptions& options,
           TrainingForces* training, ForceCompression* compression, std::string* error) {
  const AsymmetryOperator& op = scene.setup->volume_operator();
  return BuildTrainingSet(*scene.setup, op, RestrictColumns(scene.setup->dofs(), op.S), options,
                          training, compression, error);
}

StiffnessOptimizationOptions FourGroups(const CuboidScene& scene) {
  StiffnessOptimizationOptions options;
  options.training.num_forces = 8;
  options.num_probe_loads = 5;
  options.probe_share = 2.0;
  options.num_smooth_probe_loads = 2;
  options.smooth_probe_share = 1.5;
  std::string error;
  EXPECT_TRUE(DiscretizeNamedLoads({"outward", "random:3", "down_ends"}, scene.mesh, scene.mirror,
                                   scene.setup->nodal_volumes(), scene.setup->boundary_areas(),
                                   scene.setup->load_integration(), &options.known_loads, &error))
      << error;
  options.known_share = 0.5;
  return options;
}

TEST(BuildTrainingSet, GivesEveryGroupItsShareOfTheEnergyAtSEqualOne) {
  const CuboidScene scene;
  ASSERT_TRUE(scene.setup);
  StiffnessOptimizationOptions options = FourGroups(scene);
  options.force_compression = 0;  // the groups' columns stay as they are: 8 modes, 5, 4, 3
  TrainingForces training;
  ForceCompression compression;
  std::string error;
  ASSERT_TRUE(Build(scene, options, &training, &compression, &error)) << error;
  ASSERT_EQ(training.F.cols(), 20);
  EXPECT_EQ(compression.num_after, 20);
  EXPECT_EQ(training.eigenvalues.size(), 8);
  const Eigen::VectorXd share =
      AsymmetriesAtOne(*scene.setup, training.F).cwiseProduct(training.weights);
  EXPECT_NEAR(share.head(8).sum(), 1.0, 1e-9);
  EXPECT_NEAR(share.segment(8, 5).sum(), 2.0, 1e-9);
  EXPECT_NEAR(share.segment(13, 4).sum(), 1.5, 1e-9);
  EXPECT_NEAR(share.tail(3).sum(), 0.5, 1e-9);
  // The modes keep the paper's weights 1/lambda among themselves.
  for (int i = 1; i < 8; ++i) {
    EXPECT_NEAR(training.weights[i] / training.weights[0],
                training.eigenvalues[0] / training.eigenvalues[i], 1e-9)
        << i;
  }
}

TEST(BuildTrainingSet, CompressesToTheDirectionsThatCarryTheEnergy) {
  const CuboidScene scene;
  ASSERT_TRUE(scene.setup);
  StiffnessOptimizationOptions options = FourGroups(scene);
  options.force_compression = 1e-3;
  TrainingForces training;
  ForceCompression compression;
  std::string error;
  ASSERT_TRUE(Build(scene, options, &training, &compression, &error)) << error;
  EXPECT_EQ(compression.num_before, 20);
  EXPECT_LT(compression.num_after, 20);
  EXPECT_EQ(training.F.cols(), compression.num_after);
  const double kept = AsymmetriesAtOne(*scene.setup, training.F).dot(training.weights);
  EXPECT_NEAR(kept, compression.kept_share * 5.0, 1e-9);
  EXPECT_GE(compression.kept_share, 1 - 1e-3);
}

TEST(BuildTrainingSet, TrainsTheSmoothProbesOnSeedsNoTableUses) {
  const std::vector<std::string> names = SmoothProbeLoadNames(2);
  EXPECT_EQ(names,
            (std::vector<std::string>{"random:2001", "random:2002", "field:2001", "field:2002"}));
  const CuboidScene scene;
  ASSERT_TRUE(scene.setup);
  StiffnessOptimizationOptions options;
  options.training.num_forces = 8;
  options.num_probe_loads = 0;
  options.num_smooth_probe_loads = 2;
  options.force_compression = 0;
  TrainingForces training;
  ForceCompression compression;
  std::string error;
  ASSERT_TRUE(Build(scene, options, &training, &compression, &error)) << error;
  ASSERT_EQ(training.F.cols(), 12);
  Eigen::MatrixXd smooth;
  ASSERT_TRUE(DiscretizeNamedLoads(names, scene.mesh, scene.mirror, scene.setup->nodal_volumes(),
                                   scene.setup->boundary_areas(), options.probe_integration,
                                   &smooth, &error))
      << error;
  EXPECT_LT((training.F.rightCols(4) - RestrictRows(scene.setup->dofs(), smooth)).norm(),
            1e-12 * smooth.norm());
}

TEST(BuildTrainingSet, RejectsAGroupWithNoAsymmetryToReduce) {
  const CuboidScene scene;
  ASSERT_TRUE(scene.setup);
  StiffnessOptimizationOptions options;
  options.training.num_forces = 8;
  options.num_probe_loads = 0;
  options.known_loads = Eigen::MatrixXd::Zero(3 * scene.mesh.num_nodes(), 2);
  TrainingForces training;
  ForceCompression compression;
  std::string error;
  EXPECT_FALSE(Build(scene, options, &training, &compression, &error));
  EXPECT_NE(error.find("the known training forces give no asymmetry at s = 1"), std::string::npos)
      << error;
}

}  // namespace
}  // namespace symmat
