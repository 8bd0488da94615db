// The rest-state acceleration system of METHOD.md section 7:
//
//   (M(r) + h^2 K(s)) a = f   on the free dofs,   M(r) = diag(r_n m_n) (x) I_3,
//
// which is also the first step of implicit Euler from rest (Baraff-Witkin), so its answer is the
// acceleration a simulator sees when a load starts to act. K(s) is assembled once (s is fixed
// from the static step); A(r) shares the stiffness pattern, so one symbolic analysis serves
// every r: Factorize() only adds the mass diagonal and refactorizes numerically.
#ifndef SYMMAT_DYNAMICS_REST_ACCELERATION_H_
#define SYMMAT_DYNAMICS_REST_ACCELERATION_H_

#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "symmat/fem/sparse_cholesky.h"
#include "symmat/scene/static_setup.h"

namespace symmat {

class RestAccelerationSystem {
 public:
  // setup: outlives this object. s: #T stiffness scales. time_step: h > 0 (seconds).
  RestAccelerationSystem(const StaticSetup& setup, const Eigen::VectorXd& s, double time_step);

  // Assembles h^2 K(s) and analyzes the pattern; must succeed before Factorize().
  bool Initialize(std::string* error);
  // Factorizes A(r) for #V mass scales r (> 0). False with a message if not positive definite.
  bool Factorize(const Eigen::VectorXd& r, std::string* error);
  // X = A(r)^{-1} B for num_free by k right-hand sides (after a successful Factorize()).
  bool Solve(const Eigen::MatrixXd& B, Eigen::MatrixXd* X, std::string* error) const;
  // Accelerations (3 #V by L, zero at fixed nodes) for full nodal loads (3 #V by L) at r.
  bool Accelerations(const Eigen::VectorXd& r, const Eigen::MatrixXd& loads,
                     Eigen::MatrixXd* accelerations, std::string* error);

  // The mass r_n m_n of each free dof's node (num_free entries).
  Eigen::VectorXd FreeDofMass(const Eigen::VectorXd& r) const;
  // The node of each free dof.
  const std::vector<int>& dof_node() const { return dof_node_; }
  const Eigen::VectorXd& lumped_mass() const { return lumped_mass_; }
  const StaticSetup& setup() const { return setup_; }
  double time_step() const { return time_step_; }

 private:
  const StaticSetup& setup_;
  Eigen::VectorXd s_;
  double time_step_;
  Eigen::VectorXd lumped_mass_;  // #V, density x nodal volume
  std::vector<int> dof_node_;
  Eigen::SparseMatrix<double> h2K_, A_;
  SparseCholesky cholesky_;
};

}  // namespace symmat

#endif  // SYMMAT_DYNAMICS_REST_ACCELERATION_H_
