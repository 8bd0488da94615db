#include "symmat/fem/sparse_cholesky.h"

#include <algorithm>
#include <vector>

#include <cholmod.h>
#include <glog/logging.h>
#include <omp.h>

#include "symmat/fem/supernode_tree_split.h"
#include "symmat/internal/cholmod_support.h"
#include "symmat/internal/supernodal_factorization.h"
#include "symmat/internal/two_part_cholesky.h"

namespace symmat {
namespace {

using internal::ScopedMessageSink;
using internal::ScopedSerialOpenMp;
using internal::ViewColumns;
using internal::ViewLower;

// Solve() splits its right-hand sides in two halves from twice this many on.
constexpr Eigen::Index kMinColumnsPerPart = 8;

// A split into two parts is taken when its modeled time is at most this share of the serial
// one's (SplitSupernodeTree). The model is cautious: the shipped scenes modeled at 0.89-0.94
// were 1.04-1.13x faster per factorization and two 40-column solves (BUILD_NOTES.md).
constexpr double kMaxTwoPartTimeRatio = 0.95;

}  // namespace

struct SparseCholesky::Impl {
  cholmod_common common;
  // Workspace of the second thread of Solve(); the factor lives in common.
  cholmod_common solve_common;
  // Per half of Solve(): its solution and cholmod_solve2's workspaces, kept between calls so that
  // a solve allocates (and the kernel zeroes) no pages once the sizes have been seen.
  struct SolveBuffers {
    cholmod_dense* x = nullptr;
    cholmod_dense* y = nullptr;
    cholmod_dense* e = nullptr;
    void Free(cholmod_common* c) {
      for (cholmod_dense** d : {&x, &y, &e}) {
        if (*d != nullptr) cholmod_free_dense(d, c);
      }
    }
  };
  SolveBuffers buffers[2];
  // Per half of Solve(): its right-hand sides in the factor's row order.
  Eigen::MatrixXd permuted_rhs[2];
  // The factor of P K P^T, analyzed in its natural order (see Analyze()); perm is P as a list
  // (row i of the factor's matrix is row perm[i] of K), ordering the method that chose it.
  cholmod_factor* factor = nullptr;
  // Its numeric factorization when it is supernodal (else cholmod_factorize's, simplicial).
  internal::SupernodalFactorization supernodal;
  std::vector<int> perm;
  int ordering = -1;
  // tril(P K P^T) in compressed columns: permuted_values[k] = K's value at source[k].
  std::vector<int> permuted_outer, permuted_inner, source;
  std::vector<double> permuted_values;
  int n = -1;
  int64_t nnz = -1;
  bool factorized = false;
  int64_t factor_nnz = 0;
  double factor_flops = 0.0;
  // Messages CHOLMOD reported during the current call.
  std::string messages;
  // Set instead of factor where the elimination tree splits in two parts.
  std::unique_ptr<TwoPartCholesky> two_parts;
  Options options;

