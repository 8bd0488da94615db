#include "symmat/dynamics/mass_objective.h"

#include <cmath>

#include <glog/logging.h>

#include "symmat/energy/growth_hinge.h"

namespace symmat {

MassObjective::MassObjective(RestAccelerationSystem* system,
                             const MassParameterization* parameterization,
                             const Eigen::SparseMatrix<double>& S_free,
                             const Eigen::VectorXd& row_weights, const Eigen::MatrixXd& loads,
                             const Eigen::VectorXd& dof_volumes, double weight_fidelity,
                             double weight_reg, double weight_hinge)
    : system_(system),
      parameterization_(parameterization),
      S_(S_free),
      St_(S_free.transpose()),
      row_weights_(row_weights),
      dof_volumes_(dof_volumes),
      F_(loads),
      weight_fidelity_(weight_fidelity),
      weight_reg_(weight_reg),
      weight_hinge_(weight_hinge) {
  CHECK(system != nullptr && parameterization != nullptr);
  CHECK_EQ(S_.cols(), F_.rows());
  CHECK_EQ(dof_volumes_.size(), F_.rows());
  CHECK_EQ(row_weights_.size(), S_.rows());
  CHECK_GE(weight_fidelity, 0);
  CHECK_GE(weight_reg, 0);
  CHECK_GE(weight_hinge, 0);
  CHECK_GT(F_.cols(), 0);
}

bool MassObjective::Initialize(std::string* error) {
  const Eigen::VectorXd ones = Eigen::VectorXd::Ones(system_->lumped_mass().size());
  if (!system_->Factorize(ones, error) || !system_->Solve(F_, &A0_, error)) return false;
  norms0_ = (dof_volumes_.asDiagonal() * A0_.cwiseAbs2()).colwise().sum().transpose();
  if (!(norms0_.array() > 0).all()) {
    *error = "a training load gives no acceleration on the free dofs";
    return false;
  }
  load_weights_ = norms0_.cwiseInverse();
  const Eigen::MatrixXd SA = S_ * A0_;
  asymmetry0_ = (row_weights_.asDiagonal() * SA.cwiseAbs2()).colwise().sum().transpose();
  reference_ = asymmetry0_.dot(load_weights_);
  if (weight_hinge_ > 0 && !(asymmetry0_.array() > 0).all()) {
    *error = "a training load gives no acceleration asymmetry at r = 1 (needed by the hinge term)";
    return false;
  }
  if (!(reference_ > 0) || !std::isfinite(reference_)) {
    *error = "the training loads give no acceleration asymmetry at r = 1";
    return false;
  }
  return true;
}

bool MassObjective::EvaluateObjective(const Eigen::VectorXd& q, double* value,
                                      Eigen::VectorXd* gradient, MassObjectiveTerms* terms,
                                      std::string* error) const {
  CHECK_GT(reference_, 0) << "Initialize() first";
  const Eigen::VectorXd r = parameterization_->MassScale(q);
  Eigen::MatrixXd A;
  if (!system_->Factorize(r, error) || !system_->Solve(F_, &A, error)) return false;
  const double L = static_cast<double>(F_.cols());
  const Eigen::MatrixXd SA = S_ * A;
  const Eigen::MatrixXd D = A - A0_;
  MassObjectiveTerms t;
  const Eigen::VectorXd asymmetry =
      (row_weights_.asDiagonal() * SA.cwiseAbs2()).colwise().sum().transpose();
  t.asymmetry = asymmetry.dot(load_weights_) / reference_;
  GrowthHinge hinge;
  if (weight_hinge_ > 0) hinge = EvaluateGrowthHinge(asymmetry, asymmetry0_, weight_hinge_);
  t.hinge = hinge.value;
  t.fidelity = (dof_volumes_.asDiagonal() * D.cwiseAbs2()).colwise().sum().dot(load_weights_) / L;
  const Eigen::VectorXd& m = system_->lumped_mass();
  const double m_free = parameterization_->reference_free_mass();
  for (int n : parameterization_->free_nodes())
    t.regularizer += m[n] * (r[n] - 1) * (r[n] - 1) / m_free;
  *value = t.asymmetry + weight_fidelity_ * t.fidelity + weight_reg_ * t.regularizer +
           weight_hinge_ * t.hinge;
  if (terms != nullptr) *terms = t;
  if (!std::isfinite(*value)) {
    *error = "the mass objective is not finite";
    return false;
  }
  if (gradient == nullptr) return true;
  Eigen::VectorXd c = load_weights_ / reference_;
  if (weight_hinge_ > 0) c += hinge.derivative;
  const Eigen::MatrixXd rhs =
      St_ * (row_weights_.asDiagonal() * SA * c.asDiagonal()) +
      dof_volumes_.asDiagonal() * D * (load_weights_ * (weight_fidelity_ / L)).asDiagonal();
  Eigen::MatrixXd Lambda;
  if (!system_->Solve(rhs, &Lambda, error)) return false;
  // dA/dr_n = m_n on the dofs of node n: dJ/dr_n = -2 m_n sum_i lambda_{i,n} . a_{i,n}.
  Eigen::VectorXd dJ_dr = Eigen::VectorXd::Zero(r.size());
  const Eigen::VectorXd per_dof = Lambda.cwiseProduct(A).rowwise().sum();
  const std::vector<int>& dof_node = system_->dof_node();
  for (size_t i = 0; i < dof_node.size(); ++i)
    dJ_dr[dof_node[i]] -= 2 * m[dof_node[i]] * per_dof[i];
  for (int n : parameterization_->free_nodes())
    dJ_dr[n] += 2 * weight_reg_ * m[n] * (r[n] - 1) / m_free;
  *gradient = parameterization_->ChainGradient(q, dJ_dr);
  return true;
}

bool MassObjective::Evaluate(const double* parameters, double* cost, double* gradient) const {
  const Eigen::Map<const Eigen::VectorXd> q(parameters, NumParameters());
  Eigen::VectorXd g;
  if (!EvaluateObjective(q, cost, gradient != nullptr ? &g : nullptr, &last_terms_, &last_error_))
    return false;
  if (gradient != nullptr) Eigen::Map<Eigen::VectorXd>(gradient, NumParameters()) = g;
  return true;
}

}  // namespace symmat
