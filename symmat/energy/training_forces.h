// Training forces: the lowest symmetric load modes (METHOD.md section 5, paper eq. 25).
//
// The modes solve  K(1) z = lambda W_v z  inside Ker(S), on the free dofs (kNodal: only those
// that S touches, as in the paper). Instead of a dense SVD of S (the paper), the kernel
// constraint is imposed by a stiff penalty: the N smallest eigenpairs of
// (K + rho S^T W S) z = lambda W_v z are found by shift-invert Lanczos (Spectra) on one sparse
// Cholesky factorization. A mode that violates S z = 0 pays rho |W^{1/2} S z|^2, with
// rho = penalty * tr(K) / tr(S^T W S) (a unitless penalty), so the modes found are symmetric to
// about lambda / rho; TrainingForces::max_kernel_residual reports the largest
// |W^{1/2} S z| / |W_v^{1/2} z| actually reached.
//
// The force of mode i is f_i = W_v z_i (kDensity: z_i read as a force density, consistent on
// meshes with unequal elements) or f_i = z_i (kNodal: the paper's choice), with weight
// 1 / lambda_i.
#ifndef SYMMAT_ENERGY_TRAINING_FORCES_H_
#define SYMMAT_ENERGY_TRAINING_FORCES_H_

#include <string>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "symmat/fem/stiffness_assembler.h"

namespace symmat {

enum class ForceModel { kDensity, kNodal };

struct TrainingForceOptions {
  int num_forces = 40;
  ForceModel model = ForceModel::kDensity;
  double penalty = 1e4;
};

struct TrainingForces {
  Eigen::MatrixXd F;            // num_free by N forces (free dofs)
  Eigen::VectorXd weights;      // N weights: 1 / lambda_i here; OptimizeStiffness's combined set
                                // has the group weights, ones after compression
  Eigen::VectorXd eigenvalues;  // N eigenvalues lambda_i, increasing
  double max_kernel_residual = 0;
  int num_dofs = 0;  // dofs the eigenproblem lived on (free dofs touched by S)
};

// assembler: K(s) on the free dofs; S_free: S restricted to the free dofs (columns);
// row_weights: W; dof_volumes: W_v per free dof (the nodal volume of the dof's node).
bool ComputeTrainingForces(const StiffnessAssembler& assembler,
                           const Eigen::SparseMatrix<double>& S_free,
                           const Eigen::VectorXd& row_weights, const Eigen::VectorXd& dof_volumes,
                           const TrainingForceOptions& options, TrainingForces* forces,
                           std::string* error);

}  // namespace symmat

#endif  // SYMMAT_ENERGY_TRAINING_FORCES_H_
