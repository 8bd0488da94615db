#include "symmat/scene/static_solver.h"

#include "symmat/fem/dof_map.h"

namespace symmat {

bool StaticSolver::Solve(const Eigen::VectorXd& s, const Eigen::MatrixXd& loads,
                         Eigen::MatrixXd* displacements, std::string* error) {
  setup_.assembler().Assemble(s, &K_);
  if (!analyzed_) {
    if (!cholesky_.Analyze(K_, error)) return false;
    analyzed_ = true;
  }
  Eigen::MatrixXd u_free;
  if (!cholesky_.Factorize(K_, error) ||
      !cholesky_.Solve(RestrictRows(setup_.dofs(), loads), &u_free, error)) {
    return false;
  }
  *displacements = ExpandRows(setup_.dofs(), u_free);
  return true;
}

}  // namespace symmat
