#include "symmat/fem/supernode_tree_split.h"

#include <gtest/gtest.h>

#include <utility>
#include <vector>

namespace symmat {
namespace {

constexpr int kTop = SupernodeTreeSplit::kTop;

// The tests without solves (solve_columns 0) check the factorization's part of the model.

SupernodeTree MakeTree(std::vector<int> parent, std::vector<int> columns, std::vector<double> flops,
                       std::vector<double> entries) {
  SupernodeTree tree;
  tree.parent = std::move(parent);
  tree.columns = std::move(columns);
  tree.flops = std::move(flops);
  tree.entries = std::move(entries);
  return tree;
}

// Two subtrees of two supernodes each under a root of one column:
//   0 -> 1 -> 4 <- 3 <- 2
SupernodeTree TwoBranches(double left, double right) {
  return MakeTree({1, 4, 3, 4, -1}, {3, 3, 3, 3, 1}, {left, left, right, right, 1.0},
                  {10, 10, 10, 10, 1});
}

TEST(SplitSupernodeTree, PutsTwoEqualBranchesInTwoPartsBelowTheirRoot) {
  const SupernodeTreeSplit split = SplitSupernodeTree(TwoBranches(100, 100), 0.0, 0.8);
  ASSERT_EQ(split.part.size(), 5u);
  EXPECT_EQ(split.part[4], kTop);
  EXPECT_EQ(split.part[0], split.part[1]);
  EXPECT_EQ(split.part[2], split.part[3]);
  EXPECT_NE(split.part[0], split.part[2]);
  // 2 top + max(part) + t^3 = 2 + 200 + 1 over 401.
  EXPECT_NEAR(split.modeled_time_ratio, 203.0 / 401.0, 1e-12);
}

TEST(SplitSupernodeTree, SplitsTwoRootsWithoutATop) {
  const SupernodeTree tree = MakeTree({1, -1, 3, -1}, {4, 4, 4, 4}, {10, 10, 10, 10}, {1, 1, 1, 1});
  const SupernodeTreeSplit split = SplitSupernodeTree(tree, 0.0, 0.8);
  ASSERT_EQ(split.part.size(), 4u);
  EXPECT_EQ(split.part[0], split.part[1]);
  EXPECT_EQ(split.part[2], split.part[3]);
  EXPECT_NE(split.part[0], split.part[2]);
  EXPECT_NE(split.part[0], kTop);
  EXPECT_NEAR(split.modeled_time_ratio, 0.5, 1e-12);
}

TEST(SplitSupernodeTree, DoesNotSplitAChainOrALopsidedTree) {
  const SupernodeTree chain = MakeTree({1, 2, 3, -1}, {2, 2, 2, 2}, {5, 5, 5, 5}, {1, 1, 1, 1});
  EXPECT_TRUE(SplitSupernodeTree(chain, 0.0, 0.8).part.empty());
  EXPECT_EQ(SplitSupernodeTree(chain, 0.0, 0.8).modeled_time_ratio, 1.0);
  // One branch with 9 times the work of the other: at best (2 + 900 + 1) / 1001 > 0.8.
  EXPECT_TRUE(SplitSupernodeTree(TwoBranches(450, 50), 0.0, 0.8).part.empty());
}

TEST(SplitSupernodeTree, DoesNotSplitBelowAWideTop) {
  // A top of 10 columns costs 10^3 in the model, more than the branches save.
  SupernodeTree tree = TwoBranches(100, 100);
  tree.columns[4] = 10;
  EXPECT_TRUE(SplitSupernodeTree(tree, 0.0, 0.8).part.empty());
}

TEST(SplitSupernodeTree, CutsThroughAChainAboveTheFork) {
  // 0 -> 2 <- 1, 2 -> 3: the top is the chain {3, 2}, the parts are 0 and 1.
  const SupernodeTree tree = MakeTree({2, 2, 3, -1}, {1, 1, 1, 1}, {100, 100, 1, 1}, {1, 1, 1, 1});
  const SupernodeTreeSplit split = SplitSupernodeTree(tree, 0.0, 0.8);
  ASSERT_EQ(split.part.size(), 4u);
  EXPECT_EQ(split.part[3], kTop);
  EXPECT_EQ(split.part[2], kTop);
  EXPECT_NE(split.part[0], split.part[1]);
  EXPECT_NE(split.part[0], kTop);
  EXPECT_NE(split.part[1], kTop);
  // 2 * 2 + 100 + 2^3 over 202.
  EXPECT_NEAR(split.modeled_time_ratio, 112.0 / 202.0, 1e-12);
}

TEST(SplitSupernodeTree, CountsTheSolvesThatATopBlockSlowsDown) {
  // Two branches of 200 flops and 10 entries each under a top of 3 columns: the factorization
  // alone is worth splitting, (2 + 200 + 27) / 401; with 10 solve columns each entry costs 2
  // (serially) or 4 (split) flops per column, and the top block 6 t^2:
  // serial 401 + 2 * 41 * 10 = 1221, split 229 + (4 * 10 + 54) * 10 = 1169.
  SupernodeTree tree = TwoBranches(100, 100);
  tree.columns[4] = 3;
  tree.entries = {5, 5, 5, 5, 21};
  EXPECT_NEAR(SplitSupernodeTree(tree, 0.0, 0.8).modeled_time_ratio, 229.0 / 401.0, 1e-12);
  EXPECT_TRUE(SplitSupernodeTree(tree, 10.0, 0.8).part.empty());
  EXPECT_NEAR(SplitSupernodeTree(tree, 10.0, 1.0).modeled_time_ratio, 1169.0 / 1221.0, 1e-12);
}

}  // namespace
}  // namespace symmat
