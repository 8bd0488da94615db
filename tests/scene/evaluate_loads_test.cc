#include "symmat/scene/evaluate_loads.h"

#include <gtest/gtest.h>

#include "symmat/symmetry/load_resultant.h"
#include "symmat/symmetry/symmetric_loads.h"
#include "tests/scene/cuboid_scene.h"

namespace symmat {
namespace {

using testing::CuboidScene;

TEST(EvaluateLoadsAndBalanced, AnswersTheLoadsAndTheirBalancedActingForcesInOneSolve) {
  const CuboidScene scene;
  ASSERT_TRUE(scene.setup);
  const TetMesh& mesh = scene.mesh;
  const Reflection& mirror = scene.mirror;
  const StaticSetup* setup = scene.setup.get();
  std::string error;
  Eigen::MatrixXd loads;
  ASSERT_TRUE(DiscretizeNamedLoads({"outward", "random:3"}, mesh, mirror, setup->nodal_volumes(),
                                   setup->boundary_areas(), setup->load_integration(), &loads,
                                   &error))
      << error;
  const Eigen::VectorXd s = Eigen::VectorXd::LinSpaced(mesh.num_tets(), 0.2, 1.0);

  // The acting forces: none on a fixed node, the others as they were.
  const Eigen::MatrixXd acting = ActingLoads(*setup, loads);
  for (int n = 0; n < mesh.num_nodes(); ++n) {
    const double expected = setup->node_is_fixed()[n] ? 0.0 : loads.row(3 * n).norm();
    EXPECT_EQ(acting.row(3 * n).norm(), expected) << n;
  }
  const Eigen::MatrixXd balanced = BalancedActingLoads(*setup, loads);
  for (int j = 0; j < 2; ++j) {
    EXPECT_GT(MeasureResultantAsymmetry(mesh, mirror, acting.col(j)).force, 1e-6) << j;
    EXPECT_LT(MeasureResultantAsymmetry(mesh, mirror, balanced.col(j)).force, 1e-12) << j;
  }

  std::vector<LoadEvaluation> plain, of_balanced, together, together_balanced;
  ASSERT_TRUE(EvaluateLoads(*setup, s, loads, &plain, &error)) << error;
  ASSERT_TRUE(EvaluateLoads(*setup, s, balanced, &of_balanced, &error)) << error;
  ASSERT_TRUE(EvaluateLoadsAndBalanced(*setup, s, loads, &together, &together_balanced, &error))
      << error;
  ASSERT_EQ(together.size(), 2u);
  ASSERT_EQ(together_balanced.size(), 2u);
  for (int j = 0; j < 2; ++j) {
    EXPECT_NEAR(together[j].boundary.l2_rel, plain[j].boundary.l2_rel,
                1e-12 * plain[j].boundary.l2_rel);
    EXPECT_NEAR(together_balanced[j].boundary.l2_rel, of_balanced[j].boundary.l2_rel,
                1e-12 * of_balanced[j].boundary.l2_rel);
    EXPECT_NE(together_balanced[j].boundary.l2_rel, together[j].boundary.l2_rel);
  }
}

// The resultants the CLIs report are those of the acting forces: a push along the mirror normal
// on a fixed node goes into the support and counts for nothing.
TEST(MeasureActingResultants, MeasuresTheForcesOnFreeNodesOnly) {
  const CuboidScene scene;
  ASSERT_TRUE(scene.setup);
  const TetMesh& mesh = scene.mesh;
  const StaticSetup* setup = scene.setup.get();
  int fixed = 0, free = 0;
  while (!setup->node_is_fixed()[fixed]) ++fixed;
  while (setup->node_is_fixed()[free]) ++free;
  Eigen::MatrixXd loads = Eigen::MatrixXd::Zero(3 * mesh.num_nodes(), 3);
  loads(3 * fixed, 0) = 1.0;  // on the support only
  loads(3 * free, 1) = 1.0;   // the same push on a free node: all of it asymmetric
  loads.col(2) = loads.col(0) + loads.col(1);
  const std::vector<ResultantAsymmetry> r = MeasureActingResultants(*setup, loads);
  ASSERT_EQ(r.size(), 3u);
  EXPECT_EQ(r[0].force, 0.0);
  EXPECT_EQ(r[0].moment, 0.0);
  EXPECT_NEAR(r[1].force, 1.0, 1e-12);
  EXPECT_EQ(r[2].force, r[1].force);
  EXPECT_EQ(r[2].moment, r[1].moment);
}

}  // namespace
}  // namespace symmat
