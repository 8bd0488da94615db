// The asymmetry energy in residual form for Ceres' trust-region solvers (small scenes):
//
//   r = [sqrt(w_1 / F(1)) W^{1/2} S u_1(s); ...; sqrt(w_N / F(1)) W^{1/2} S u_N(s)],
//   |r|^2 = F(s)/F(1)
//
// One parameter block of size 1 per element (s_e), so bounds are set per element and the
// regularizer is one RegularizerResidual per element. The Jacobian is dense, N rows(S) by #T,
// and costs rows(S) solves per evaluation: Create() refuses problems whose Jacobian would exceed
// max_jacobian_entries.
#ifndef SYMMAT_ENERGY_ASYMMETRY_RESIDUAL_H_
#define SYMMAT_ENERGY_ASYMMETRY_RESIDUAL_H_

#include <memory>
#include <string>
#include <vector>

#include <ceres/cost_function.h>

#include "symmat/energy/asymmetry_energy.h"

namespace symmat {

class AsymmetryResidual : public ceres::CostFunction {
 public:
  // energy: initialized and outliving the residual.
  static std::unique_ptr<AsymmetryResidual> Create(AsymmetryEnergy* energy,
                                                   int64_t max_jacobian_entries,
                                                   std::string* error);

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;

 private:
  explicit AsymmetryResidual(AsymmetryEnergy* energy);
  AsymmetryEnergy* energy_;
  mutable std::vector<double> jacobian_;  // dense column-major scratch
};

}  // namespace symmat

#endif  // SYMMAT_ENERGY_ASYMMETRY_RESIDUAL_H_
