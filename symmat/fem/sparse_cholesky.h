// Sparse Cholesky factorization K = L L^T of a symmetric positive definite matrix given by its
// lower triangle, through CHOLMOD: the solver behind every K(s) u = f of the optimizer (METHOD.md
// sections 6 and 10).
//
// Use it as the optimizer does: Analyze() once for the sparsity pattern (fill-reducing ordering
// and symbolic factorization), then Factorize() for every new set of values with that same
// pattern, then Solve() for all right-hand sides at once. The defaults are the measured choices
// of METHOD.md section 10: METIS ordering forced (CHOLMOD's own choice is AMD up to about 20k
// tets, with 1.2-2.4x more fill and flops), supernodal forced, supernode merging nrelax =
// 16, 64, 128. The speed depends on the BLAS that libcholmod resolves to (OpenBLAS expected).
//
// Analyze() keeps the pattern of tril(P K P^T) for the fill-reducing P it found and factors that
// matrix in its natural order; Factorize() copies K's values into it (one pass over nnz(K)) and
// Solve() permutes the right-hand sides and solutions. Handed K and P, cholmod_factorize would
// build tril(P K P^T) by two transposes at every call (BUILD_NOTES.md, "OpenMP inside CHOLMOD",
// for what this and CHOLMOD's serial OpenMP regions save). A supernodal factor's values are
// computed by internal::SupernodalFactorization, CHOLMOD's algorithm without its OpenMP regions
// (the same factor to the last bit); the symbolic analysis and the solves are CHOLMOD's. Only
// the lower triangle of K is used.
// Where the elimination tree of that order splits below a small top set into two parts of
// similar work (most meshes of parts with a narrow middle or several arms; a part clamped in the
// middle falls apart into two), Analyze() hands the matrix to TwoPartCholesky instead, which
// factors and solves the two parts on two threads at once (BUILD_NOTES.md, "A factorization in
// two parts": 1.5-1.6x faster factorizations at 12k tets, 1.6-1.8x at 100k).
// CHOLMOD prints nothing: its errors and warnings are collected and returned in the error
// string. Each instance has its own cholmod_common; an instance is not thread-safe (Solve()
// updates CHOLMOD's workspace), use one per thread.
#ifndef SYMMAT_FEM_SPARSE_CHOLESKY_H_
#define SYMMAT_FEM_SPARSE_CHOLESKY_H_

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <array>
#include <cstdint>
#include <memory>
#include <string>

namespace symmat {

class SparseCholesky {
 public:
  struct Options {
    // Force METIS nested dissection; false leaves the ordering to CHOLMOD (AMD, maybe METIS).
    bool use_metis = true;
    // Force a supernodal factorization; false forces a simplicial one.
    bool supernodal = true;
    // CHOLMOD's Common->nrelax: supernode sizes below which supernodes are merged (also in the
    // two parts' factors).
    std::array<int, 3> nrelax = {16, 64, 128};
    // Where the elimination tree of the supernodal METIS factorization splits below a small top
    // set, and the split is modeled to save at least 5% of the time of a factorization and of
    // two_part_solve_columns right-hand sides solved with it (SplitSupernodeTree; the
    // optimizer solves about 40 forces and 40 adjoints per factorization), factor and solve its
    // two parts on two threads at once (TwoPartCholesky; BUILD_NOTES.md, "A factorization in two
    // parts"), for factorizations of at least min_flops_for_two_parts (CHOLMOD's count).
    bool two_parts = true;
    double two_part_solve_columns = 80;
    double min_flops_for_two_parts = 1e6;
  };

  SparseCholesky();
  explicit SparseCholesky(const Options& options);
  ~SparseCholesky();
  SparseCholesky(const SparseCholesky&) = delete;
  SparseCholesky& operator=(const SparseCholesky&) = delete;

  // Symbolic analysis of the pattern of lower (n x n, compressed, column-major; entries above
  // the diagonal are ignored): the fill-reducing order P from a CHOLMOD analysis of K, then the
  // symbolic factorization of tril(P K P^T) in its natural order. Discards any previous
  // factorization. Returns false with *error if CHOLMOD fails (out of memory, ordering not
  // available).
  bool Analyze(const Eigen::SparseMatrix<double>& lower, std::string* error);

  // Numeric factorization of lower, which must have the analyzed pattern. Returns false with
  // *error naming the column where it broke down if the matrix is not positive definite; the
  // instance then holds no usable factorization until a later Factorize() succeeds.
  bool Factorize(const Eigen::SparseMatrix<double>& lower, std::string* error);

  // X = K^{-1} B for n x k right-hand sides. In two parts, each part's forward and backward
  // solves run on a thread of their own; in one, from 16 columns on, the two halves of B do. With
  // one thread available they run one after the other, with the same result. Needs a successful
  // Factorize().
  bool Solve(const Eigen::MatrixXd& B, Eigen::MatrixXd* X, std::string* error) const;

  // BX <- K^{-1} BX.
  bool SolveInPlace(Eigen::MatrixXd* BX, std::string* error) const;

  // n, or -1 before Analyze().
  int num_rows() const;
  // nnz(L) and the flop count of one numeric factorization, from the symbolic analysis.
  int64_t factor_nnz() const;
  double factor_flops() const;
  // The fill-reducing ordering the analysis used: "METIS", "AMD", "NESDIS", "natural", ...
  // ("none" before Analyze()).
  std::string ordering() const;
  // Whether Analyze() chose the factorization in two parts.
  bool factors_in_two_parts() const;
  // Whether the last Factorize() succeeded.
  bool is_factorized() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace symmat

#endif  // SYMMAT_FEM_SPARSE_CHOLESKY_H_
