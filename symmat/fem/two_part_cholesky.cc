#include "symmat/internal/two_part_cholesky.h"

#include <algorithm>
#include <cmath>

#include <glog/logging.h>
#include <omp.h>

#include "symmat/fem/blas_threads.h"
#include "symmat/fem/supernode_tree_split.h"
#include "symmat/internal/cholmod_support.h"

namespace symmat {
namespace {

using internal::ScopedMessageSink;
using internal::ScopedSerialOpenMp;

// work(0) and work(1): on a team of two threads when the caller is not in a parallel region and
// may use two, and each BLAS call runs on one thread (a multithreaded OpenBLAS called from two
// threads at once makes one wait, spinning, for the other's thread pool), else one after the
// other. (A plain thread for the second part was measured too:
// it made CHOLMOD's regions outermost ones, 7.0 against 8.5 ms per factorization of the 12k-tet
// fan alone, but in the optimizer it competed for the second core with OpenMP's idle team
// thread, which spins for a while after every parallel loop: 150 iterations of the 12k-tet
// cross 5.1-5.4 s against 4.7-4.9 s with the team.)
template <typename Work>
void ForBothParts(const Work& work) {
  const int threads =
      !omp_in_parallel() && omp_get_max_threads() >= 2 && BlasThreads() <= 1 ? 2 : 1;
#pragma omp parallel for num_threads(threads) schedule(static, 1)
  for (int p = 0; p < 2; ++p) work(p);
}

// The column where the Cholesky factorization of the lower triangle of A breaks down, or -1.
// Only for the message of a failed dense factorization (Eigen's LLT does not say where).
int DenseBreakdownColumn(Eigen::MatrixXd A) {
  const Eigen::Index n = A.rows();
  for (Eigen::Index j = 0; j < n; ++j) {
    const double pivot = A(j, j) - A.row(j).head(j).squaredNorm();
    if (!(pivot > 0.0)) return static_cast<int>(j);
    A(j, j) = std::sqrt(pivot);
    for (Eigen::Index i = j + 1; i < n; ++i) {
      A(i, j) = (A(i, j) - A.row(i).head(j).dot(A.row(j).head(j))) / A(j, j);
    }
  }
  return -1;
}

}  // namespace

TwoPartCholesky::Part::Part() {
  cholmod_start(&common);
  common.print = 0;
  common.error_handler = internal::RecordCholmodMessage;
  common.supernodal = CHOLMOD_SUPERNODAL;
  common.final_ll = 1;
  common.quick_return_if_not_posdef = 1;
  // M_p comes in the fill-reducing order already (rows of the part, then of T).
  common.nmethods = 1;
  common.method[0].ordering = CHOLMOD_NATURAL;
  common.postorder = 0;
}

TwoPartCholesky::Part::~Part() {
  for (cholmod_dense** d : {&x, &y, &e}) {
    if (*d != nullptr) cholmod_free_dense(d, &common);
  }
  if (factor != nullptr) cholmod_free_factor(&factor, &common);
  cholmod_finish(&common);
}

std::unique_ptr<TwoPartCholesky> TwoPartCholesky::Analyze(const Eigen::SparseMatrix<double>& lower,
                                                          const std::vector<int>& perm,
                                                          const std::vector<int>& part,
                                                          const std::array<int, 3>& nrelax,
                                                          std::string* error) {
  CHECK(error != nullptr);
  const int n = static_cast<int>(lower.rows());
  CHECK_EQ(perm.size(), static_cast<size_t>(n));
  CHECK_EQ(part.size(), static_cast<size_t>(n));
  std::unique_ptr<TwoPartCholesky> cholesky(new TwoPartCholesky);
  for (int g = 0; g < n; ++g) {
    if (part[g] == SupernodeTreeSplit::kTop) {
      cholesky->top_rows_.push_back(perm[g]);
      cholesky->top_positions_.push_back(g);
    } else {
      CHECK(part[g] == 0 || part[g] == 1) << "part " << part[g] << " at position " << g;
      cholesky->parts_[part[g]].rows.push_back(perm[g]);
      cholesky->parts_[part[g]].positions.push_back(g);
    }
  }
  const int t = cholesky->num_top_rows();
  std::vector<int> part_of_row(n);
  for (int g = 0; g < n; ++g) part_of_row[perm[g]] = part[g];
  for (int j = 0; j < n; ++j) {
    for (int k = lower.outerIndexPtr()[j]; k < lower.outerIndexPtr()[j + 1]; ++k) {
      const int a = part_of_row[lower.innerIndexPtr()[k]], b = part_of_row[j];
      CHECK(a == b || a == SupernodeTreeSplit::kTop || b == SupernodeTreeSplit::kTop)
          << "an entry of K couples the two parts (row " << lower.innerIndexPtr()[k] << ", column "
          << j << ")";
    }
  }
  for (int p = 0; p < 2; ++p) {
    Part& own = cholesky->parts_[p];
    CHECK(!own.rows.empty()) << "part " << p << " is empty";
    own.num_own_rows = static_cast<int>(own.rows.size());
    own.rows.insert(own.rows.end(), cholesky->top_rows_.begin(), cholesky->top_rows_.end());
    own.positions.insert(own.positions.end(), cholesky->top_positions_.begin(),
                         cholesky->top_positions_.end());
    internal::LowerOfSubmatrix(lower, own.rows, &own.outer, &own.inner, &own.source);
    own.values.assign(own.source.size(), 0.0);
    cholmod_common& c = own.common;
    for (int k = 0; k < 3; ++k) c.nrelax[k] = nrelax[k];
    ScopedMessageSink sink(&own.messages);
    ScopedSerialOpenMp serial;
    const int m = static_cast<int>(own.rows.size());
    cholmod_sparse M =
        internal::ViewLower(m, own.outer.data(), own.inner.data(), own.values.data());
    own.factor = cholmod_analyze(&M, &c);
    if (own.factor == nullptr || c.status < CHOLMOD_OK) {
      *error = "symbolic analysis of part " + std::to_string(p) + " failed: " + own.messages;
      return nullptr;
    }
    CHECK(own.factor->is_super);
    if (!own.supernodal.Prepare(own.factor, &c)) {
      *error = "allocating the factor of part " + std::to_string(p) + " failed: " + own.messages;
      return nullptr;
    }
    own.factor_nnz = static_cast<int64_t>(c.lnz);
    own.factor_flops = c.fl;
    // The rows of T in M_p are its last t: K_TT's entries are those of tril(M_p) there.
    if (p == 0) {
      for (int col = own.num_own_rows; col < m; ++col) {
        for (int k = own.outer[col]; k < own.outer[col + 1]; ++k) {
          cholesky->top_entries_.push_back(
              {own.inner[k] - own.num_own_rows, col - own.num_own_rows});
          cholesky->top_sources_.push_back(own.source[k]);
        }
      }
    }
    own.top_factor.resize(t, t);
    own.top_gram.resize(t, t);
  }
  return cholesky;
}

int TwoPartCholesky::FactorizePart(const Eigen::SparseMatrix<double>& lower, Part* part) {
  const double* values = lower.valuePtr();
  for (size_t k = 0; k < part->source.size(); ++k) part->values[k] = values[part->source[k]];
  const int m = static_cast<int>(part->rows.size());
  cholmod_sparse M =
      internal::ViewLower(m, part->outer.data(), part->inner.data(), part->values.data());
  const int breakdown = part->supernodal.Factorize(M, part->factor);
  if (breakdown >= 0) return breakdown;
  const cholmod_factor& L = *part->factor;
  // L_TT^p: the last t columns of the supernodal factor (each supernode's values column-major,
  // as many rows as the supernode has, its diagonal block first).
  const int d = part->num_own_rows;
  const int* super = static_cast<const int*>(L.super);
  const int* pi = static_cast<const int*>(L.pi);
  const int* px = static_cast<const int*>(L.px);
  const int* rows = static_cast<const int*>(L.s);
  const double* x = static_cast<const double*>(L.x);
  part->top_factor.setZero();
  for (int q = static_cast<int>(L.nsuper) - 1; q >= 0 && super[q + 1] > d; --q) {
    const int num_rows = pi[q + 1] - pi[q];
    for (int j = std::max(super[q], d); j < super[q + 1]; ++j) {
      const int offset = j - super[q];
      const double* column = x + px[q] + static_cast<int64_t>(offset) * num_rows;
      for (int r = offset; r < num_rows; ++r) {
        part->top_factor(rows[pi[q] + r] - d, j - d) = column[r];
      }
    }
  }
  // (Eigen's blocked products divide by the sizes: none for an empty top.)
  if (m > d) {
    part->top_gram.noalias() =
        part->top_factor.triangularView<Eigen::Lower>() * part->top_factor.transpose();
  }
  return -1;
}

bool TwoPartCholesky::Factorize(const Eigen::SparseMatrix<double>& lower, std::string* error) {
  CHECK(error != nullptr);
  factorized_ = false;
  int breakdown[2] = {-1, -1};
  ForBothParts([&](int p) {
    ScopedSerialOpenMp serial;  // Eigen's products of the top block
    breakdown[p] = FactorizePart(lower, &parts_[p]);
  });
  const int n = static_cast<int>(lower.rows());
  auto not_positive_definite = [&](int position, int row) {
    *error = "matrix is not positive definite: the factorization broke down at column " +
             std::to_string(position) + " of " + std::to_string(n) +
             " in the fill-reducing order (input row/column " + std::to_string(row) + ")";
    return false;
  };
  // Of two breakdowns, the one first in the fill-reducing order (the other part's pivots up to
  // there were those of a positive definite matrix).
  int first = -1;
  for (int p = 0; p < 2; ++p) {
    if (breakdown[p] < 0) continue;
    if (first < 0 ||
        parts_[p].positions[breakdown[p]] < parts_[first].positions[breakdown[first]]) {
      first = p;
    }
  }
  if (first >= 0) {
    return not_positive_definite(parts_[first].positions[breakdown[first]],
                                 parts_[first].rows[breakdown[first]]);
  }
  const int t = num_top_rows();
  if (t > 0) {
    ScopedSerialOpenMp serial;
    Eigen::MatrixXd S = parts_[0].top_gram + parts_[1].top_gram;
    const double* values = lower.valuePtr();
    for (size_t k = 0; k < top_sources_.size(); ++k) {
      S(top_entries_[k][0], top_entries_[k][1]) -= values[top_sources_[k]];
    }
    schur_.compute(S);
    if (schur_.info() != Eigen::Success) {
      const int column = DenseBreakdownColumn(S);
      if (column >= 0) return not_positive_definite(top_positions_[column], top_rows_[column]);
      *error = "dense factorization of the top block failed";
      return false;
    }
  }
  factorized_ = true;
  return true;
}

bool TwoPartCholesky::ForwardSolvePart(const Eigen::MatrixXd& B, Part* part,
                                       Eigen::MatrixXd* top_update) {
  const int m = static_cast<int>(part->rows.size()), d = part->num_own_rows;
  part->rhs.resize(m, B.cols());
  for (Eigen::Index c = 0; c < B.cols(); ++c) {
    const double* column = B.col(c).data();
    double* permuted = part->rhs.col(c).data();
    for (int i = 0; i < d; ++i) permuted[i] = column[part->rows[i]];
    for (int i = d; i < m; ++i) permuted[i] = 0.0;
  }
  cholmod_dense b = internal::ViewColumns(part->rhs, 0, B.cols());
  if (!cholmod_solve2(CHOLMOD_L, part->factor, &b, nullptr, &part->x, nullptr, &part->y, &part->e,
                      &part->common) ||
      part->common.status < CHOLMOD_OK) {
    return false;
  }
  // [y_p; z] = L_p^{-1} [b_p; 0] gives L_Tp y_p = -L_TT^p z.
  const cholmod_dense& y = *part->x;
  for (Eigen::Index c = 0; c < B.cols(); ++c) {
    std::copy_n(static_cast<const double*>(y.x) + c * y.d, m, part->rhs.col(c).data());
  }
  const int t = m - d;
  top_update->resize(t, B.cols());
  if (t > 0) {
    top_update->noalias() =
        -(part->top_factor.triangularView<Eigen::Lower>() * part->rhs.bottomRows(t));
  }
  return true;
}

bool TwoPartCholesky::BackwardSolvePart(const Eigen::MatrixXd& x_top, Part* part,
                                        Eigen::MatrixXd* X) {
  const int m = static_cast<int>(part->rows.size()), d = part->num_own_rows, t = m - d;
  // L_p^T [x_p; w] = [y_p; L_TT^p^T x_T] gives w = x_T and x_p.
  if (t > 0) {
    part->rhs.bottomRows(t).noalias() =
        part->top_factor.triangularView<Eigen::Lower>().transpose() * x_top;
  }
  cholmod_dense b = internal::ViewColumns(part->rhs, 0, part->rhs.cols());
  if (!cholmod_solve2(CHOLMOD_Lt, part->factor, &b, nullptr, &part->x, nullptr, &part->y, &part->e,
                      &part->common) ||
      part->common.status < CHOLMOD_OK) {
    return false;
  }
  const cholmod_dense& x = *part->x;
  for (Eigen::Index c = 0; c < X->cols(); ++c) {
    const double* solution = static_cast<const double*>(x.x) + c * x.d;
    double* column = X->col(c).data();
    for (int i = 0; i < d; ++i) column[part->rows[i]] = solution[i];
  }
  return true;
}

bool TwoPartCholesky::Solve(const Eigen::MatrixXd& B, Eigen::MatrixXd* X, std::string* error) {
  CHECK(X != nullptr);
  CHECK(error != nullptr);
  CHECK(factorized_) << "Solve() without a successful Factorize()";
  X->resize(B.rows(), B.cols());
  if (B.cols() == 0) return true;
  const int t = num_top_rows();
  Eigen::MatrixXd top_update[2];
  bool ok[2] = {true, true};
  ForBothParts([&](int p) {
    ScopedMessageSink sink(&parts_[p].messages);
    ScopedSerialOpenMp serial;
    ok[p] = ForwardSolvePart(B, &parts_[p], &top_update[p]);
  });
  Eigen::MatrixXd x_top(t, B.cols());
  if (ok[0] && ok[1] && t > 0) {
    ScopedSerialOpenMp serial;
    // S x_T = b_T - L_T0 y_0 - L_T1 y_1.
    for (int i = 0; i < t; ++i) x_top.row(i) = B.row(top_rows_[i]);
    x_top -= top_update[0] + top_update[1];
    schur_.solveInPlace(x_top);
    for (int i = 0; i < t; ++i) X->row(top_rows_[i]) = x_top.row(i);
  }
  if (ok[0] && ok[1]) {
    ForBothParts([&](int p) {
      ScopedMessageSink sink(&parts_[p].messages);
      ScopedSerialOpenMp serial;
      ok[p] = BackwardSolvePart(x_top, &parts_[p], X);
    });
  }
  for (int p = 0; p < 2; ++p) {
    if (!ok[p]) {
      *error = "solve of part " + std::to_string(p) + " failed: " + parts_[p].messages;
      return false;
    }
  }
  return true;
}

int64_t TwoPartCholesky::factor_nnz() const {
  const int64_t t = num_top_rows();
  int64_t nnz = t * (t + 1) / 2;
  for (const Part& part : parts_) nnz += part.factor_nnz;
  return nnz;
}

double TwoPartCholesky::factor_flops() const {
  const double t = num_top_rows();
  double flops = t * t * t / 3.0;
  for (const Part& part : parts_) flops += part.factor_flops;
  return flops;
}

}  // namespace symmat
