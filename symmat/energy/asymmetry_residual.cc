#include "symmat/energy/asymmetry_residual.h"

#include <algorithm>
#include <sstream>

#include <glog/logging.h>

namespace symmat {

std::unique_ptr<AsymmetryResidual> AsymmetryResidual::Create(AsymmetryEnergy* energy,
                                                             int64_t max_jacobian_entries,
                                                             std::string* error) {
  const int64_t entries = static_cast<int64_t>(energy->num_residuals()) * energy->num_tets();
  if (entries > max_jacobian_entries) {
    std::ostringstream msg;
    msg << "the residual form needs a dense Jacobian of " << energy->num_residuals() << " x "
        << energy->num_tets() << " = " << entries << " entries (limit " << max_jacobian_entries
        << "); use --solver=lbfgsb for a scene of this size";
    *error = msg.str();
    return nullptr;
  }
  return std::unique_ptr<AsymmetryResidual>(new AsymmetryResidual(energy));
}

AsymmetryResidual::AsymmetryResidual(AsymmetryEnergy* energy) : energy_(energy) {
  set_num_residuals(energy->num_residuals());
  for (int e = 0; e < energy->num_tets(); ++e) mutable_parameter_block_sizes()->push_back(1);
}

bool AsymmetryResidual::Evaluate(double const* const* parameters, double* residuals,
                                 double** jacobians) const {
  const int num_tets = energy_->num_tets();
  Eigen::VectorXd s(num_tets);
  for (int e = 0; e < num_tets; ++e) s[e] = parameters[e][0];
  std::string error;
  double* jacobian = nullptr;
  if (jacobians != nullptr) {
    jacobian_.resize(static_cast<size_t>(num_residuals()) * num_tets);
    jacobian = jacobian_.data();
  }
  if (!energy_->EvaluateResiduals(s, residuals, jacobian, &error)) {
    LOG(WARNING) << "asymmetry residual: " << error;
    return false;
  }
  if (jacobians == nullptr) return true;
  const int rows = num_residuals();
  for (int e = 0; e < num_tets; ++e) {
    if (jacobians[e] == nullptr) continue;
    std::copy_n(jacobian_.data() + static_cast<size_t>(e) * rows, rows, jacobians[e]);
  }
  return true;
}

}  // namespace symmat
