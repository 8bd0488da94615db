// The static asymmetry energy and its adjoint gradient (METHOD.md section 6, paper eq. 26 and
// Appendix A):
//
//   F(s) = sum_i w_i |W^{1/2} S u_i(s)|^2,   K(s) u_i = f_i,   K(s) = sum_e s_e K_e
//   dF/ds_e = -2 sum_i w_i lambda_{i,e}^T K_e u_{i,e},   K(s) lambda_i = S^T W S u_i
//
// Evaluate() returns F(s) / F(1), so the value is 1 at the start and does not depend on the
// units of length, modulus or force. One evaluation is one numeric factorization (the symbolic
// analysis is done once, in Initialize()), one block solve for all forces, one for all
// adjoints, and a parallel gather (adjoint_gather.h).
#ifndef SYMMAT_ENERGY_ASYMMETRY_ENERGY_H_
#define SYMMAT_ENERGY_ASYMMETRY_ENERGY_H_

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "symmat/energy/adjoint_gather.h"
#include "symmat/energy/growth_hinge.h"
#include "symmat/fem/sparse_cholesky.h"
#include "symmat/fem/stiffness_assembler.h"

namespace symmat {

class AsymmetryEnergy {
 public:
  // mesh: the tets the assembler was built on; assembler: outlives this object. S_free: S on
  // the free dofs; row_weights: W. forces: num_free by N; weights: N force weights w_i.
  AsymmetryEnergy(const TetMesh& mesh, const StiffnessAssembler* assembler,
                  const Eigen::SparseMatrix<double>& S_free, const Eigen::VectorXd& row_weights,
                  const Eigen::MatrixXd& forces, const Eigen::VectorXd& weights);

  // Optional, before Initialize() (or after it, then Initialize() again): guard loads
  // (num_free by L, replacing any earlier ones), none of which may get more
  // asymmetric than at s = 1. Evaluate() then adds the hinge penalty
  //
  //   w_g P(s),   P(s) = (1/L) sum_j max(0, A_j(s) / A_j(1) - 1)^2,   A_j = |W^{1/2} S u_j|^2,
  //
  // because F is a sum and lets a gain on most loads pay for a loss on a few: the loads that
  // carry little of F(1) (the stretch of an arm against its bending) are the ones that lose.
  // The guards share the factorization and the block solves with the forces. The residual form
  // (EvaluateResiduals) leaves them out.
  void SetGuardLoads(const Eigen::MatrixXd& guards, double weight);

  // Replaces the training forces (num_free by N') and their weights, keeping any guard loads;
  // Initialize() again before Evaluate() (the symbolic analysis of K is kept).
  void SetForces(const Eigen::MatrixXd& forces, const Eigen::VectorXd& weights);

  // Must succeed once before Evaluate(): symbolic analysis (the first time only) and F(1).
  bool Initialize(std::string* error);

  // value = F(s) / F(1) (+ w_g P(s) with guard loads); gradient (if not null) = its derivative,
  // #T entries. False with a message when K(s) is not positive definite or a value is not finite.
  bool Evaluate(const Eigen::VectorXd& s, double* value, Eigen::VectorXd* gradient,
                std::string* error);

  // P(s) of the last Evaluate() (0 without guard loads) and the guards' A_j(s) / A_j(1).
  double last_guard_penalty() const { return guard_penalty_; }
  const Eigen::VectorXd& last_guard_ratios() const { return guard_ratios_; }

  // F(s) / F(1) of the forces alone (no guards) at the s of the last Evaluate().
  double last_asymmetry() const;

  // The asymmetry Gram matrix of further forces X (num_free by M) at s,
  // G = Y^T Y / F(1) with Y = W^{1/2} S K(s)^{-1} X: trace(G) is their asymmetry energy in units of
  // this energy's F(1). One block solve with M columns; at the s of the last Evaluate() it reuses
  // that factorization.
  bool ResponseGram(const Eigen::VectorXd& s, const Eigen::MatrixXd& forces, Eigen::MatrixXd* gram,
                    std::string* error);

  // The diagonal of the Gauss-Newton Hessian of F(s)/F(1) at s (Appendix B), estimated with
  // num_probes Rademacher probes: diag(2 J^T J) with E[(J^T v)^2] = diag(J^T J). One block solve
  // with num_probes right-hand sides.
  bool GaussNewtonDiagonal(const Eigen::VectorXd& s, int num_probes, unsigned seed,
                           Eigen::VectorXd* diagonal, std::string* error);

  // Residuals r_i = sqrt(w_i / F(1)) W^{1/2} S u_i(s), stacked (N rows(S)), and, if jacobian is
  // not null, their dense Jacobian (N rows(S) by #T, column-major: one element's column is
  // contiguous, as a Ceres parameter block of size 1 wants it). The Jacobian
  // costs rows(S) extra solves: for small scenes only.
  bool EvaluateResiduals(const Eigen::VectorXd& s, double* residuals, double* jacobian,
                         std::string* error);

  double reference_value() const { return reference_; }  // F(1)
  int num_tets() const { return assembler_->num_tets(); }
  int num_residuals() const { return static_cast<int>(S_.rows() * num_forces_); }
  int64_t factor_nnz() const { return cholesky_.factor_nnz(); }

 private:
  bool SolveDisplacements(const Eigen::VectorXd& s, std::string* error);
  double UnnormalizedValue() const;
  Eigen::VectorXd GuardAsymmetries() const;  // A_j(s) of the guard loads

  const StiffnessAssembler* assembler_;
  Eigen::SparseMatrix<double> S_;
  Eigen::SparseMatrix<double> St_;  // S^T: (S U)^T = U^T S^T reads contiguous columns of U^T
  Eigen::VectorXd row_weights_;
  Eigen::MatrixXd F_;  // the N forces, then the guard loads
  Eigen::Index num_forces_;
  Eigen::VectorXd weights_;
  double guard_weight_ = 0;
  Eigen::VectorXd guard_reference_, guard_ratios_;  // A_j(1), A_j(s) / A_j(1)
  double guard_penalty_ = 0;
  std::vector<std::array<int, 12>> element_dofs_;  // free index of each element dof, -1 if fixed
  AdjointGather gather_;
  Eigen::SparseMatrix<double> K_;
  SparseCholesky cholesky_;
  bool analyzed_ = false;       // cholesky_ holds the symbolic analysis of K's pattern
  Eigen::VectorXd factored_s_;  // the s of K_ and of cholesky_'s factor
  Eigen::MatrixXd U_;           // num_free by (forces + guards): K(s)^{-1} F
  Eigen::MatrixXd Ut_, SUt_;    // U_^T and (S U_)^T: row i holds force i's dofs / S rows
  // The adjoint right-hand sides (transposed, then not), the adjoints and their transpose, kept
  // between evaluations like U_: a fresh num_free by N matrix each time faults its pages in
  // again (14 MB at 100k tets: 0.51 against 0.39 s per evaluation there; BUILD_NOTES.md).
  Eigen::MatrixXd Rt_, R_, L_, Lt_;
  double reference_ = 0;
};

}  // namespace symmat

#endif  // SYMMAT_ENERGY_ASYMMETRY_ENERGY_H_
