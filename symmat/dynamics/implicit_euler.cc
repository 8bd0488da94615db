#include "symmat/dynamics/implicit_euler.h"

#include <glog/logging.h>

#include "symmat/fem/dof_map.h"

namespace symmat {

ImplicitEuler::ImplicitEuler(const StaticSetup& setup, const Eigen::VectorXd& s,
                             const Eigen::VectorXd& r, const ImplicitEulerOptions& options)
    : setup_(setup), s_(s), options_(options) {
  CHECK_EQ(s.size(), setup.mesh().num_tets());
  CHECK_EQ(r.size(), setup.mesh().num_nodes());
  CHECK_GT(options.time_step, 0);
  CHECK_GE(options.alpha, 0);
  CHECK_GE(options.beta, 0);
  const DofMap& dofs = setup.dofs();
  dof_mass_.resize(dofs.num_free());
  for (int i = 0; i < dofs.num_free(); ++i) {
    const int n = dofs.free_to_full[i] / 3;
    dof_mass_[i] = r[n] * setup.material().density * setup.nodal_volumes()[n];
  }
  u_ = v_ = Eigen::VectorXd::Zero(dofs.num_free());
  if (options.model == ElasticityModel::kCorotational) {
    corotational_ = std::make_unique<CorotationalElasticity>(setup.mesh(), setup.assembler(), s);
  }
}

bool ImplicitEuler::Initialize(std::string* error) {
  const double h = options_.time_step;
  setup_.assembler().Assemble(s_, &K_);
  A_ = K_ * (h * options_.beta + h * h);
  setup_.assembler().AddDiagonal((1 + h * options_.alpha) * dof_mass_, &A_);
  if (!cholesky_.Analyze(A_, error)) return false;
  time_ = 0;
  u_.setZero();
  v_.setZero();
  if (options_.model == ElasticityModel::kLinear && !cholesky_.Factorize(A_, error)) {
    *error = "implicit Euler: " + *error;
    return false;
  }
  return true;
}

bool ImplicitEuler::Step(const Eigen::VectorXd& f_ext, std::string* error) {
  CHECK_EQ(f_ext.size(), setup_.dofs().num_full());
  CHECK_GT(cholesky_.num_rows(), 0) << "Initialize() first";
  const double h = options_.time_step;
  Eigen::VectorXd rhs = Restrict(setup_.dofs(), f_ext);
  if (options_.model == ElasticityModel::kLinear) {
    rhs -= K_.selfadjointView<Eigen::Lower>() * u_;
  } else {
    Eigen::VectorXd forces;
    corotational_->Evaluate(displacement(), &forces, &K_);
    rhs += Restrict(setup_.dofs(), forces);
    A_ = K_ * (h * options_.beta + h * h);
    setup_.assembler().AddDiagonal((1 + h * options_.alpha) * dof_mass_, &A_);
    if (!cholesky_.Factorize(A_, error)) {
      *error = "implicit Euler at t = " + std::to_string(time_) + ": " + *error;
      return false;
    }
  }
  rhs = dof_mass_.cwiseProduct(v_) + h * rhs;
  Eigen::MatrixXd v;
  if (!cholesky_.Solve(rhs, &v, error)) return false;
  v_ = v.col(0);
  u_ += h * v_;
  time_ += h;
  return true;
}

void ImplicitEuler::SetState(const Eigen::VectorXd& u, const Eigen::VectorXd& v) {
  u_ = Restrict(setup_.dofs(), u);
  v_ = Restrict(setup_.dofs(), v);
}

Eigen::VectorXd ImplicitEuler::displacement() const { return Expand(setup_.dofs(), u_); }
Eigen::VectorXd ImplicitEuler::velocity() const { return Expand(setup_.dofs(), v_); }

double ImplicitEuler::Energy() const {
  const double kinetic = 0.5 * v_.dot(dof_mass_.cwiseProduct(v_));
  if (corotational_) return kinetic + corotational_->Energy(displacement());
  return kinetic +
         0.5 * u_.dot(K_.selfadjointView<Eigen::Lower>() * u_);  // K_ = K(s), never changed
}

}  // namespace symmat
