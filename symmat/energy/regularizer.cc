#include "symmat/energy/regularizer.h"

#include <cmath>

namespace symmat {

Regularizer::Regularizer(const Eigen::VectorXd& tet_volumes)
    : relative_volumes_(tet_volumes / tet_volumes.sum()) {}

double Regularizer::Value(const Eigen::VectorXd& s) const {
  return relative_volumes_.dot((s.array() - 1.0).square().matrix());
}

void Regularizer::AddGradient(const Eigen::VectorXd& s, double weight,
                              Eigen::VectorXd* gradient) const {
  *gradient += (2.0 * weight) * relative_volumes_.cwiseProduct((s.array() - 1.0).matrix());
}

RegularizerResidual::RegularizerResidual(double weight, double relative_volume)
    : scale_(std::sqrt(weight * relative_volume)) {}

bool RegularizerResidual::Evaluate(double const* const* parameters, double* residuals,
                                   double** jacobians) const {
  residuals[0] = scale_ * (parameters[0][0] - 1.0);
  if (jacobians != nullptr && jacobians[0] != nullptr) jacobians[0][0] = scale_;
  return true;
}

}  // namespace symmat
