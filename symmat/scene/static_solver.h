// Static solves K(s) U = F of one scene for several stiffness scales s on one symbolic analysis:
// the fill-reducing order and symbolic factorization of K's pattern, which does not depend on s,
// are made at the first Solve() and kept, with the factor's storage (the safeguard's steps,
// stiffness_safeguard.h). StaticSetup::Solve is one solve of a fresh StaticSolver.
#ifndef SYMMAT_SCENE_STATIC_SOLVER_H_
#define SYMMAT_SCENE_STATIC_SOLVER_H_

#include <string>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "symmat/fem/sparse_cholesky.h"
#include "symmat/scene/static_setup.h"

namespace symmat {

class StaticSolver {
 public:
  // setup must outlive the solver.
  explicit StaticSolver(const StaticSetup& setup) : setup_(setup) {}

  // Static displacements for the loads (3 #V by L nodal forces) with stiffness scales s (#T):
  // K(s) u = f on the free dofs, u = 0 on the fixed nodes. Returns 3 #V by L. False with *error
  // when CHOLMOD fails (K(s) not positive definite, out of memory). Not thread-safe.
  bool Solve(const Eigen::VectorXd& s, const Eigen::MatrixXd& loads, Eigen::MatrixXd* displacements,
             std::string* error);

  const StaticSetup& setup() const { return setup_; }

 private:
  const StaticSetup& setup_;
  Eigen::SparseMatrix<double> K_;
  SparseCholesky cholesky_;
  bool analyzed_ = false;
};

}  // namespace symmat

#endif  // SYMMAT_SCENE_STATIC_SOLVER_H_
