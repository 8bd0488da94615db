// Where to cut a supernodal elimination tree so that two threads can factor its two halves at
// once (TwoPartCholesky): every subtree below a small top set goes to one of two parts, and the
// parts share nothing but the top.
#ifndef SYMMAT_FEM_SUPERNODE_TREE_SPLIT_H_
#define SYMMAT_FEM_SUPERNODE_TREE_SPLIT_H_

#include <vector>

namespace symmat {

// A supernodal elimination tree, children before parents (CHOLMOD's postorder).
struct SupernodeTree {
  std::vector<int> parent;    // -1 at a root
  std::vector<int> columns;   // number of columns of each supernode
  std::vector<double> flops;  // work of its factorization and of its updates to its ancestors
};

struct SupernodeTreeSplit {
  static constexpr int kTop = 2;
  // Per supernode: 0 or 1 (its part), or kTop. Empty when no split is modeled to pay.
  std::vector<int> part;
  // Modeled time of the split factorization over that of the serial one (1 without a split).
  double modeled_time_ratio = 1.0;
};

// Cuts the tree below a top set that grows from the roots, always by its heaviest subtree,
// and deals the subtrees below it to two parts, heaviest first to the lighter part. Each cut is
// modeled as two parts factored at once, each with the dense top block of t columns (t^3 / 3,
// about the top's own work), their Schur complements summed (t^3) and the top factored again:
// time = 2 top + max(part 0, part 1) + t^3. Keeps the cut of least modeled time if it is below
// max_time_ratio of the serial time (the sum of all flops).
SupernodeTreeSplit SplitSupernodeTree(const SupernodeTree& tree, double max_time_ratio);

}  // namespace symmat

#endif  // SYMMAT_FEM_SUPERNODE_TREE_SPLIT_H_
