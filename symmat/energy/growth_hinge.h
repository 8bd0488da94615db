// The hinge on loads that get more asymmetric, shared by the static guard loads
// (AsymmetryEnergy::SetGuardLoads) and the mass step's training loads (MassObjective):
//
//   P = (1/L) sum_j max(0, A_j / A_j(1) - 1)^2,   dP/dA_j = 2 max(0, A_j / A_j(1) - 1) / (L A_j(1))
//
// for L loads with asymmetries A_j and their values A_j(1) at the start (all positive). The sum
// of the asymmetries lets a gain on most loads pay for a loss on a few; P charges each loss.
#ifndef SYMMAT_ENERGY_GROWTH_HINGE_H_
#define SYMMAT_ENERGY_GROWTH_HINGE_H_

#include <Eigen/Core>

namespace symmat {

struct GrowthHinge {
  Eigen::VectorXd ratios;      // A_j / A_j(1)
  double value = 0;            // P
  Eigen::VectorXd derivative;  // scale dP/dA_j
};

// scale: the factor the caller wants on dP/dA_j (its weight of P, and any normalization).
GrowthHinge EvaluateGrowthHinge(const Eigen::VectorXd& asymmetry, const Eigen::VectorXd& reference,
                                double scale = 1.0);

}  // namespace symmat

#endif  // SYMMAT_ENERGY_GROWTH_HINGE_H_
