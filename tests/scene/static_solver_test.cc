#include "symmat/scene/static_solver.h"

#include <gtest/gtest.h>
#include <Eigen/Cholesky>

#include "symmat/fem/dof_map.h"
#include "tests/scene/cuboid_scene.h"

namespace symmat {
namespace {

using testing::CuboidScene;

// K(s) U = F by a dense solve on the free dofs, zero on the fixed ones.
Eigen::MatrixXd DenseSolve(const StaticSetup& setup, const Eigen::VectorXd& s,
                           const Eigen::MatrixXd& loads) {
  Eigen::SparseMatrix<double> K;
  setup.assembler().Assemble(s, &K);
  const Eigen::MatrixXd dense =
      Eigen::MatrixXd(Eigen::SparseMatrix<double>(K.selfadjointView<Eigen::Lower>()));
  return ExpandRows(setup.dofs(), dense.llt().solve(RestrictRows(setup.dofs(), loads)));
}

TEST(StaticSolver, SolvesForSeveralScalesOnOneAnalysisAsFreshSolvesDo) {
  const CuboidScene scene;
  ASSERT_TRUE(scene.setup);
  const StaticSetup& setup = *scene.setup;
  const int num_tets = scene.mesh.num_tets();
  std::srand(7);
  const Eigen::MatrixXd loads = Eigen::MatrixXd::Random(3 * scene.mesh.num_nodes(), 3);
  StaticSolver solver(setup);
  std::string error;
  for (const Eigen::VectorXd& s :
       {Eigen::VectorXd(Eigen::VectorXd::Ones(num_tets)),
        Eigen::VectorXd(Eigen::VectorXd::LinSpaced(num_tets, 0.01, 1.0)),
        Eigen::VectorXd(Eigen::VectorXd::LinSpaced(num_tets, 1.0, 0.3))}) {
    Eigen::MatrixXd reused, fresh;
    ASSERT_TRUE(solver.Solve(s, loads, &reused, &error)) << error;
    ASSERT_TRUE(setup.Solve(s, loads, &fresh, &error)) << error;
    EXPECT_EQ(reused, fresh);  // the same analysis, so the same factor to the last bit
    const Eigen::MatrixXd expected = DenseSolve(setup, s, loads);
    EXPECT_LT((reused - expected).norm(), 1e-9 * expected.norm());
    for (int n = 0; n < scene.mesh.num_nodes(); ++n) {
      if (setup.node_is_fixed()[n]) EXPECT_EQ(reused.middleRows<3>(3 * n).norm(), 0.0) << n;
    }
  }
}

TEST(StaticSolver, ReportsAnIndefiniteStiffnessAndSolvesAgainAfterIt) {
  const CuboidScene scene;
  ASSERT_TRUE(scene.setup);
  const int num_tets = scene.mesh.num_tets();
  const Eigen::MatrixXd loads = Eigen::MatrixXd::Ones(3 * scene.mesh.num_nodes(), 1);
  StaticSolver solver(*scene.setup);
  Eigen::MatrixXd u;
  std::string error;
  EXPECT_FALSE(solver.Solve(Eigen::VectorXd::Constant(num_tets, -1.0), loads, &u, &error));
  EXPECT_FALSE(error.empty());
  error.clear();
  EXPECT_TRUE(solver.Solve(Eigen::VectorXd::Ones(num_tets), loads, &u, &error)) << error;
  EXPECT_GT(u.norm(), 0);
}

}  // namespace
}  // namespace symmat
