// What SparseCholesky and TwoPartCholesky share around CHOLMOD: its messages collected per
// thread, its OpenMP regions kept serial, and views of Eigen data as CHOLMOD matrices.
#ifndef SYMMAT_INTERNAL_CHOLMOD_SUPPORT_H_
#define SYMMAT_INTERNAL_CHOLMOD_SUPPORT_H_

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <string>
#include <vector>

#include <cholmod.h>

#include "symmat/fem/supernode_tree_split.h"

namespace symmat {
namespace internal {

// CHOLMOD's error handler (set it as Common->error_handler): appends the message to the sink
// the current thread's ScopedMessageSink installed, if any.
void RecordCholmodMessage(int status, const char* file, int line, const char* message);

// For its lifetime, CHOLMOD's messages on this thread go to *sink (cleared first).
class ScopedMessageSink {
 public:
  explicit ScopedMessageSink(std::string* sink);
  ~ScopedMessageSink();
  ScopedMessageSink(const ScopedMessageSink&) = delete;
  ScopedMessageSink& operator=(const ScopedMessageSink&) = delete;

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
// libgomp) and is restored after. (Supernodal factors are now computed without CHOLMOD's
// numeric factorization, SupernodalFactorization; the scope still covers the simplicial one,
// CHOLMOD's other calls and Eigen's products on the threads of a two-part factorization.)
class ScopedSerialOpenMp {
 public:
  ScopedSerialOpenMp();
  ~ScopedSerialOpenMp();
  ScopedSerialOpenMp(const ScopedSerialOpenMp&) = delete;
  ScopedSerialOpenMp& operator=(const ScopedSerialOpenMp&) = delete;

 private:
  int max_active_levels_;
};

// A view of a lower triangle in compressed columns; CHOLMOD does not write to an input matrix.
cholmod_sparse ViewLower(int n, const int* outer, const int* inner, const double* values);
// The same for a square compressed Eigen matrix (CHECKs both).
cholmod_sparse ViewLower(const Eigen::SparseMatrix<double>& lower);

// A view of columns [first, first + count) of B.
cholmod_dense ViewColumns(const Eigen::MatrixXd& B, Eigen::Index first, Eigen::Index count);

// The lower triangle of A = K(rows, rows) (row i of A is row rows[i] of K; rows holds distinct
// indices of K, any number of them) in compressed columns with sorted rows, from the lower
// triangle of K (entries above its diagonal are ignored), and for each entry of A the index of
// the entry of lower it comes from: A's values are lower.valuePtr()[source[k]].
void LowerOfSubmatrix(const Eigen::SparseMatrix<double>& lower, const std::vector<int>& rows,
                      std::vector<int>* outer, std::vector<int>* inner, std::vector<int>* source);

// The supernodal elimination tree of a supernodal (symbolic or numeric) factor. A supernode of k
// columns and m rows (its own k included) costs k^3 / 3 for its diagonal block, (m - k) k^2 for
// the rows below it and (m - k)^2 k for its updates to its ancestors; it holds k (k + 1) / 2 +
// (m - k) k entries of L.
SupernodeTree SupernodeTreeOf(const cholmod_factor& L);

}  // namespace internal
}  // namespace symmat

#endif  // SYMMAT_INTERNAL_CHOLMOD_SUPPORT_H_
