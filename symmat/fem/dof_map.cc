#include "symmat/fem/dof_map.h"

#include <glog/logging.h>

namespace symmat {

DofMap MakeDofMap(int num_nodes, const std::vector<bool>& node_is_fixed) {
  CHECK_GE(num_nodes, 0);
  CHECK_EQ(static_cast<int>(node_is_fixed.size()), num_nodes);
  DofMap dofs;
  dofs.full_to_free.assign(3 * num_nodes, -1);
  for (int n = 0; n < num_nodes; ++n) {
    if (node_is_fixed[n]) continue;
    for (int c = 0; c < 3; ++c) {
      dofs.full_to_free[3 * n + c] = dofs.num_free();
      dofs.free_to_full.push_back(3 * n + c);
    }
  }
  return dofs;
}

Eigen::VectorXd Restrict(const DofMap& dofs, const Eigen::VectorXd& full) {
  return RestrictRows(dofs, full);
}

Eigen::VectorXd Expand(const DofMap& dofs, const Eigen::VectorXd& free) {
  return ExpandRows(dofs, free);
}

Eigen::MatrixXd RestrictRows(const DofMap& dofs, const Eigen::MatrixXd& full) {
  CHECK_EQ(full.rows(), dofs.num_full());
  Eigen::MatrixXd free(dofs.num_free(), full.cols());
  for (Eigen::Index k = 0; k < full.cols(); ++k) {
    for (int i = 0; i < dofs.num_free(); ++i) free(i, k) = full(dofs.free_to_full[i], k);
  }
  return free;
}

Eigen::MatrixXd ExpandRows(const DofMap& dofs, const Eigen::MatrixXd& free) {
  CHECK_EQ(free.rows(), dofs.num_free());
  Eigen::MatrixXd full = Eigen::MatrixXd::Zero(dofs.num_full(), free.cols());
  for (Eigen::Index k = 0; k < free.cols(); ++k) {
    for (int i = 0; i < dofs.num_free(); ++i) full(dofs.free_to_full[i], k) = free(i, k);
  }
  return full;
}

Eigen::SparseMatrix<double> RestrictColumns(const DofMap& dofs,
                                            const Eigen::SparseMatrix<double>& op) {
  CHECK_EQ(op.cols(), dofs.num_full());
  Eigen::SparseMatrix<double> selector(dofs.num_full(), dofs.num_free());
  for (int i = 0; i < dofs.num_free(); ++i) selector.insert(dofs.free_to_full[i], i) = 1.0;
  return op * selector;
}

}  // namespace symmat
