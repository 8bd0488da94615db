// Assembly of the scaled global stiffness K(s) = sum_e s_e K_e (METHOD.md sections 2 and 6),
// restricted to the free dofs of a DofMap, for an optimizer that re-assembles it at every
// iterate s while the sparsity pattern never changes.
//
// The element matrices K_e are computed once, in parallel, and kept (144 doubles per tet, for
// element_stiffness(), and their 78 lower-triangular entries packed, which is all Assemble()
// reads). The first Assemble() sets the pattern of K; later calls recognise the pattern and
// only overwrite the values through a scatter map precomputed per element (for each local
// entry, its index in valuePtr()), in O(nnz(K) + 78 #T) time. K is stored as its LOWER triangle
// (row >= col in free numbering), column-major and compressed, which is what SparseCholesky
// takes; every column holds its diagonal entry first. Accumulation is serial in element order,
// so equal inputs give bit-identical values. Assembly streams memory: reading the packed entries
// instead of the full K_e made it 1.4x faster at 12k tets and 1.5-2x at 96k (0.74 and 10-11 ms,
// `bm_fem`), a 500-iteration run 3-4% shorter; a parallel sum over the nonzeros was slower
// (BUILD_NOTES.md, "OpenMP inside CHOLMOD"). Memory: about 2.1 kB per tet.
#ifndef SYMMAT_FEM_STIFFNESS_ASSEMBLER_H_
#define SYMMAT_FEM_STIFFNESS_ASSEMBLER_H_

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <array>
#include <vector>

#include "symmat/fem/dof_map.h"
#include "symmat/mesh/tet_mesh.h"

namespace symmat {

class StiffnessAssembler {
 public:
  // mesh: the tets (copied only for their element matrices; the mesh need not outlive this).
  // dofs: free numbering of the 3 #V nodal dofs (kept by value). youngs_modulus E0 > 0 and
  // poisson_ratio nu in (-1, 0.5) of the unscaled material.
  StiffnessAssembler(const TetMesh& mesh, const DofMap& dofs, double youngs_modulus,
                     double poisson_ratio);

  // K = sum_e s_e K_e (+ the constant term, if set) over free dofs, lower triangle only.
  // s: #T element scales (unitless). K: num_free() x num_free(); reset to the pattern unless it
  // already has it.
  void Assemble(const Eigen::VectorXd& s, Eigen::SparseMatrix<double>* K) const;

  // A term that does not depend on s, added by every later Assemble(): the penalty springs of
  // point constraints (scene/point_constraints.h). entries: (row, col, value) on free dofs with
  // row >= col, each within the pattern (the dofs of one tet); repeated entries add up.
  // CHECK-fails for an entry outside the pattern.
  void SetConstantTerm(const std::vector<Eigen::Triplet<double>>& lower_entries);
  // y_full += K_c x_full for the constant term K_c (3 #V vectors; nothing without one), for
  // models that build their own K (co-rotational).
  void MultiplyConstantTerm(const Eigen::VectorXd& x_full, Eigen::VectorXd* y_full) const;
  bool has_constant_term() const { return !constant_entries_.empty(); }

  // K += diag(d_free), e.g. to form M + h^2 K (METHOD.md section 7). d_free: num_free()
  // entries. K must have been produced by Assemble() of this assembler.
  void AddDiagonal(const Eigen::VectorXd& d_free, Eigen::SparseMatrix<double>* K) const;

  // The unscaled 12x12 K_e of tet e, node-major dofs of its nodes mesh.T.row(e).
  const Eigen::Matrix<double, 12, 12>& element_stiffness(int e) const;

  int num_tets() const { return static_cast<int>(element_stiffness_.size()); }
  double youngs_modulus() const { return youngs_modulus_; }
  double poisson_ratio() const { return poisson_ratio_; }
  int num_free() const { return dofs_.num_free(); }
  const DofMap& dofs() const { return dofs_; }
  // nnz of the lower-triangular K.
  int num_nonzeros() const { return static_cast<int>(pattern_inner_.size()); }

 private:
  // Whether K already has this assembler's pattern (sizes and index arrays).
  bool HasPattern(const Eigen::SparseMatrix<double>& K) const;

  // The 78 lower-triangular local entries (p >= q) of a 12x12 element matrix.
  static constexpr int kLocalEntries = 78;

  DofMap dofs_;
  double youngs_modulus_, poisson_ratio_;
  std::vector<Eigen::Matrix<double, 12, 12>> element_stiffness_;
  // The same K_e, only their 78 lower-triangular entries in local-entry order, one tet after the
  // other: what Assemble() reads, half the memory traffic of the full matrices.
  std::vector<double> lower_entries_;
  // Pattern of the lower-triangular K in compressed column form.
  std::vector<int> pattern_outer_;
  std::vector<int> pattern_inner_;
  // scatter_[e][l]: index into valuePtr() of local entry l of tet e, -1 if a dof is fixed.
  std::vector<std::array<int, kLocalEntries>> scatter_;
  // The constant term: its values in the pattern (empty: none) and its entries.
  std::vector<double> constant_values_;
  std::vector<Eigen::Triplet<double>> constant_entries_;
};

}  // namespace symmat

#endif  // SYMMAT_FEM_STIFFNESS_ASSEMBLER_H_
