#include "symmat/energy/static_objective.h"

namespace symmat {

StaticObjective::StaticObjective(AsymmetryEnergy* energy, const Regularizer* regularizer,
                                 double weight_reg)
    : energy_(energy), regularizer_(regularizer), weight_reg_(weight_reg) {}

bool StaticObjective::Evaluate(const double* parameters, double* cost, double* gradient) const {
  const Eigen::Map<const Eigen::VectorXd> s(parameters, NumParameters());
  Eigen::VectorXd g;
  if (!energy_->Evaluate(s, &last_asymmetry_, gradient != nullptr ? &g : nullptr, &last_error_)) {
    return false;
  }
  *cost = last_asymmetry_ + weight_reg_ * regularizer_->Value(s);
  if (gradient != nullptr) {
    regularizer_->AddGradient(s, weight_reg_, &g);
    Eigen::Map<Eigen::VectorXd>(gradient, NumParameters()) = g;
  }
  return true;
}

}  // namespace symmat
