#include "symmat/fem/sparse_cholesky.h"

#include <algorithm>
#include <vector>

#include <cholmod.h>
#include <glog/logging.h>
#include <omp.h>

namespace symmat {
namespace {

// CHOLMOD's error handler has no user pointer: messages go to the sink of the current thread,
// which each SparseCholesky call installs for its duration.
thread_local std::string* t_cholmod_messages = nullptr;

void RecordCholmodMessage(int status, const char* file, int line, const char* message) {
  if (t_cholmod_messages == nullptr) return;
  if (!t_cholmod_messages->empty()) *t_cholmod_messages += "; ";
  *t_cholmod_messages += std::string("CHOLMOD ") + (status < 0 ? "error " : "warning ") +
                         std::to_string(status) + " (" + file + ":" + std::to_string(line) +
                         "): " + message;
}

class ScopedMessageSink {
 public:
  explicit ScopedMessageSink(std::string* sink) : previous_(t_cholmod_messages) {
    sink->clear();
    t_cholmod_messages = sink;
  }
  ~ScopedMessageSink() { t_cholmod_messages = previous_; }

 private:
  std::string* previous_;
};

// CHOLMOD 3 opens OpenMP regions with num_threads(CHOLMOD_OMP_NUM_THREADS), 4 in Debian's
// build, whatever the machine has. On 2 cores those 4 threads cost more than they give: the
// numeric factorization of a 12k-tet K takes 58 ms with them and 33 ms with one thread (100k
// tets: 857 against 647 ms; BUILD_NOTES.md, "OpenMP inside CHOLMOD"). A num_threads clause
// overrides nthreads-var but not max-active-levels-var: with it at 0 no region of this thread
// is active, so each gets a team of one, and the runtime decides that before it would read the
// load average and the affinity mask (two system calls per region with dynamic teams, of which
// a factorization opens about a thousand). The setting is this thread's (a per-task ICV in
// libgomp) and is restored after.
class ScopedSerialOpenMp {
 public:
  ScopedSerialOpenMp() : max_active_levels_(omp_get_max_active_levels()) {
    omp_set_max_active_levels(0);
  }
  ~ScopedSerialOpenMp() { omp_set_max_active_levels(max_active_levels_); }

 private:
  int max_active_levels_;
};

// A view of a lower triangle in compressed columns; CHOLMOD does not write to an input matrix.
cholmod_sparse ViewLower(int n, const int* outer, const int* inner, const double* values) {
  cholmod_sparse A = {};
  A.nrow = n;
  A.ncol = n;
  A.nzmax = outer[n];
  A.p = const_cast<int*>(outer);
  A.i = const_cast<int*>(inner);
  A.x = const_cast<double*>(values);
  A.stype = -1;
  A.itype = CHOLMOD_INT;
  A.xtype = CHOLMOD_REAL;
  A.dtype = CHOLMOD_DOUBLE;
  A.sorted = 1;
  A.packed = 1;
  return A;
}

cholmod_sparse ViewLower(const Eigen::SparseMatrix<double>& lower) {
  CHECK_EQ(lower.rows(), lower.cols()) << "SparseCholesky needs a square matrix";
  CHECK(lower.isCompressed()) << "SparseCholesky needs a compressed matrix";
  return ViewLower(static_cast<int>(lower.rows()), lower.outerIndexPtr(), lower.innerIndexPtr(),
                   lower.valuePtr());
}

// The lower triangle of P A P^T (row i of it is row perm[i] of A) in compressed columns with
// sorted rows, and for each of its entries the index of the entry of lower it comes from.
void PermuteLower(const Eigen::SparseMatrix<double>& lower, const std::vector<int>& perm,
                  std::vector<int>* outer, std::vector<int>* inner, std::vector<int>* source) {
  const int n = static_cast<int>(lower.rows());
  std::vector<int> position(n);
  for (int i = 0; i < n; ++i) position[perm[i]] = i;
  struct Entry {
    int col, row, source;
  };
  std::vector<Entry> entries;
  entries.reserve(lower.nonZeros());
  for (int j = 0; j < n; ++j) {
    for (int k = lower.outerIndexPtr()[j]; k < lower.outerIndexPtr()[j + 1]; ++k) {
      const int i = lower.innerIndexPtr()[k];
      if (i < j) continue;  // above the diagonal: not part of the lower triangle
      const int a = position[i], b = position[j];
      entries.push_back({std::min(a, b), std::max(a, b), k});
    }
  }
  std::sort(entries.begin(), entries.end(), [](const Entry& x, const Entry& y) {
    return x.col != y.col ? x.col < y.col : x.row < y.row;
  });
  outer->assign(n + 1, 0);
  inner->resize(entries.size());
  source->resize(entries.size());
  for (size_t k = 0; k < entries.size(); ++k) {
    ++(*outer)[entries[k].col + 1];
    (*inner)[k] = entries[k].row;
    (*source)[k] = entries[k].source;
  }
  for (int j = 0; j < n; ++j) (*outer)[j + 1] += (*outer)[j];
}

// A view of columns [first, first + count) of B.
cholmod_dense ViewColumns(const Eigen::MatrixXd& B, Eigen::Index first, Eigen::Index count) {
  cholmod_dense D = {};
  D.nrow = B.rows();
  D.ncol = count;
  D.nzmax = B.rows() * count;
  D.d = B.rows();
  D.x = const_cast<double*>(B.data() + B.rows() * first);
  D.xtype = CHOLMOD_REAL;
  D.dtype = CHOLMOD_DOUBLE;
  return D;
}

// Solve() splits its right-hand sides in two halves from twice this many on.
constexpr Eigen::Index kMinColumnsPerPart = 8;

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

