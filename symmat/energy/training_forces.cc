#include "symmat/energy/training_forces.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

#include <Spectra/SymEigsSolver.h>

#include "symmat/fem/sparse_cholesky.h"

namespace symmat {
namespace {

// y = c B^{1/2} A^{-1} B^{1/2} x: the shift-invert operator of A z = lambda B z for diagonal B,
// whose largest eigenvalues are c / (the smallest lambda). The unit-free scale c = tr(A) / tr(B)
// keeps them far above Spectra's absolute convergence floor (eps^(2/3)) in any units.
class ShiftInvertOperator {
 public:
  using Scalar = double;
  ShiftInvertOperator(const SparseCholesky& cholesky, const Eigen::VectorXd& sqrt_b, double c)
      : cholesky_(cholesky), sqrt_b_(sqrt_b), c_(c) {}
  Eigen::Index rows() const { return sqrt_b_.size(); }
  Eigen::Index cols() const { return sqrt_b_.size(); }
  void perform_op(const double* x, double* y) const {
    Eigen::MatrixXd v = sqrt_b_.cwiseProduct(Eigen::Map<const Eigen::VectorXd>(x, rows()));
    std::string ignored;
    cholesky_.SolveInPlace(&v, &ignored);  // cannot fail after a successful Factorize()
    Eigen::Map<Eigen::VectorXd>(y, rows()) = c_ * sqrt_b_.cwiseProduct(v.col(0));
  }

 private:
  const SparseCholesky& cholesky_;
  const Eigen::VectorXd& sqrt_b_;
  const double c_;
};

// The principal submatrix of a lower-triangular matrix on the index set `keep` (increasing).
Eigen::SparseMatrix<double> PrincipalSubmatrix(const Eigen::SparseMatrix<double>& lower,
                                               const std::vector<int>& keep, int n) {
  std::vector<int> index(n, -1);
  for (size_t i = 0; i < keep.size(); ++i) index[keep[i]] = static_cast<int>(i);
  std::vector<Eigen::Triplet<double>> entries;
  for (int c = 0; c < lower.outerSize(); ++c)
    for (Eigen::SparseMatrix<double>::InnerIterator it(lower, c); it; ++it) {
      if (index[it.row()] >= 0 && index[it.col()] >= 0)
        entries.emplace_back(index[it.row()], index[it.col()], it.value());
    }
  Eigen::SparseMatrix<double> sub(keep.size(), keep.size());
  sub.setFromTriplets(entries.begin(), entries.end());
  return sub;
}

}  // namespace

bool ComputeTrainingForces(const StiffnessAssembler& assembler,
                           const Eigen::SparseMatrix<double>& S_free,
                           const Eigen::VectorXd& row_weights, const Eigen::VectorXd& dof_volumes,
                           const TrainingForceOptions& options, TrainingForces* forces,
                           std::string* error) {
  const int n_free = assembler.num_free();
  // Nodal forces (the paper) live on the free dofs that S touches (forces elsewhere are zero,
  // paper section 4). A force density lives on every free dof: restricted to the nodes S happens
  // to touch, it would load unequal shares of the two sides of a graded mesh.
  std::vector<bool> touched(n_free, options.model == ForceModel::kDensity);
  for (int c = 0; c < S_free.outerSize(); ++c)
    for (Eigen::SparseMatrix<double>::InnerIterator it(S_free, c); it; ++it) {
      if (it.value() != 0) touched[it.col()] = true;
    }
  std::vector<int> keep;
  for (int i = 0; i < n_free; ++i) {
    if (touched[i]) keep.push_back(i);
  }
  const int n = static_cast<int>(keep.size());
  const int nev = options.num_forces;
  if (nev < 1) {
    *error = "the number of training forces must be at least 1";
    return false;
  }
  if (nev >= n) {
    std::ostringstream msg;
    msg << "asked for " << nev << " training forces but the symmetric subspace has only " << n
        << " dofs; use fewer forces";
    *error = msg.str();
    return false;
  }
  Eigen::SparseMatrix<double> K;
  assembler.Assemble(Eigen::VectorXd::Ones(assembler.num_tets()), &K);
  Eigen::SparseMatrix<double> selector(n_free, n);
  for (int i = 0; i < n; ++i) selector.insert(keep[i], i) = 1.0;
  const Eigen::SparseMatrix<double> S = S_free * selector;
  const Eigen::SparseMatrix<double> StWS = S.transpose() * row_weights.asDiagonal() * S;
  const Eigen::SparseMatrix<double> K_sub = PrincipalSubmatrix(K, keep, n_free);
  const double trace_k = K_sub.diagonal().sum(), trace_s = StWS.diagonal().sum();
  const double rho = trace_s > 0 ? options.penalty * trace_k / trace_s : 0.0;
  const Eigen::SparseMatrix<double> A =
      (K_sub + rho * Eigen::SparseMatrix<double>(StWS.triangularView<Eigen::Lower>())).pruned();

  SparseCholesky cholesky;
  if (!cholesky.Analyze(A, error) || !cholesky.Factorize(A, error)) {
    *error = "training forces: " + *error;
    return false;
  }
  Eigen::VectorXd b(n);
  for (int i = 0; i < n; ++i) b[i] = dof_volumes[keep[i]];
  const Eigen::VectorXd sqrt_b = b.cwiseSqrt();
  const double c = A.diagonal().sum() / b.sum();
  ShiftInvertOperator op(cholesky, sqrt_b, c);
  const int ncv = std::min(n, std::max(2 * nev + 1, nev + 20));
  Spectra::SymEigsSolver<ShiftInvertOperator> eigs(op, nev, ncv);
  eigs.init();
  eigs.compute(Spectra::SortRule::LargestAlge, 1000, 1e-10);
  if (eigs.info() != Spectra::CompInfo::Successful) {
    *error = "training forces: the Lanczos eigen-solver did not converge";
    return false;
  }
  // Largest 1/lambda first = smallest lambda first.
  const Eigen::VectorXd mu = eigs.eigenvalues();
  const Eigen::MatrixXd Y = eigs.eigenvectors();
  forces->num_dofs = n;
  forces->eigenvalues = c * mu.cwiseInverse();
  forces->weights = mu / c;
  forces->F = Eigen::MatrixXd::Zero(n_free, nev);
  forces->max_kernel_residual = 0;
  const Eigen::VectorXd sqrt_w = row_weights.cwiseSqrt();
  for (int j = 0; j < nev; ++j) {
    const Eigen::VectorXd z = Y.col(j).cwiseQuotient(sqrt_b);  // z^T B z = 1
    forces->max_kernel_residual =
        std::max(forces->max_kernel_residual, (sqrt_w.cwiseProduct(S * z)).norm());
    const Eigen::VectorXd f =
        options.model == ForceModel::kDensity ? Eigen::VectorXd(b.cwiseProduct(z)) : z;
    for (int i = 0; i < n; ++i) forces->F(keep[i], j) = f[i];
  }
  return true;
}
}  // namespace symmat
