#include "symmat/internal/cholmod_support.h"

#include <algorithm>

#include <glog/logging.h>
#include <omp.h>

namespace symmat {
namespace internal {
namespace {

// CHOLMOD's error handler has no user pointer: messages go to the sink of the current thread.
thread_local std::string* t_cholmod_messages = nullptr;

}  // namespace

void RecordCholmodMessage(int status, const char* file, int line, const char* message) {
  if (t_cholmod_messages == nullptr) return;
  if (!t_cholmod_messages->empty()) *t_cholmod_messages += "; ";
  *t_cholmod_messages += std::string("CHOLMOD ") + (status < 0 ? "error " : "warning ") +
                         std::to_string(status) + " (" + file + ":" + std::to_string(line) +
                         "): " + message;
}

ScopedMessageSink::ScopedMessageSink(std::string* sink) : previous_(t_cholmod_messages) {
  sink->clear();
  t_cholmod_messages = sink;
}

ScopedMessageSink::~ScopedMessageSink() { t_cholmod_messages = previous_; }

ScopedSerialOpenMp::ScopedSerialOpenMp() : max_active_levels_(omp_get_max_active_levels()) {
  omp_set_max_active_levels(0);
}

ScopedSerialOpenMp::~ScopedSerialOpenMp() { omp_set_max_active_levels(max_active_levels_); }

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

void LowerOfSubmatrix(const Eigen::SparseMatrix<double>& lower, const std::vector<int>& rows,
                      std::vector<int>* outer, std::vector<int>* inner, std::vector<int>* source) {
  const int n = static_cast<int>(lower.rows());
  const int m = static_cast<int>(rows.size());
  std::vector<int> position(n, -1);
  for (int i = 0; i < m; ++i) position[rows[i]] = i;
  struct Entry {
    int col, row, source;
  };
  std::vector<Entry> entries;
  entries.reserve(lower.nonZeros());
  for (int j = 0; j < n; ++j) {
    if (position[j] < 0) continue;
    for (int k = lower.outerIndexPtr()[j]; k < lower.outerIndexPtr()[j + 1]; ++k) {
      const int i = lower.innerIndexPtr()[k];
      if (i < j || position[i] < 0) continue;  // above the diagonal, or outside the submatrix
      const int a = position[i], b = position[j];
      entries.push_back({std::min(a, b), std::max(a, b), k});
    }
  }
  std::sort(entries.begin(), entries.end(), [](const Entry& x, const Entry& y) {
    return x.col != y.col ? x.col < y.col : x.row < y.row;
  });
  outer->assign(m + 1, 0);
  inner->resize(entries.size());
  source->resize(entries.size());
  for (size_t k = 0; k < entries.size(); ++k) {
    ++(*outer)[entries[k].col + 1];
    (*inner)[k] = entries[k].row;
    (*source)[k] = entries[k].source;
  }
  for (int j = 0; j < m; ++j) (*outer)[j + 1] += (*outer)[j];
}

SupernodeTree SupernodeTreeOf(const cholmod_factor& L) {
  CHECK(L.is_super) << "SupernodeTreeOf needs a supernodal factor";
  const int num_supernodes = static_cast<int>(L.nsuper);
  const int* super = static_cast<const int*>(L.super);
  const int* pi = static_cast<const int*>(L.pi);
  const int* rows = static_cast<const int*>(L.s);
  std::vector<int> supernode_of_column(L.n);
  for (int q = 0; q < num_supernodes; ++q) {
    for (int j = super[q]; j < super[q + 1]; ++j) supernode_of_column[j] = q;
  }
  SupernodeTree tree;
  tree.parent.assign(num_supernodes, -1);
  tree.columns.resize(num_supernodes);
  tree.flops.resize(num_supernodes);
  tree.entries.resize(num_supernodes);
  for (int q = 0; q < num_supernodes; ++q) {
    const int k = super[q + 1] - super[q], m = pi[q + 1] - pi[q];
    tree.columns[q] = k;
    const double kd = k, below = m - k;
    tree.flops[q] = kd * kd * kd / 3.0 + below * kd * kd + below * below * kd;
    tree.entries[q] = kd * (kd + 1.0) / 2.0 + below * kd;
    // The parent holds the first row below the supernode's diagonal block.
    if (m > k) tree.parent[q] = supernode_of_column[rows[pi[q] + k]];
  }
  return tree;
}

}  // namespace internal
}  // namespace symmat
