// The gradient gather of the adjoint method (METHOD.md section 6, paper Appendix A):
//
//   g_e = sum_i lambda_{i,e}^T K_e u_{i,e}   for every tet e,
//
// with K_e the unscaled element stiffness, u_i the displacements and lambda_i the adjoints of
// the N training forces. Evaluated in the closed form of K_e (element_stiffness.h) instead of
// through the 12x12 matrix: with the scaled displacement gradient H(u) = sqrt(vol) sum_a u_a
// grad(phi_a)^T (a 3x3 matrix per force),
//
//   lambda^T K_e u = lame_lambda tr H(lambda) tr H(u) + mu (H(lambda) : H(u) + H(lambda) : H(u)^T),
//
// which costs about 100 N multiply-adds per tet against 144 N for the matrix form, and reads
// each node's three dofs as one contiguous block.
#ifndef SYMMAT_ENERGY_ADJOINT_GATHER_H_
#define SYMMAT_ENERGY_ADJOINT_GATHER_H_

#include <array>
#include <vector>

#include <Eigen/Core>

#include "symmat/fem/stiffness_assembler.h"
#include "symmat/mesh/tet_mesh.h"

namespace symmat {

class AdjointGather {
 public:
  // mesh, assembler: the mesh and the assembler of K(s) (its dof map and material). A node's
  // dofs must be all free or all fixed (what DofMap produces); CHECK-fails otherwise.
  AdjointGather(const TetMesh& mesh, const StiffnessAssembler& assembler);

  // g (#T) from Ut and Lt, the displacements and adjoints transposed (N by num_free: column d
  // holds dof d of every force), so that a node's dofs are 3 contiguous columns.
  void Gather(const Eigen::MatrixXd& Ut, const Eigen::MatrixXd& Lt, Eigen::VectorXd* g) const;

 private:
  struct Element {
    Eigen::Matrix<double, 4, 3> G;  // sqrt(|vol|) grad(phi_a) in row a
    std::array<int, 4> first_dof;   // free index of the node's x dof, -1 if the node is fixed
  };
  std::vector<Element> elements_;
  double lame_lambda_, lame_mu_;
};

}  // namespace symmat

#endif  // SYMMAT_ENERGY_ADJOINT_GATHER_H_
