// K = L L^T on two threads at once, for a K whose elimination tree splits below a small top set
// T into two parts D_0 and D_1 (SplitSupernodeTree): the engine of SparseCholesky where the
// split is modeled to pay (BUILD_NOTES.md, "A factorization in two parts").
//
// In the order [D_0, D_1, T] the matrix is an arrow, since no entry of K couples D_0 and D_1
// (their columns lie in disjoint subtrees):
//
//   K = [K_00  0    K_0T]
//       [0     K_11 K_1T]
//       [K_T0  K_T1 K_TT]
//
// Each part p factors its own principal submatrix M_p = [K_pp K_pT; K_Tp K_TT] = L_p L_p^T with
// CHOLMOD (both positive definite when K is). The trailing block of L_p is the Cholesky factor of
// M_p's Schur complement, L_TT^p L_TT^p^T = K_TT - K_Tp K_pp^-1 K_pT, so that K's own Schur
// complement on T is S = L_TT^0 L_TT^0^T + L_TT^1 L_TT^1^T - K_TT, factored dense. A solve
// K x = b is a forward solve with each L_p, a dense solve with S and a backward solve with each
// L_p. Results do not depend on the number of threads: each thread's work is the same on one.
#ifndef SYMMAT_INTERNAL_TWO_PART_CHOLESKY_H_
#define SYMMAT_INTERNAL_TWO_PART_CHOLESKY_H_

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <cholmod.h>

#include "symmat/internal/supernodal_factorization.h"

namespace symmat {

class TwoPartCholesky {
 public:
  // lower: K's lower triangle; perm: the fill-reducing order (position g holds row perm[g] of
  // K); part[g]: 0 or 1, or SupernodeTreeSplit::kTop, per position, both parts non-empty and no
  // entry of K coupling them; nrelax: CHOLMOD's supernode merging. Returns nullptr with *error
  // if a symbolic analysis fails.
  static std::unique_ptr<TwoPartCholesky> Analyze(const Eigen::SparseMatrix<double>& lower,
                                                  const std::vector<int>& perm,
                                                  const std::vector<int>& part,
                                                  const std::array<int, 3>& nrelax,
                                                  std::string* error);
  TwoPartCholesky(const TwoPartCholesky&) = delete;
  TwoPartCholesky& operator=(const TwoPartCholesky&) = delete;

  // As SparseCholesky::Factorize: on a matrix that is not positive definite, *error names the
  // position in the fill-reducing order and the input row where the factorization broke down.
  bool Factorize(const Eigen::SparseMatrix<double>& lower, std::string* error);
  // X = K^{-1} B; needs a successful Factorize().
  bool Solve(const Eigen::MatrixXd& B, Eigen::MatrixXd* X, std::string* error);

  int num_top_rows() const { return static_cast<int>(top_rows_.size()); }
  // nnz of both parts' factors and of S's lower triangle; their flops.
  int64_t factor_nnz() const;
  double factor_flops() const;

 private:
  // One part: its CHOLMOD factor of M_p and what its solves keep between calls.
  struct Part {
    Part();
    ~Part();
    Part(const Part&) = delete;
    Part& operator=(const Part&) = delete;
    cholmod_common common;
    cholmod_factor* factor = nullptr;  // supernodal, of M_p in its natural order
    internal::SupernodalFactorization supernodal;
    std::vector<int> rows;                  // K's rows in M_p's order: the part's, then T's
    std::vector<int> positions;             // their positions in the fill-reducing order
    int num_own_rows = 0;                   // |D_p|
    std::vector<int> outer, inner, source;  // tril(M_p); values[k] = K's value at source[k]
    std::vector<double> values;
    Eigen::MatrixXd top_factor;  // L_TT^p, dense lower triangle
    Eigen::MatrixXd top_gram;    // L_TT^p L_TT^p^T
    Eigen::MatrixXd rhs;         // right-hand sides in M_p's row order
    cholmod_dense* x = nullptr;  // cholmod_solve2's solution and workspaces
    cholmod_dense* y = nullptr;
    cholmod_dense* e = nullptr;
    std::string messages;
    int64_t factor_nnz = 0;  // from the symbolic analysis
    double factor_flops = 0.0;
  };

  TwoPartCholesky() = default;
  // Factors M_p and forms L_TT^p L_TT^p^T. Returns -1, or the position in M_p where M_p is not
  // positive definite.
  int FactorizePart(const Eigen::SparseMatrix<double>& lower, Part* part);
  // Forward solve of part p for B's columns: rhs <- L_p^{-1} [B_p; 0]; returns L_Tp y_p.
  bool ForwardSolvePart(const Eigen::MatrixXd& B, Part* part, Eigen::MatrixXd* top_update);
  // Backward solve of part p given x_T: X's rows of D_p.
  bool BackwardSolvePart(const Eigen::MatrixXd& x_top, Part* part, Eigen::MatrixXd* X);

  std::array<Part, 2> parts_;
  std::vector<int> top_rows_, top_positions_;
  // K_TT's lower entries: top_entries_[k] = (i, j) in T, from K's entry top_sources_[k].
  std::vector<std::array<int, 2>> top_entries_;
  std::vector<int> top_sources_;
  Eigen::LLT<Eigen::MatrixXd, Eigen::Lower> schur_;
  bool factorized_ = false;
};

}  // namespace symmat

#endif  // SYMMAT_INTERNAL_TWO_PART_CHOLESKY_H_
