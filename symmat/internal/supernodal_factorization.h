// The numeric supernodal Cholesky factorization on CHOLMOD's symbolic analysis, without CHOLMOD's
// OpenMP regions: what SparseCholesky and TwoPartCholesky call for every K(s) in place of
// cholmod_factorize.
//
// Debian's CHOLMOD 3 opens OpenMP regions (copies and zeroing) per supernode and per update, about
// 2,000 per factorization of a 12k-tet K; with them serial each still ends with a futex wake,
// about 7% of an optimizer iteration there (BUILD_NOTES.md, "A numeric factorization of our
// own"). This is the same left-looking algorithm (Ng and Peyton; Chen, Davis, Hager and
// Rajamanickam, ACM TOMS 35(3), 2008) with the same BLAS and LAPACK calls in the same order,
// so its factor is CHOLMOD's to the last bit; the solves stay cholmod_solve2's.
#ifndef SYMMAT_INTERNAL_SUPERNODAL_FACTORIZATION_H_
#define SYMMAT_INTERNAL_SUPERNODAL_FACTORIZATION_H_

#include <vector>

#include <cholmod.h>

namespace symmat {
namespace internal {

class SupernodalFactorization {
 public:
  // Turns the symbolic supernodal factor *L (from cholmod_analyze, is_super) into a numeric LL'
  // one, its values not yet set, and sizes the workspace for it. False when CHOLMOD cannot
  // allocate the values (common->status says why).
  bool Prepare(cholmod_factor* L, cholmod_common* common);

  // Overwrites L's values with the factor of A (the lower triangle of the matrix L was analyzed
  // for, in L's natural order: row and column j of A are column j of L; only the values may
  // differ). Returns -1, or the first column where A is found not positive definite; then
  // L->minor is that column and L's values are not a factor.
  int Factorize(const cholmod_sparse& A, cholmod_factor* L);

 private:
  std::vector<int> supernode_of_column_;
  std::vector<int> local_row_;     // row of L -> its row within the current supernode
  std::vector<int> relative_map_;  // rows of a descendant's update -> rows of the supernode
  // Left-looking lists: head_[s] is the first supernode with rows still to update s, next_[d]
  // the one after d in its list; first_row_[d] is d's first row (within d) not yet applied.
  std::vector<int> head_, next_, first_row_;
  std::vector<double> update_;  // C = L_d L_d^T of one descendant's rows
};

}  // namespace internal
}  // namespace symmat

#endif  // SYMMAT_INTERNAL_SUPERNODAL_FACTORIZATION_H_
