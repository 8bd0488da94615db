#include "symmat/fem/dof_map.h"

#include <gtest/gtest.h>

namespace symmat {
namespace {

TEST(DofMap, FreeDofsKeepTheOrderOfTheFullDofsAndFixedNodesLoseAllThreeComponents) {
  const DofMap dofs = MakeDofMap(4, {false, true, false, true});
  EXPECT_EQ(dofs.num_full(), 12);
  EXPECT_EQ(dofs.num_free(), 6);
  EXPECT_EQ(dofs.free_to_full, (std::vector<int>{0, 1, 2, 6, 7, 8}));
  EXPECT_EQ(dofs.full_to_free, (std::vector<int>{0, 1, 2, -1, -1, -1, 3, 4, 5, -1, -1, -1}));
}

TEST(DofMap, ExpandPutsExactZerosAtFixedDofsAndRestrictUndoesIt) {
  const DofMap dofs = MakeDofMap(3, {true, false, false});
  const Eigen::VectorXd free = Eigen::VectorXd::LinSpaced(6, 1.0, 6.0);
  const Eigen::VectorXd full = Expand(dofs, free);
  ASSERT_EQ(full.size(), 9);
  EXPECT_EQ(full.head<3>(), Eigen::Vector3d::Zero());
  EXPECT_EQ(full.tail<6>(), free);
  EXPECT_EQ(Restrict(dofs, full), free);
}

TEST(DofMap, RowVersionsActOnEveryColumn) {
  const DofMap dofs = MakeDofMap(3, {false, true, false});
  const Eigen::MatrixXd full = Eigen::MatrixXd::Random(9, 4);
  const Eigen::MatrixXd free = RestrictRows(dofs, full);
  ASSERT_EQ(free.rows(), 6);
  ASSERT_EQ(free.cols(), 4);
  for (int k = 0; k < 4; ++k) EXPECT_EQ(free.col(k), Restrict(dofs, full.col(k)));
  const Eigen::MatrixXd expanded = ExpandRows(dofs, free);
  EXPECT_EQ(expanded.middleRows<3>(3), Eigen::MatrixXd::Zero(3, 4));
  EXPECT_EQ(expanded.topRows<3>(), full.topRows<3>());
  EXPECT_EQ(expanded.bottomRows<3>(), full.bottomRows<3>());
}

TEST(DofMap, RestrictColumnsGivesTheOperatorOnTheFreeDofs) {
  const DofMap dofs = MakeDofMap(3, {false, true, false});
  const Eigen::MatrixXd dense = Eigen::MatrixXd::Random(5, 9);
  const Eigen::SparseMatrix<double> op = dense.sparseView();
  const Eigen::SparseMatrix<double> restricted = RestrictColumns(dofs, op);
  ASSERT_EQ(restricted.rows(), 5);
  ASSERT_EQ(restricted.cols(), 6);
  const Eigen::VectorXd free = Eigen::VectorXd::LinSpaced(6, 1.0, 6.0);
  EXPECT_TRUE((restricted * free).isApprox(dense * Expand(dofs, free), 1e-14));
  EXPECT_EQ(Eigen::MatrixXd(restricted).leftCols<3>(), dense.leftCols<3>());
  EXPECT_EQ(Eigen::MatrixXd(restricted).rightCols<3>(), dense.rightCols<3>());
}

}  // namespace
}  // namespace symmat
