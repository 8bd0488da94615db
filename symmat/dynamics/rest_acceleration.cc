#include "symmat/dynamics/rest_acceleration.h"

#include <glog/logging.h>

#include "symmat/fem/dof_map.h"

namespace symmat {

RestAccelerationSystem::RestAccelerationSystem(const StaticSetup& setup, const Eigen::VectorXd& s,
                                               double time_step)
    : setup_(setup),
      s_(s),
      time_step_(time_step),
      lumped_mass_(setup.material().density * setup.nodal_volumes()) {
  CHECK_EQ(s.size(), setup.mesh().num_tets());
  CHECK_GT(time_step, 0);
  const DofMap& dofs = setup.dofs();
  dof_node_.resize(dofs.num_free());
  for (int i = 0; i < dofs.num_free(); ++i) dof_node_[i] = dofs.free_to_full[i] / 3;
}

bool RestAccelerationSystem::Initialize(std::string* error) {
  setup_.assembler().Assemble(s_, &h2K_);
  h2K_ *= time_step_ * time_step_;
  A_ = h2K_;
  setup_.assembler().AddDiagonal(FreeDofMass(Eigen::VectorXd::Ones(setup_.mesh().num_nodes())),
                                 &A_);
  return cholesky_.Analyze(A_, error);
}

Eigen::VectorXd RestAccelerationSystem::FreeDofMass(const Eigen::VectorXd& r) const {
  CHECK_EQ(r.size(), lumped_mass_.size());
  Eigen::VectorXd m(dof_node_.size());
  for (size_t i = 0; i < dof_node_.size(); ++i) m[i] = r[dof_node_[i]] * lumped_mass_[dof_node_[i]];
  return m;
}

bool RestAccelerationSystem::Factorize(const Eigen::VectorXd& r, std::string* error) {
  CHECK_GT(cholesky_.num_rows(), 0) << "Initialize() first";
  A_ = h2K_;
  setup_.assembler().AddDiagonal(FreeDofMass(r), &A_);
  if (!cholesky_.Factorize(A_, error)) {
    *error = "M(r) + h^2 K(s): " + *error;
    return false;
  }
  return true;
}

bool RestAccelerationSystem::Solve(const Eigen::MatrixXd& B, Eigen::MatrixXd* X,
                                   std::string* error) const {
  return cholesky_.Solve(B, X, error);
}

bool RestAccelerationSystem::Accelerations(const Eigen::VectorXd& r, const Eigen::MatrixXd& loads,
                                           Eigen::MatrixXd* accelerations, std::string* error) {
  Eigen::MatrixXd a_free;
  if (!Factorize(r, error) || !Solve(RestrictRows(setup_.dofs(), loads), &a_free, error))
    return false;
  *accelerations = ExpandRows(setup_.dofs(), a_free);
  return true;
}

}  // namespace symmat
