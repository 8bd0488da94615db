// The scalar objective of the static step as a Ceres first-order function (METHOD.md section 6):
//
//   E(s) = F(s) / F(1) + w_r R(s)
//
// with F the asymmetry energy and R the volume-normalized regularizer. Both terms are unitless,
// so the optimal s does not change when lengths, the modulus or the forces are rescaled.
// Evaluate() returns false (Ceres' "infeasible point") when K(s) cannot be factorized; the
// reason is kept in last_error().
#ifndef SYMMAT_ENERGY_STATIC_OBJECTIVE_H_
#define SYMMAT_ENERGY_STATIC_OBJECTIVE_H_

#include <string>

#include <ceres/first_order_function.h>

#include "symmat/energy/asymmetry_energy.h"
#include "symmat/energy/regularizer.h"

namespace symmat {

class StaticObjective : public ceres::FirstOrderFunction {
 public:
  // energy, regularizer: outlive this object; energy is initialized. weight_reg: w_r.
  StaticObjective(AsymmetryEnergy* energy, const Regularizer* regularizer, double weight_reg);

  bool Evaluate(const double* parameters, double* cost, double* gradient) const override;
  int NumParameters() const override { return energy_->num_tets(); }

  const std::string& last_error() const { return last_error_; }
  // The asymmetry part F(s)/F(1) of the last evaluation.
  double last_asymmetry() const { return last_asymmetry_; }

 private:
  AsymmetryEnergy* energy_;
  const Regularizer* regularizer_;
  double weight_reg_;
  mutable std::string last_error_;
  mutable double last_asymmetry_ = 0;
};

}  // namespace symmat

#endif  // SYMMAT_ENERGY_STATIC_OBJECTIVE_H_
