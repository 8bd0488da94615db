#include "symmat/internal/supernodal_factorization.h"

#include <algorithm>
#include <cstddef>

#include <glog/logging.h>

// The Fortran BLAS and LAPACK routines CHOLMOD calls (OpenBLAS here; the trailing lengths of
// the character arguments are gfortran's calling convention).
extern "C" {
void dsyrk_(const char* uplo, const char* trans, const int* n, const int* k, const double* alpha,
            const double* a, const int* lda, const double* beta, double* c, const int* ldc,
            size_t uplo_length, size_t trans_length);
void dgemm_(const char* transa, const char* transb, const int* m, const int* n, const int* k,
            const double* alpha, const double* a, const int* lda, const double* b, const int* ldb,
            const double* beta, double* c, const int* ldc, size_t transa_length,
            size_t transb_length);
void dtrsm_(const char* side, const char* uplo, const char* transa, const char* diag, const int* m,
            const int* n, const double* alpha, const double* a, const int* lda, double* b,
            const int* ldb, size_t side_length, size_t uplo_length, size_t transa_length,
            size_t diag_length);
void dpotrf_(const char* uplo, const int* n, double* a, const int* lda, int* info,
             size_t uplo_length);
}

namespace symmat {
namespace internal {

bool SupernodalFactorization::Prepare(cholmod_factor* L, cholmod_common* common) {
  CHECK(L != nullptr && L->is_super);
  if (L->xtype == CHOLMOD_PATTERN &&
      !cholmod_change_factor(CHOLMOD_REAL, /*to_ll=*/1, /*to_super=*/1, /*to_packed=*/1,
                             /*to_monotonic=*/1, L, common)) {
    return false;
  }
  CHECK(L->xtype == CHOLMOD_REAL && L->is_ll && L->x != nullptr);
  const int n = static_cast<int>(L->n), num_supernodes = static_cast<int>(L->nsuper);
  const int* super = static_cast<const int*>(L->super);
  const int* pi = static_cast<const int*>(L->pi);
  supernode_of_column_.resize(n);
  int max_rows = 0;
  for (int s = 0; s < num_supernodes; ++s) {
    std::fill(supernode_of_column_.begin() + super[s], supernode_of_column_.begin() + super[s + 1],
              s);
    max_rows = std::max(max_rows, pi[s + 1] - pi[s]);
  }
  local_row_.assign(n, 0);
  relative_map_.assign(max_rows, 0);
  head_.assign(num_supernodes, -1);
  next_.assign(num_supernodes, -1);
  first_row_.assign(num_supernodes, 0);
  update_.assign(std::max<size_t>(L->maxcsize, 1), 0.0);
  return true;
}

int SupernodalFactorization::Factorize(const cholmod_sparse& A, cholmod_factor* L) {
  CHECK(L->is_super && L->xtype == CHOLMOD_REAL && L->is_ll);
  CHECK_EQ(A.nrow, L->n);
  CHECK_EQ(A.ncol, L->n);
  CHECK(A.stype < 0 && A.packed && A.itype == CHOLMOD_INT && A.xtype == CHOLMOD_REAL);
  CHECK_EQ(supernode_of_column_.size(), L->n) << "Factorize() before Prepare()";
  const int num_supernodes = static_cast<int>(L->nsuper);
  const int* super = static_cast<const int*>(L->super);
  const int* pi = static_cast<const int*>(L->pi);
  const int* px = static_cast<const int*>(L->px);
  const int* Ls = static_cast<const int*>(L->s);
  double* Lx = static_cast<double*>(L->x);
  const int* Ap = static_cast<const int*>(A.p);
  const int* Ai = static_cast<const int*>(A.i);
  const double* Ax = static_cast<const double*>(A.x);
  const double one = 1.0, zero = 0.0;
  std::fill(head_.begin(), head_.end(), -1);
  double* C = update_.data();
  for (int s = 0; s < num_supernodes; ++s) {
    // Supernode s: columns k1..k2-1, nsrow rows (its own columns first), stored column-major.
    const int k1 = super[s], k2 = super[s + 1], nscol = k2 - k1;
    const int psi = pi[s], nsrow = pi[s + 1] - psi;
    double* Ls_values = Lx + px[s];
    for (int k = 0; k < nsrow; ++k) local_row_[Ls[psi + k]] = k;
    // Its columns of A.
    std::fill(Ls_values, Ls_values + static_cast<ptrdiff_t>(nsrow) * nscol, 0.0);
    for (int j = k1; j < k2; ++j) {
      double* column = Ls_values + static_cast<ptrdiff_t>(j - k1) * nsrow;
      for (int p = Ap[j]; p < Ap[j + 1]; ++p) {
        if (Ai[p] >= j) column[local_row_[Ai[p]]] = Ax[p];
      }
    }
    // Minus L_d L_d^T on rows >= k1 of every earlier supernode d with rows in k1..k2-1
    // (the most recently linked first).
    for (int d = head_[s]; d >= 0;) {
      const int next_d = next_[d];
      const int pdi = pi[d], ndrow = pi[d + 1] - pdi, ndcol = super[d + 1] - super[d];
      const int first = first_row_[d];
      int last = first;  // d's rows in s's columns: first..last-1
      while (last < ndrow && Ls[pdi + last] < k2) ++last;
      const int ndrow1 = last - first, ndrow2 = ndrow - first, ndrow3 = ndrow2 - ndrow1;
      CHECK_LE(static_cast<size_t>(ndrow1) * ndrow2, update_.size()) << "L->maxcsize too small";
      const double* Ld = Lx + px[d] + first;
      // C (ndrow2 x ndrow1) = L_d(first.., :) L_d(first..last-1, :)^T: its upper square by dsyrk
      // (lower triangle), the rows below by dgemm.
      dsyrk_("L", "N", &ndrow1, &ndcol, &one, Ld, &ndrow, &zero, C, &ndrow2, 1, 1);
      if (ndrow3 > 0) {
        dgemm_("N", "T", &ndrow3, &ndrow1, &ndcol, &one, Ld + ndrow1, &ndrow, Ld, &ndrow, &zero,
               C + ndrow1, &ndrow2, 1, 1);
      }
      for (int i = 0; i < ndrow2; ++i) relative_map_[i] = local_row_[Ls[pdi + first + i]];
      for (int j = 0; j < ndrow1; ++j) {
        double* target = Ls_values + static_cast<ptrdiff_t>(relative_map_[j]) * nsrow;
        const double* source = C + static_cast<ptrdiff_t>(j) * ndrow2;
        for (int i = j; i < ndrow2; ++i) target[relative_map_[i]] -= source[i];
      }
      // d next updates the supernode of its first row below k2.
      first_row_[d] = last;
      if (last < ndrow) {
        const int ancestor = supernode_of_column_[Ls[pdi + last]];
        next_[d] = head_[ancestor];
        head_[ancestor] = d;
      }
      d = next_d;
    }
    // L_ss = chol(diagonal block); the rows below: L_rs L_ss^T = A_rs, so L_rs = A_rs L_ss^-T.
    int info = 0;
    dpotrf_("L", &nscol, Ls_values, &nsrow, &info, 1);
    if (info != 0) {
      L->minor = static_cast<size_t>(k1 + info - 1);
      return k1 + info - 1;
    }
    const int below = nsrow - nscol;
    if (below > 0) {
      dtrsm_("R", "L", "T", "N", &below, &nscol, &one, Ls_values, &nsrow, Ls_values + nscol, &nsrow,
             1, 1, 1, 1);
      first_row_[s] = nscol;
      const int ancestor = supernode_of_column_[Ls[psi + nscol]];
      next_[s] = head_[ancestor];
      head_[ancestor] = s;
    }
  }
  L->minor = L->n;
  return -1;
}

}  // namespace internal
}  // namespace symmat
