#include "symmat/dynamics/eigenfrequencies.h"

#include <algorithm>
#include <cmath>

#include <Spectra/SymEigsSolver.h>
#include <glog/logging.h>

#include "symmat/fem/sparse_cholesky.h"

namespace symmat {
namespace {

// y = M^{1/2} K^{-1} M^{1/2} x.
class InverseStiffnessOperator {
 public:
  using Scalar = double;
  InverseStiffnessOperator(const SparseCholesky& cholesky, const Eigen::VectorXd& sqrt_m)
      : cholesky_(cholesky), sqrt_m_(sqrt_m) {}
  Eigen::Index rows() const { return sqrt_m_.size(); }
  Eigen::Index cols() const { return sqrt_m_.size(); }
  void perform_op(const double* x, double* y) const {
    Eigen::MatrixXd v = sqrt_m_.cwiseProduct(Eigen::Map<const Eigen::VectorXd>(x, rows()));
    std::string ignored;
    cholesky_.SolveInPlace(&v, &ignored);  // cannot fail after a successful Factorize()
    Eigen::Map<Eigen::VectorXd>(y, rows()) = sqrt_m_.cwiseProduct(v.col(0));
  }

 private:
  const SparseCholesky& cholesky_;
  const Eigen::VectorXd& sqrt_m_;
};

}  // namespace

bool LowestEigenfrequencies(const StiffnessAssembler& assembler, const Eigen::VectorXd& s,
                            const Eigen::VectorXd& dof_mass, int count, Eigen::VectorXd* omega,
                            std::string* error) {
  CHECK_EQ(dof_mass.size(), assembler.num_free());
  CHECK_GE(count, 1);
  CHECK_LT(count, assembler.num_free());
  Eigen::SparseMatrix<double> K;
  assembler.Assemble(s, &K);
  SparseCholesky cholesky;
  if (!cholesky.Analyze(K, error) || !cholesky.Factorize(K, error)) {
    *error = "eigenfrequencies: " + *error;
    return false;
  }
  const Eigen::VectorXd sqrt_m = dof_mass.cwiseSqrt();
  InverseStiffnessOperator op(cholesky, sqrt_m);
  const int ncv = std::min(assembler.num_free(), std::max(2 * count + 1, count + 20));
  Spectra::SymEigsSolver<InverseStiffnessOperator> eigs(op, count, ncv);
  eigs.init();
  eigs.compute(Spectra::SortRule::LargestAlge, 1000, 1e-12);
  if (eigs.info() != Spectra::CompInfo::Successful) {
    *error = "eigenfrequencies: the Lanczos eigen-solver did not converge";
    return false;
  }
  const Eigen::VectorXd mu = eigs.eigenvalues();  // 1 / omega^2, largest first
  *omega = mu.cwiseInverse().cwiseSqrt();
  return true;
}

}  // namespace symmat
