#include "symmat/energy/asymmetry_energy.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>

#include <glog/logging.h>

namespace symmat {
namespace {

// Copies the element's 12 dof columns of Xt (N by num_free, the transpose of a free-dof block)
// into local (N by 12); fixed dofs give zero columns.
void GatherElement(const Eigen::Ref<const Eigen::MatrixXd>& Xt, const std::array<int, 12>& dofs,
                   Eigen::MatrixXd* local) {
  for (int a = 0; a < 12; ++a) {
    if (dofs[a] >= 0) {
      local->col(a) = Xt.col(dofs[a]);
    } else {
      local->col(a).setZero();
    }
  }
}

// *At = A^T, in blocks of 64 rows of A split over the threads: Eigen's whole-matrix transpose
// of a num_free by N matrix strides through memory on one thread (0.75 against 0.28 ms at 12k
// tets, 59 forces).
void Transpose(const Eigen::MatrixXd& A, Eigen::MatrixXd* At) {
  At->resize(A.cols(), A.rows());
  const int rows = static_cast<int>(A.rows());
  constexpr int kBlock = 64;
#pragma omp parallel for schedule(static)
  for (int first = 0; first < rows; first += kBlock) {
    const int size = std::min(kBlock, rows - first);
    At->middleCols(first, size) = A.middleRows(first, size).transpose();
  }
}

}  // namespace

AsymmetryEnergy::AsymmetryEnergy(const TetMesh& mesh, const StiffnessAssembler* assembler,
                                 const Eigen::SparseMatrix<double>& S_free,
                                 const Eigen::VectorXd& row_weights, const Eigen::MatrixXd& forces,
                                 const Eigen::VectorXd& weights)
    : assembler_(assembler),
      S_(S_free),
      St_(S_free.transpose()),
      row_weights_(row_weights),
      F_(forces),
      num_forces_(forces.cols()),
      weights_(weights),
      gather_(mesh, *assembler) {
  const DofMap& dofs = assembler_->dofs();
  element_dofs_.resize(mesh.num_tets());
  for (int e = 0; e < mesh.num_tets(); ++e)
    for (int a = 0; a < 4; ++a)
      for (int c = 0; c < 3; ++c)
        element_dofs_[e][3 * a + c] = dofs.full_to_free[3 * mesh.T(e, a) + c];
}

void AsymmetryEnergy::SetGuardLoads(const Eigen::MatrixXd& guards, double weight) {
  CHECK_EQ(guards.rows(), F_.rows());
  CHECK_GE(weight, 0);
  F_.conservativeResize(Eigen::NoChange, num_forces_ + guards.cols());
  F_.rightCols(guards.cols()) = guards;
  guard_weight_ = weight;
  reference_ = 0;  // Initialize() again
}

void AsymmetryEnergy::SetForces(const Eigen::MatrixXd& forces, const Eigen::VectorXd& weights) {
  CHECK_EQ(forces.rows(), F_.rows());
  CHECK_EQ(forces.cols(), weights.size());
  const Eigen::MatrixXd guards = F_.rightCols(F_.cols() - num_forces_);
  F_.resize(Eigen::NoChange, forces.cols() + guards.cols());
  F_ << forces, guards;
  num_forces_ = forces.cols();
  weights_ = weights;
  reference_ = 0;  // Initialize() again
}

bool AsymmetryEnergy::Initialize(std::string* error) {
  const Eigen::VectorXd ones = Eigen::VectorXd::Ones(num_tets());
  assembler_->Assemble(ones, &K_);
  if (!analyzed_) {
    if (!cholesky_.Analyze(K_, error)) return false;
    analyzed_ = true;
  }
  if (!SolveDisplacements(ones, error)) return false;
  reference_ = UnnormalizedValue();
  guard_reference_ = GuardAsymmetries();
  for (Eigen::Index j = 0; j < guard_reference_.size(); ++j) {
    if (!(guard_reference_[j] > 0)) {
      *error = "guard load " + std::to_string(j + 1) + " of " +
               std::to_string(guard_reference_.size()) +
               " gives no asymmetry at s = 1 (nothing to guard)";
      return false;
    }
  }
  if (!(reference_ > 0) || !std::isfinite(reference_)) {
    std::ostringstream msg;
    msg << "the training forces give no asymmetry at s = 1 (F(1) = " << reference_
        << "): the mesh is already symmetric or the forces miss the sampled region";
    *error = msg.str();
    return false;
  }
  return true;
}

bool AsymmetryEnergy::SolveDisplacements(const Eigen::VectorXd& s, std::string* error) {
  assembler_->Assemble(s, &K_);
  factored_s_.resize(0);
  if (!cholesky_.Factorize(K_, error)) return false;
  factored_s_ = s;
  if (!cholesky_.Solve(F_, &U_, error)) return false;
  Transpose(U_, &Ut_);
  SUt_.noalias() = Ut_ * St_;
  return true;
}

double AsymmetryEnergy::UnnormalizedValue() const {
  return weights_.dot(SUt_.topRows(num_forces_).cwiseAbs2() * row_weights_);
}

double AsymmetryEnergy::last_asymmetry() const { return UnnormalizedValue() / reference_; }

bool AsymmetryEnergy::ResponseGram(const Eigen::VectorXd& s, const Eigen::MatrixXd& forces,
                                   Eigen::MatrixXd* gram, std::string* error) {
  CHECK_EQ(forces.rows(), F_.rows());
  const bool factored = factored_s_.size() == s.size() && factored_s_ == s;
  if (!factored && !SolveDisplacements(s, error)) return false;
  Eigen::MatrixXd U;
  if (!cholesky_.Solve(forces, &U, error)) return false;
  const Eigen::MatrixXd SU = S_ * U;
  *gram = SU.transpose() * row_weights_.asDiagonal() * SU / reference_;
  return true;
}

Eigen::VectorXd AsymmetryEnergy::GuardAsymmetries() const {
  return SUt_.bottomRows(F_.cols() - num_forces_).cwiseAbs2() * row_weights_;
}

bool AsymmetryEnergy::Evaluate(const Eigen::VectorXd& s, double* value, Eigen::VectorXd* gradient,
                               std::string* error) {
  if (!SolveDisplacements(s, error)) return false;
  *value = UnnormalizedValue() / reference_;
  const Eigen::Index num_guards = F_.cols() - num_forces_;
  GrowthHinge hinge;
  if (num_guards > 0) {
    hinge = EvaluateGrowthHinge(GuardAsymmetries(), guard_reference_, reference_ * guard_weight_);
    guard_ratios_ = hinge.ratios;
    guard_penalty_ = hinge.value;
    *value += guard_weight_ * guard_penalty_;
  }
  if (!std::isfinite(*value)) {
    *error = "the asymmetry energy is not finite";
    return false;
  }
  if (gradient == nullptr) return true;
  // Adjoints: K lambda_i = S^T W S u_i, weighted up front by w_i for the forces and, for the
  // guards, by F(1) d(w_g P)/dA_j (growth_hinge.h), so that one gather with the factor
  // -2 / F(1) below gives the whole gradient.
  Eigen::VectorXd c(F_.cols());
  c.head(num_forces_) = weights_;
  if (num_guards > 0) {
    c.tail(num_guards) = hinge.derivative;
  }
  // The adjoint right-hand sides S^T W S u_i c_i, formed transposed (row i) where a row of S
  // reads contiguous columns of SUt.
  Rt_.noalias() = c.asDiagonal() * SUt_ * row_weights_.asDiagonal() * S_;
  Transpose(Rt_, &R_);
  if (!cholesky_.Solve(R_, &L_, error)) return false;
  Transpose(L_, &Lt_);
  // dF/ds_e = -2 / F(1) sum_i lambda_{i,e}^T K_e u_{i,e} (the weights are in lambda).
  gather_.Gather(Ut_, Lt_, gradient);
  *gradient *= -2.0 / reference_;
  return true;
}

bool AsymmetryEnergy::GaussNewtonDiagonal(const Eigen::VectorXd& s, int num_probes, unsigned seed,
                                          Eigen::VectorXd* diagonal, std::string* error) {
  if (!SolveDisplacements(s, error)) return false;
  std::mt19937 rng(seed);
  std::bernoulli_distribution coin(0.5);
  Eigen::MatrixXd V(S_.rows(), num_probes);
  for (int j = 0; j < num_probes; ++j)
    for (int r = 0; r < V.rows(); ++r) V(r, j) = coin(rng) ? 1.0 : -1.0;
  // J_i column e = -sqrt(w_i / F1) W^{1/2} S K^{-1} K_e u_i, so for a probe v,
  // (J_i^T v)_e = -sqrt(w_i / F1) y^T K_e u_i with K y = S^T W^{1/2} v.
  Eigen::MatrixXd Y;
  if (!cholesky_.Solve(St_ * (row_weights_.cwiseSqrt().asDiagonal() * V), &Y, error)) return false;
  const Eigen::VectorXd c = (weights_ / reference_).cwiseSqrt();
  diagonal->resize(element_dofs_.size());
  const auto Ut = Ut_.topRows(num_forces_);  // the forces' rows, not the guards'
  Eigen::MatrixXd Yt;
  Transpose(Y, &Yt);
#pragma omp parallel
  {
    Eigen::MatrixXd Ue(Ut.rows(), 12), Ye(Yt.rows(), 12);
#pragma omp for schedule(static)
    for (int e = 0; e < static_cast<int>(element_dofs_.size()); ++e) {
      GatherElement(Ut, element_dofs_[e], &Ue);
      GatherElement(Yt, element_dofs_[e], &Ye);
      // probes by N: entry (p, i) = y_p^T K_e u_i on the element.
      const Eigen::MatrixXd P = Ye * assembler_->element_stiffness(e) * Ue.transpose();
      (*diagonal)[e] = 2.0 * (P * c.asDiagonal()).squaredNorm() / num_probes;
    }
  }
  return true;
}

bool AsymmetryEnergy::EvaluateResiduals(const Eigen::VectorXd& s, double* residuals,
                                        double* jacobian, std::string* error) {
  if (!SolveDisplacements(s, error)) return false;
  const int rows = static_cast<int>(S_.rows()), N = static_cast<int>(num_forces_);
  const int num_tets = static_cast<int>(element_dofs_.size());
  const Eigen::VectorXd sqrt_w = row_weights_.cwiseSqrt();
  const Eigen::VectorXd c = (weights_ / reference_).cwiseSqrt();
  Eigen::Map<Eigen::MatrixXd>(residuals, rows, N) =
      sqrt_w.asDiagonal() * SUt_.topRows(N).transpose() * c.asDiagonal();
  if (jacobian == nullptr) return true;
  // B = K^{-1} S^T W^{1/2}: one solve per row of S.
  Eigen::MatrixXd B;
  const Eigen::SparseMatrix<double> rhs = St_ * sqrt_w.asDiagonal();
  if (!cholesky_.Solve(Eigen::MatrixXd(rhs), &B, error)) return false;
  // (N rows) by num_tets: entry (i * rows + r, e) = -c_i (B_e^T K_e u_{i,e})_r.
  Eigen::Map<Eigen::MatrixXd> J(jacobian, static_cast<Eigen::Index>(rows) * N, num_tets);
  const auto Ut = Ut_.topRows(N);
  Eigen::MatrixXd Bt;
  Transpose(B, &Bt);
#pragma omp parallel
  {
    Eigen::MatrixXd Ue(Ut.rows(), 12), Be(Bt.rows(), 12);
#pragma omp for schedule(static)
    for (int e = 0; e < num_tets; ++e) {
      GatherElement(Ut, element_dofs_[e], &Ue);
      GatherElement(Bt, element_dofs_[e], &Be);
      // rows x N
      const Eigen::MatrixXd column = Be * assembler_->element_stiffness(e) * Ue.transpose();
      for (int i = 0; i < N; ++i)
        J.col(e).segment(static_cast<Eigen::Index>(i) * rows, rows) = -c[i] * column.col(i);
    }
  }
  return true;
}

}  // namespace symmat
