// Implicit (backward) Euler time integration of the scaled model (METHOD.md section 7; Baraff
// and Witkin 1998, one Newton step per time step):
//
//   (M(r) + h C + h^2 K) v_{t+h} = M(r) v_t + h (f_ext + f_int(u_t)),   u_{t+h} = u_t + h v_{t+h}
//   C = alpha M(r) + beta K            (Rayleigh damping)
//
// on the free dofs, fixed nodes at rest. kLinear: f_int = -K(s) u and K = K(s), a constant matrix
// factorized once. kCorotational: f_int and K are the co-rotational force and warped stiffness at
// u_t (CorotationalElasticity), refactorized every step with the one symbolic analysis. From rest
// the first step solves (M(r) + h^2 K(s)) a = f_ext with a = v/h (alpha = beta = 0): the rest-state
// acceleration that the mass step trains, which is why that training holds at its own h only.
#ifndef SYMMAT_DYNAMICS_IMPLICIT_EULER_H_
#define SYMMAT_DYNAMICS_IMPLICIT_EULER_H_

#include <memory>
#include <string>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "symmat/dynamics/corotational.h"
#include "symmat/fem/sparse_cholesky.h"
#include "symmat/scene/static_setup.h"

namespace symmat {

enum class ElasticityModel { kLinear, kCorotational };

struct ImplicitEulerOptions {
  double time_step = 0.01;  // h, seconds
  ElasticityModel model = ElasticityModel::kCorotational;
  double alpha = 0;  // mass-proportional damping, 1/s
  double beta = 0;   // stiffness-proportional damping, s
};

class ImplicitEuler {
 public:
  // setup: outlives this object. s: #T stiffness scales; r: #V mass scales (> 0).
  ImplicitEuler(const StaticSetup& setup, const Eigen::VectorXd& s, const Eigen::VectorXd& r,
                const ImplicitEulerOptions& options);

  // Symbolic analysis (and, for kLinear, the one numeric factorization). Starts at rest, t = 0.
  bool Initialize(std::string* error);
  // One step with the external nodal forces f_ext (3 #V, full numbering) held over it. False
  // with a message when the system is not positive definite.
  bool Step(const Eigen::VectorXd& f_ext, std::string* error);
  // Replaces the state (3 #V each; entries at fixed dofs are ignored).
  void SetState(const Eigen::VectorXd& u, const Eigen::VectorXd& v);

  // Full 3 #V fields, zero at fixed nodes.
  Eigen::VectorXd displacement() const;
  Eigen::VectorXd velocity() const;
  double time() const { return time_; }
  // Kinetic plus elastic energy (the model's elastic energy).
  double Energy() const;

 private:
  const StaticSetup& setup_;
  Eigen::VectorXd s_;
  ImplicitEulerOptions options_;
  Eigen::VectorXd dof_mass_;  // r_n m_n per free dof
  std::unique_ptr<CorotationalElasticity> corotational_;
  Eigen::SparseMatrix<double> K_, A_;
  SparseCholesky cholesky_;
  Eigen::VectorXd u_, v_;  // free dofs
  double time_ = 0;
};

}  // namespace symmat

#endif  // SYMMAT_DYNAMICS_IMPLICIT_EULER_H_
