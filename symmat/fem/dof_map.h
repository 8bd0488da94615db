// The numbering of free degrees of freedom after exact Dirichlet elimination (METHOD.md
// section 4): fixed nodes keep all three components at zero and are removed from the system.
//
// The full numbering is node-major, dof 3 n + c for component c of node n (3 #V dofs). Free dofs
// keep the relative order of their full dofs, so the stiffness restricted to free dofs has the
// same band structure as the full one. Restrict/Expand move nodal vectors (one per column for
// the *Rows versions) between the two numberings; RestrictColumns does it for an operator's
// columns.
#ifndef SYMMAT_FEM_DOF_MAP_H_
#define SYMMAT_FEM_DOF_MAP_H_

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <vector>

namespace symmat {

struct DofMap {
  // Size 3 #V: the free index of each full dof, -1 for a fixed dof.
  std::vector<int> full_to_free;
  // Size num_free(): the full index of each free dof, increasing.
  std::vector<int> free_to_full;

  int num_free() const { return static_cast<int>(free_to_full.size()); }
  int num_full() const { return static_cast<int>(full_to_free.size()); }
};

// The map for num_nodes nodes; node_is_fixed has size num_nodes, true fixes all three
// components of that node.
DofMap MakeDofMap(int num_nodes, const std::vector<bool>& node_is_fixed);

// The free entries of a full nodal vector (size 3 #V -> num_free()).
Eigen::VectorXd Restrict(const DofMap& dofs, const Eigen::VectorXd& full);

// The full nodal vector with the given free entries and exact zeros at fixed dofs
// (size num_free() -> 3 #V).
Eigen::VectorXd Expand(const DofMap& dofs, const Eigen::VectorXd& free);

// Restrict applied to every column: (3 #V) x k -> num_free() x k.
Eigen::MatrixXd RestrictRows(const DofMap& dofs, const Eigen::MatrixXd& full);

// Expand applied to every column: num_free() x k -> (3 #V) x k, zero rows at fixed dofs.
Eigen::MatrixXd ExpandRows(const DofMap& dofs, const Eigen::MatrixXd& free);

// The columns of an operator on nodal vectors (rows by 3 #V) at the free dofs: rows by
// num_free(), so that restricted times free equals the operator times the expanded vector.
Eigen::SparseMatrix<double> RestrictColumns(const DofMap& dofs,
                                            const Eigen::SparseMatrix<double>& op);

}  // namespace symmat

#endif  // SYMMAT_FEM_DOF_MAP_H_