  void FreeFactor() {
    if (factor != nullptr) cholmod_free_factor(&factor, &common);
    two_parts.reset();
    factorized = false;
  }
};

SparseCholesky::SparseCholesky() : SparseCholesky(Options()) {}

SparseCholesky::SparseCholesky(const Options& options) : impl_(new Impl) {
  impl_->options = options;
  cholmod_common& c = impl_->common;
  cholmod_start(&c);
  c.print = 0;
  c.error_handler = internal::RecordCholmodMessage;
  c.supernodal = options.supernodal ? CHOLMOD_SUPERNODAL : CHOLMOD_SIMPLICIAL;
  // LL' also for simplicial factors, so that an indefinite matrix is always detected.
  c.final_ll = 1;
  c.quick_return_if_not_posdef = 1;
  for (int k = 0; k < 3; ++k) {
    CHECK_GE(options.nrelax[k], 0);
    c.nrelax[k] = options.nrelax[k];
  }
  if (options.use_metis) {
    c.nmethods = 1;
    c.method[0].ordering = CHOLMOD_METIS;
    c.postorder = 1;
  }
  cholmod_start(&impl_->solve_common);
  impl_->solve_common.print = 0;
  impl_->solve_common.error_handler = internal::RecordCholmodMessage;
}

SparseCholesky::~SparseCholesky() {
  impl_->FreeFactor();
  impl_->buffers[0].Free(&impl_->common);
  impl_->buffers[1].Free(&impl_->solve_common);
  cholmod_finish(&impl_->solve_common);
  cholmod_finish(&impl_->common);
}

bool SparseCholesky::Analyze(const Eigen::SparseMatrix<double>& lower, std::string* error) {
  CHECK(error != nullptr);
  ScopedMessageSink sink(&impl_->messages);
  ScopedSerialOpenMp serial;
  impl_->FreeFactor();
  impl_->n = -1;
  cholmod_common& c = impl_->common;
  // 1. The fill-reducing order, postordered, from an analysis of K as it is.
  cholmod_sparse A = ViewLower(lower);
  cholmod_factor* ordered = cholmod_analyze(&A, &c);
  if (ordered == nullptr || c.status < CHOLMOD_OK) {
    *error = "symbolic analysis failed: " + impl_->messages;
    if (ordered != nullptr) cholmod_free_factor(&ordered, &c);
    return false;
  }
  const int n = static_cast<int>(lower.rows());
  const int* perm = static_cast<const int*>(ordered->Perm);
  impl_->perm.assign(perm, perm + n);
  impl_->ordering = ordered->ordering;
  std::vector<int> part_of_position;
  if (impl_->options.two_parts && ordered->is_super &&
      c.fl >= impl_->options.min_flops_for_two_parts) {
    const SupernodeTreeSplit split =
        SplitSupernodeTree(internal::SupernodeTreeOf(*ordered),
                           impl_->options.two_part_solve_columns, kMaxTwoPartTimeRatio);
    if (!split.part.empty()) {
      part_of_position.resize(n);
      const int* super = static_cast<const int*>(ordered->super);
      for (size_t q = 0; q < split.part.size(); ++q) {
        for (int j = super[q]; j < super[q + 1]; ++j) part_of_position[j] = split.part[q];
      }
    }
  }
  cholmod_free_factor(&ordered, &c);
  if (!part_of_position.empty()) {
    impl_->two_parts = TwoPartCholesky::Analyze(lower, impl_->perm, part_of_position,
                                                impl_->options.nrelax, error);
    if (impl_->two_parts == nullptr) return false;
    impl_->n = n;
    impl_->nnz = lower.nonZeros();
    impl_->factor_nnz = impl_->two_parts->factor_nnz();
    impl_->factor_flops = impl_->two_parts->factor_flops();
    return true;
  }
  // 2. tril(P K P^T), analyzed in its natural order without a second postorder: the same
  // elimination tree, supernodes and fill as step 1's. Factorize() then hands CHOLMOD a matrix
  // it reads as it is; with K and the permutation, cholmod_factorize would form tril(P K P^T)
  // by two transposes at every call (cholmod_factorize.c, supernodal case, stype < 0).
  internal::LowerOfSubmatrix(lower, impl_->perm, &impl_->permuted_outer, &impl_->permuted_inner,
                             &impl_->source);
  impl_->permuted_values.assign(impl_->source.size(), 0.0);
  const int nmethods = c.nmethods, method = c.method[0].ordering, postorder = c.postorder;
  c.nmethods = 1;
  c.method[0].ordering = CHOLMOD_NATURAL;
  c.postorder = 0;
  cholmod_sparse PAP = ViewLower(n, impl_->permuted_outer.data(), impl_->permuted_inner.data(),
                                 impl_->permuted_values.data());
  impl_->factor = cholmod_analyze(&PAP, &c);
  c.nmethods = nmethods;
  c.method[0].ordering = method;
  c.postorder = postorder;
  if (impl_->factor == nullptr || c.status < CHOLMOD_OK) {
    *error = "symbolic analysis failed: " + impl_->messages;
    impl_->FreeFactor();
    return false;
  }
  CHECK_EQ(impl_->factor->ordering, CHOLMOD_NATURAL);
  if (impl_->factor->is_super && !impl_->supernodal.Prepare(impl_->factor, &c)) {
    *error = "allocating the factor failed: " + impl_->messages;
    impl_->FreeFactor();
    return false;
  }
  impl_->n = n;
  impl_->nnz = lower.nonZeros();
  impl_->factor_nnz = static_cast<int64_t>(c.lnz);
  impl_->factor_flops = c.fl;
  return true;
}

bool SparseCholesky::Factorize(const Eigen::SparseMatrix<double>& lower, std::string* error) {
  CHECK(error != nullptr);
  CHECK(impl_->factor != nullptr || impl_->two_parts != nullptr)
      << "Factorize() before a successful Analyze()";
  CHECK_EQ(lower.rows(), impl_->n) << "Factorize() with a pattern other than the analyzed one";
  CHECK_EQ(lower.nonZeros(), impl_->nnz)
      << "Factorize() with a pattern other than the analyzed one";
  impl_->factorized = false;
  if (impl_->two_parts != nullptr) {
    impl_->factorized = impl_->two_parts->Factorize(lower, error);
    return impl_->factorized;
  }
  ScopedMessageSink sink(&impl_->messages);
  ScopedSerialOpenMp serial;
  const double* values = lower.valuePtr();
  for (size_t k = 0; k < impl_->source.size(); ++k) {
    impl_->permuted_values[k] = values[impl_->source[k]];
  }
  cholmod_sparse PAP = ViewLower(impl_->n, impl_->permuted_outer.data(),
                                 impl_->permuted_inner.data(), impl_->permuted_values.data());
  cholmod_factor* L = impl_->factor;
  int column = -1;  // where it broke down
  if (L->is_super) {
    column = impl_->supernodal.Factorize(PAP, L);
  } else {
    const int ok = cholmod_factorize(&PAP, L, &impl_->common);
    if (impl_->common.status == CHOLMOD_NOT_POSDEF || (ok && L->minor < L->n)) {
      column = static_cast<int>(L->minor);
    } else if (!ok || impl_->common.status < CHOLMOD_OK) {
      *error = "numeric factorization failed: " + impl_->messages;
      return false;
    }
  }
  if (column >= 0) {
    *error = "matrix is not positive definite: the factorization broke down at column " +
             std::to_string(column) + " of " + std::to_string(impl_->n) +
             " in the fill-reducing order";
    if (column < impl_->n) {
      *error += " (input row/column " + std::to_string(impl_->perm[column]) + ")";
    }
    return false;
  }
  impl_->factorized = true;
  return true;
}

bool SparseCholesky::Solve(const Eigen::MatrixXd& B, Eigen::MatrixXd* X, std::string* error) const {
  CHECK(X != nullptr);
  CHECK(error != nullptr);
  CHECK(impl_->factorized) << "Solve() without a successful Factorize()";
  CHECK_EQ(B.rows(), impl_->n);
  if (impl_->two_parts != nullptr) return impl_->two_parts->Solve(B, X, error);
  X->resize(B.rows(), B.cols());
  if (B.cols() == 0) return true;
  // The columns are independent: two halves, each solved with its own CHOLMOD workspace on the
  // same factor (cholmod_solve does not write to L), on two threads when there are two. The
  // split does not depend on the threads, so neither do the results (the BLAS kernels round
  // differently for other column counts).
  const int parts = B.cols() >= 2 * kMinColumnsPerPart ? 2 : 1;
  const int threads = parts == 2 && !omp_in_parallel() && omp_get_max_threads() >= 2 ? 2 : 1;
  cholmod_common* commons[2] = {&impl_->common, &impl_->solve_common};
  std::string messages[2];
  bool ok[2] = {true, true};
#pragma omp parallel for num_threads(threads) schedule(static, 1)
  for (int part = 0; part < parts; ++part) {
    const Eigen::Index first = part * B.cols() / parts, last = (part + 1) * B.cols() / parts;
    ScopedMessageSink sink(&messages[part]);
    ScopedSerialOpenMp serial;
    // The factor is of P K P^T: solve for P x with P b, as cholmod_solve would with P inside.
    const std::vector<int>& perm = impl_->perm;
    Eigen::MatrixXd& Pb = impl_->permuted_rhs[part];
    Pb.resize(B.rows(), last - first);
    for (Eigen::Index c = 0; c < Pb.cols(); ++c) {
      const double* column = B.col(first + c).data();
      double* permuted = Pb.col(c).data();
      for (Eigen::Index i = 0; i < B.rows(); ++i) permuted[i] = column[perm[i]];
    }
    cholmod_dense b = ViewColumns(Pb, 0, last - first);
    Impl::SolveBuffers& buffers = impl_->buffers[part];
    ok[part] = cholmod_solve2(CHOLMOD_A, impl_->factor, &b, nullptr, &buffers.x, nullptr,
                              &buffers.y, &buffers.e, commons[part]) &&
               commons[part]->status >= CHOLMOD_OK;
    if (ok[part]) {
      const cholmod_dense& x = *buffers.x;
      for (Eigen::Index c = 0; c < last - first; ++c) {
        const double* permuted = static_cast<const double*>(x.x) + c * x.d;
        double* column = X->col(first + c).data();
        for (Eigen::Index i = 0; i < B.rows(); ++i) column[perm[i]] = permuted[i];
      }
    }
  }
  for (int part = 0; part < parts; ++part) {
    if (!ok[part]) {
      *error = "solve failed: " + messages[part];
      return false;
    }
  }
  return true;
}

bool SparseCholesky::SolveInPlace(Eigen::MatrixXd* BX, std::string* error) const {
  CHECK(BX != nullptr);
  Eigen::MatrixXd X;
  if (!Solve(*BX, &X, error)) return false;
  BX->swap(X);
  return true;
}

int SparseCholesky::num_rows() const { return impl_->n; }
int64_t SparseCholesky::factor_nnz() const { return impl_->factor_nnz; }
double SparseCholesky::factor_flops() const { return impl_->factor_flops; }
bool SparseCholesky::factors_in_two_parts() const { return impl_->two_parts != nullptr; }
std::string SparseCholesky::ordering() const {
  if (impl_->factor == nullptr && impl_->two_parts == nullptr) return "none";
  switch (impl_->ordering) {
    case CHOLMOD_NATURAL:
      return "natural";
    case CHOLMOD_GIVEN:
      return "given";
    case CHOLMOD_AMD:
      return "AMD";
    case CHOLMOD_METIS:
      return "METIS";
    case CHOLMOD_NESDIS:
      return "NESDIS";
    case CHOLMOD_COLAMD:
      return "COLAMD";
    case CHOLMOD_POSTORDERED:
      return "postordered natural";
  }
  return "unknown";
}

bool SparseCholesky::is_factorized() const { return impl_->factorized; }

}  // namespace symmat
