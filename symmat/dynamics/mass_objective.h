// The kinematic objective of the mass step (METHOD.md section 7) and its adjoint gradient, over
// the mass parameters q of MassParameterization (free-node mass kept exactly):
//
//   J(q) = F(r)/F(1) + w_f G(r) + w_r R(r) + w_h P(r),    r = r(q),   (M(r) + h^2 K(s)) a_i = f_i
//   F(r) = sum_i w_i |W^{1/2} S a_i|^2,        w_i = 1 / |a_i(1)|^2_V  (each load counts by its
//                                              relative asymmetry, like l2_rel)
//   G(r) = (1/L) sum_i |a_i(r) - a_i(1)|^2_V / |a_i(1)|^2_V      (fidelity)
//   R(r) = sum_n m_n (r_n - 1)^2 / m_free
//   P(r) = (1/L) sum_i max(0, A_i(r) / A_i(1) - 1)^2,  A_i = |W^{1/2} S a_i|^2   (no training load
//                                              worse: F is a sum, and a gain on most loads
//                                              can pay for a loss on a few; growth_hinge.h)
//
// |z|^2_V = z^T W_v z with the nodal volumes. F alone is lowered by changing the size of a or by
// moving mass onto the sampled nodes (METHOD.md section 7); G pins the training accelerations to
// what the unscaled mass gives. Their asymmetric part is a few percent of a, so G mostly holds the
// symmetric part (the size of a and, through it, the low eigenfrequencies) and leaves the
// asymmetric part to F. Gradient, with one adjoint block solve for all loads:
//
//   A(r) lambda_i = c_i S^T W S a_i + (w_f / L) W_v (a_i - a_i(1)) / |a_i(1)|^2_V,
//   c_i = w_i / F(1) + (2 w_h / L) max(0, A_i(r) / A_i(1) - 1) / A_i(1)
//   dJ/dr_n = -2 m_n sum_i lambda_{i,n} . a_{i,n} + 2 w_r m_n (r_n - 1) / m_free
//
// then dJ/dq by the chain rule of the normalization. One evaluation costs one numeric
// factorization and two block solves with L right-hand sides.
#ifndef SYMMAT_DYNAMICS_MASS_OBJECTIVE_H_
#define SYMMAT_DYNAMICS_MASS_OBJECTIVE_H_

#include <string>

#include <ceres/first_order_function.h>
#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "symmat/dynamics/mass_parameterization.h"
#include "symmat/dynamics/rest_acceleration.h"

namespace symmat {

struct MassObjectiveTerms {
  double asymmetry = 0;    // F(r)/F(1)
  double fidelity = 0;     // G(r)
  double regularizer = 0;  // R(r)
  double hinge = 0;        // P(r)
};

class MassObjective : public ceres::FirstOrderFunction {
 public:
  // system (initialized) and parameterization outlive this object. S_free: S on the free dofs;
  // row_weights: W. loads: num_free by L training loads. dof_volumes: W_v on the free dofs.
  MassObjective(RestAccelerationSystem* system, const MassParameterization* parameterization,
                const Eigen::SparseMatrix<double>& S_free, const Eigen::VectorXd& row_weights,
                const Eigen::MatrixXd& loads, const Eigen::VectorXd& dof_volumes,
                double weight_fidelity, double weight_reg, double weight_hinge = 0);

  // Solves at r = 1 for a_i(1), w_i and F(1). Must succeed before Evaluate().
  bool Initialize(std::string* error);

  // J(q) and (if not null) dJ/dq. False with *error on a failed factorization or a non-finite
  // value.
  bool EvaluateObjective(const Eigen::VectorXd& q, double* value, Eigen::VectorXd* gradient,
                         MassObjectiveTerms* terms, std::string* error) const;

  // ceres::FirstOrderFunction: for MinimizeWithBounds. The message of a failure is last_error().
  bool Evaluate(const double* parameters, double* cost, double* gradient) const override;
  int NumParameters() const override { return parameterization_->num_parameters(); }
  const std::string& last_error() const { return last_error_; }
  const MassObjectiveTerms& last_terms() const { return last_terms_; }

 private:
  RestAccelerationSystem* system_;
  const MassParameterization* parameterization_;
  Eigen::SparseMatrix<double> S_, St_;
  Eigen::VectorXd row_weights_, dof_volumes_;
  Eigen::MatrixXd F_;
  double weight_fidelity_, weight_reg_, weight_hinge_;
  Eigen::MatrixXd A0_;            // a_i(1), num_free by L
  Eigen::VectorXd load_weights_;  // w_i
  Eigen::VectorXd norms0_;        // |a_i(1)|^2_V
  Eigen::VectorXd asymmetry0_;    // A_i(1)

  double reference_ = 0;  // F(1)
  mutable std::string last_error_;
  mutable MassObjectiveTerms last_terms_;
};

}  // namespace symmat

#endif  // SYMMAT_DYNAMICS_MASS_OBJECTIVE_H_
