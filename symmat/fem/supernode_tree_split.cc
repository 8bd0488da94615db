#include "symmat/fem/supernode_tree_split.h"

#include <algorithm>

#include <glog/logging.h>

namespace symmat {
namespace {

// The subtrees of roots dealt to two parts, heaviest first to the lighter part (ties to part
// 0). Returns the heavier part's work; parts[i] is the part of roots[i].
double DealSubtrees(const std::vector<int>& roots, const std::vector<double>& subtree_flops,
                    std::vector<int>* parts) {
  std::vector<int> by_weight(roots.size());
  for (size_t i = 0; i < roots.size(); ++i) by_weight[i] = static_cast<int>(i);
  std::stable_sort(by_weight.begin(), by_weight.end(),
                   [&](int a, int b) { return subtree_flops[roots[a]] > subtree_flops[roots[b]]; });
  double load[2] = {0.0, 0.0};
  parts->assign(roots.size(), 0);
  for (const int i : by_weight) {
    const int part = load[1] < load[0] ? 1 : 0;
    (*parts)[i] = part;
    load[part] += subtree_flops[roots[i]];
  }
  return std::max(load[0], load[1]);
}

}  // namespace

SupernodeTreeSplit SplitSupernodeTree(const SupernodeTree& tree, double solve_columns,
                                      double max_time_ratio) {
  const int num_supernodes = static_cast<int>(tree.parent.size());
  CHECK_EQ(tree.columns.size(), tree.parent.size());
  CHECK_EQ(tree.flops.size(), tree.parent.size());
  CHECK_EQ(tree.entries.size(), tree.parent.size());
  std::vector<double> subtree_flops(tree.flops), subtree_entries(tree.entries);
  std::vector<std::vector<int>> children(num_supernodes);
  std::vector<int> forest;  // roots of the subtrees below the top set
  double total_flops = 0.0, total_entries = 0.0;
  for (int q = 0; q < num_supernodes; ++q) {
    total_flops += tree.flops[q];
    total_entries += tree.entries[q];
    const int parent = tree.parent[q];
    if (parent < 0) {
      forest.push_back(q);
      continue;
    }
    CHECK_GT(parent, q) << "supernode tree not postordered";
    subtree_flops[parent] += subtree_flops[q];
    subtree_entries[parent] += subtree_entries[q];
    children[parent].push_back(q);
  }
  SupernodeTreeSplit best;
  const double serial_time = total_flops + 2.0 * total_entries * solve_columns;
  if (serial_time <= 0.0) return best;
  std::vector<int> top;
  double top_flops = 0.0, top_columns = 0.0;
  std::vector<int> best_top, best_forest, best_parts, parts;
  // The top set never needs to hold more than a few dozen supernodes before t^3 dominates.
  for (int cut = 0; cut < 64 && !forest.empty(); ++cut) {
    if (forest.size() >= 2) {
      const double heavier = DealSubtrees(forest, subtree_flops, &parts);
      double entries[2] = {0.0, 0.0};
      for (size_t i = 0; i < forest.size(); ++i) entries[parts[i]] += subtree_entries[forest[i]];
      const double t = top_columns;
      const double factorization = 2.0 * top_flops + heavier + t * t * t;
      const double solves = (4.0 * std::max(entries[0], entries[1]) + 6.0 * t * t) * solve_columns;
      const double ratio = (factorization + solves) / serial_time;
      if (ratio < std::min(best.modeled_time_ratio, max_time_ratio)) {
        best.modeled_time_ratio = ratio;
        best_top = top;
        best_forest = forest;
        best_parts = parts;
      }
    }
    if (top_columns * top_columns * top_columns > serial_time) break;
    auto heaviest = std::max_element(forest.begin(), forest.end(), [&](int a, int b) {
      return subtree_flops[a] < subtree_flops[b];
    });
    const int root = *heaviest;
    forest.erase(heaviest);
    top.push_back(root);
    top_flops += tree.flops[root];
    top_columns += tree.columns[root];
    forest.insert(forest.end(), children[root].begin(), children[root].end());
  }
  if (best_forest.empty()) return best;
  // Every supernode of a subtree in part p is in part p; children come before parents, so one
  // pass from the last supernode down hands each its parent's part.
  best.part.assign(num_supernodes, -1);
  for (const int q : best_top) best.part[q] = SupernodeTreeSplit::kTop;
  for (size_t i = 0; i < best_forest.size(); ++i) best.part[best_forest[i]] = best_parts[i];
  for (int q = num_supernodes - 1; q >= 0; --q) {
    if (best.part[q] < 0) best.part[q] = best.part[tree.parent[q]];
  }
  return best;
}

}  // namespace symmat
