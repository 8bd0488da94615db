// The gradient gather of the adjoint method (METHOD.md section 6, paper Appendix A):
//
//   g_e = sum_i lambda_{i,e}^T K_e u_{i,e}   for every tet e,
//
// with K_e the unscaled element stiffness, u_i the displacements and lambda_i the adjoints of
// the N training forces. The sum over forces is taken once per pair of nodes that share a tet,
// not once per tet. Split into the 3x3 node blocks K_ab of K_e,
//
//   g_e = sum_{a <= b} < K_ab, Q_ab > (halved for a = b),   Q_ab = Lambda_a^T U_b + U_a^T Lambda_b,
//
// where U_a (N by 3) holds node a's displacements under all forces, <A, B> = sum A_ij B_ij, and
// the pair (b, a) is folded into (a, b) by K_ba = K_ab^T. Q_ab (18 N multiply-adds) depends only
// on the two nodes, so it is formed once per node and once per edge of the mesh (V + E pairs,
// E about V + T) instead of in each of the ~5 tets around an edge and ~17 around a node. What
// is left per tet does not depend on N: with the closed form K_ab = lame_lambda G_a G_b^T +
// mu G_b G_a^T + mu (G_a . G_b) I (G_a = sqrt(vol) grad(phi_a), element_stiffness.h),
//
//   < K_ab, Q > = lame_lambda G_a^T Q G_b + mu G_b^T Q G_a + mu (G_a . G_b) tr Q.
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
  // Not thread-safe: the Q_ab live in a buffer of this object, kept between calls.
  void Gather(const Eigen::MatrixXd& Ut, const Eigen::MatrixXd& Lt, Eigen::VectorXd* g);

  // The number of node pairs (a, b), a <= b, of free nodes sharing a tet: the Q_ab formed.
  int num_node_pairs() const { return static_cast<int>(pairs_.size()); }

 private:
  // Two free nodes by the free index of their x dof, p <= q.
  struct NodePair {
    int p, q;
  };
  // One of the 10 node pairs of a tet: its index in pairs_ (-1 if a node is fixed) and the
  // local corners (a, b) in the order of the pair's (p, q).
  struct ElementPair {
    int pair;
    std::array<int, 2> corners;
  };
  struct Element {
    Eigen::Matrix<double, 4, 3> G;  // sqrt(|vol|) grad(phi_a) in row a
    std::array<ElementPair, 10> pairs;
  };
  std::vector<NodePair> pairs_;  // sorted by (p, q)
  std::vector<Element> elements_;
  Eigen::Matrix<double, 9, Eigen::Dynamic> Q_;  // column k: Q of pair k, 3x3 column-major
  double lame_lambda_, lame_mu_;
};

}  // namespace symmat

#endif  // SYMMAT_ENERGY_ADJOINT_GATHER_H_
