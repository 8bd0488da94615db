// Where to cut a supernodal elimination tree so that two threads can factor its two halves at
// once (TwoPartCholesky): every subtree below a small top set goes to one of two parts, and the
// parts share nothing but the top.
#ifndef SYMMAT_FEM_SUPERNODE_TREE_SPLIT_H_
#define SYMMAT_FEM_SUPERNODE_TREE_SPLIT_H_

#include <vector>

namespace symmat {

// A supernodal elimination tree, children before parents (CHOLMOD's postorder).
struct SupernodeTree {
  std::vector<int> parent;      // -1 at a root
  std::vector<int> columns;     // number of columns of each supernode
  std::vector<double> flops;    // work of its factorization and of its updates to its ancestors
  std::vector<double> entries;  // its entries of L (what a solve reads)
};

struct SupernodeTreeSplit {
  static constexpr int kTop = 2;
  // Per supernode: 0 or 1 (its part), or kTop. Empty when no split is modeled to pay.
  std::vector<int> part;
  // Modeled time of a split evaluation over that of the serial one (1 without a split).
  double modeled_time_ratio = 1.0;
};

// Cuts the tree below a top set that grows from the roots, always by its heaviest subtree,
// and deals the subtrees below it to two parts, heaviest first to the lighter part. A cut is
// modeled on what an optimizer evaluation does: one factorization, then solves of
// solve_columns right-hand sides in all (2 flops per entry of L and column, each way).
//   Serial: the sum of all flops; the solves, their columns split in two halves on two
//   threads: 4 nnz(L) solve_columns / 2.
//   Split, for a top of t columns: the parts factored at once, each with the dense top block
//   (t^3 / 3, about the top's own work), their Schur complements summed (t^3) and the top
//   factored again: 2 top + max(part 0, part 1) + t^3; each column solved by both parts at once
//   (4 max(nnz_0, nnz_1) + 2 t^2 for each part's copy of the top block) and by the dense top
//   (4 t^2: the products with L_TT^p and L_TT^p^T, the solves with S).
// Keeps the cut of least modeled time if its ratio to the serial time is below max_time_ratio.
SupernodeTreeSplit SplitSupernodeTree(const SupernodeTree& tree, double solve_columns,
                                      double max_time_ratio);

}  // namespace symmat

#endif  // SYMMAT_FEM_SUPERNODE_TREE_SPLIT_H_
