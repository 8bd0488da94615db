// Co-rotational linear elasticity (METHOD.md section 7; Muller and Gross 2004): linear elasticity
// measured in each element's rotated frame, so that large rotations of the wings of a fan or a
// bird produce no spurious forces.
//
// Per tet e with rest corners X_e and current corners x_e = X_e + u_e: the deformation gradient
// F = D_s D_m^{-1} (edge matrices), its rotation R by polar decomposition F = R P (SVD, with the
// reflection case turned into a rotation), and with R_e = I_4 (x) R,
//
//   f_e = -s_e R_e K_e (R_e^T x_e - X_e),      K_e^R = s_e R_e K_e R_e^T
//
// The tangent K^R ignores the derivative of R (the standard warped-stiffness approximation). K^R
// has the pattern of K(s), so it is written into a matrix of that pattern through a scatter map
// built once, and one symbolic analysis serves every step.
#ifndef SYMMAT_DYNAMICS_COROTATIONAL_H_
#define SYMMAT_DYNAMICS_COROTATIONAL_H_

#include <array>
#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "symmat/fem/stiffness_assembler.h"
#include "symmat/mesh/tet_mesh.h"

namespace symmat {

// The rotation of the polar decomposition F = R P (det R = +1; for det F < 0 the closest
// rotation, flipping the singular direction of least stretch).
Eigen::Matrix3d PolarRotation(const Eigen::Matrix3d& F);

class CorotationalElasticity {
 public:
  // mesh, assembler: outlive this object (assembler built on mesh). s: #T stiffness scales.
  CorotationalElasticity(const TetMesh& mesh, const StiffnessAssembler& assembler,
                         const Eigen::VectorXd& s);

  // For full displacements u (3 #V): the elastic forces (3 #V, full numbering, including the
  // reactions at fixed dofs) and, if K is not null, the warped stiffness on the free dofs (lower
  // triangle, the pattern of StiffnessAssembler::Assemble(); K is reset to it if needed).
  void Evaluate(const Eigen::VectorXd& u, Eigen::VectorXd* forces,
                Eigen::SparseMatrix<double>* K) const;

  // The elastic energy sum_e s_e d_e^T K_e d_e / 2, d_e = R_e^T x_e - X_e.
  double Energy(const Eigen::VectorXd& u) const;

 private:
  Eigen::Matrix3d Rotation(int e, const Eigen::VectorXd& u, Eigen::Matrix<double, 12, 1>* x) const;

  const TetMesh& mesh_;
  const StiffnessAssembler& assembler_;
  Eigen::VectorXd s_;
  std::vector<Eigen::Matrix3d> rest_edges_inverse_;  // D_m^{-1}
  std::vector<std::array<int, 144>> scatter_;        // index into valuePtr() of local (p, q), or -1
};

}  // namespace symmat

#endif  // SYMMAT_DYNAMICS_COROTATIONAL_H_