  void FreeFactor() {
    if (factor != nullptr) cholmod_free_factor(&factor, &common);
    factorized = false;
  }
};

SparseCholesky::SparseCholesky() : SparseCholesky(Options()) {}

SparseCholesky::SparseCholesky(const Options& options) : impl_(new Impl) {
  cholmod_common& c = impl_->common;
  cholmod_start(&c);
  c.print = 0;
  c.error_handler = RecordCholmodMessage;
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
  impl_->solve_common.error_handler = RecordCholmodMessage;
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
  cholmod_free_factor(&ordered, &c);
  // 2. tril(P K P^T), analyzed in its natural order without a second postorder: the same
  // elimination tree, supernodes and fill as step 1's. Factorize() then hands CHOLMOD a matrix
  // it reads as it is; with K and the permutation, cholmod_factorize would form tril(P K P^T)
  // by two transposes at every call (cholmod_factorize.c, supernodal case, stype < 0).
  PermuteLower(lower, impl_->perm, &impl_->permuted_outer, &impl_->permuted_inner, &impl_->source);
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
  impl_->n = n;
  impl_->nnz = lower.nonZeros();
  impl_->factor_nnz = static_cast<int64_t>(c.lnz);
  impl_->factor_flops = c.fl;
  return true;
}

bool SparseCholesky::Factorize(const Eigen::SparseMatrix<double>& lower, std::string* error) {
  CHECK(error != nullptr);
  CHECK(impl_->factor != nullptr) << "Factorize() before a successful Analyze()";
  CHECK_EQ(lower.rows(), impl_->n) << "Factorize() with a pattern other than the analyzed one";
  CHECK_EQ(lower.nonZeros(), impl_->nnz)
      << "Factorize() with a pattern other than the analyzed one";
  ScopedMessageSink sink(&impl_->messages);
  ScopedSerialOpenMp serial;
  impl_->factorized = false;
  const double* values = lower.valuePtr();
  for (size_t k = 0; k < impl_->source.size(); ++k) {
    impl_->permuted_values[k] = values[impl_->source[k]];
  }
  cholmod_sparse PAP = ViewLower(impl_->n, impl_->permuted_outer.data(),
                                 impl_->permuted_inner.data(), impl_->permuted_values.data());
  const int ok = cholmod_factorize(&PAP, impl_->factor, &impl_->common);
  const cholmod_factor* L = impl_->factor;
  if (impl_->common.status == CHOLMOD_NOT_POSDEF || (ok && L->minor < L->n)) {
    const int column = static_cast<int>(L->minor);
    *error = "matrix is not positive definite: the factorization broke down at column " +
             std::to_string(column) + " of " + std::to_string(impl_->n) +
             " in the fill-reducing order";
    if (column < impl_->n) {
      *error += " (input row/column " + std::to_string(impl_->perm[column]) + ")";
    }
    return false;
  }
  if (!ok || impl_->common.status < CHOLMOD_OK) {
    *error = "numeric factorization failed: " + impl_->messages;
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
std::string SparseCholesky::ordering() const {
  if (impl_->factor == nullptr) return "none";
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
