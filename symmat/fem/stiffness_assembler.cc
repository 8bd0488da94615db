#include "symmat/fem/stiffness_assembler.h"

#include <glog/logging.h>

#include <algorithm>
#include <cstring>

#include "symmat/fem/element_stiffness.h"
#include "symmat/fem/tet_geometry.h"

namespace symmat {
namespace {

// Local entry l of the lower triangle, in the fixed order (p, q) = (0,0), (1,0), (1,1), (2,0)...
struct LocalEntry {
  int p, q;
};

std::array<LocalEntry, 78> MakeLocalEntries() {
  std::array<LocalEntry, 78> entries;
  int l = 0;
  for (int p = 0; p < 12; ++p) {
    for (int q = 0; q <= p; ++q) entries[l++] = {p, q};
  }
  return entries;
}

const std::array<LocalEntry, 78>& LocalEntries() {
  static const std::array<LocalEntry, 78> entries = MakeLocalEntries();
  return entries;
}

}  // namespace

StiffnessAssembler::StiffnessAssembler(const TetMesh& mesh, const DofMap& dofs,
                                       double youngs_modulus, double poisson_ratio)
    : dofs_(dofs), youngs_modulus_(youngs_modulus), poisson_ratio_(poisson_ratio) {
  CHECK_EQ(dofs_.num_full(), 3 * mesh.num_nodes());
  const int num_tets = mesh.num_tets();
  element_stiffness_.resize(num_tets);
#pragma omp parallel for schedule(static)
  for (int e = 0; e < num_tets; ++e) {
    element_stiffness_[e] = ElementStiffness(TetCorners(mesh, e), youngs_modulus, poisson_ratio);
  }
  lower_entries_.resize(static_cast<size_t>(num_tets) * kLocalEntries);
#pragma omp parallel for schedule(static)
  for (int e = 0; e < num_tets; ++e) {
    for (int l = 0; l < kLocalEntries; ++l) {
      const LocalEntry& entry = LocalEntries()[l];
      lower_entries_[static_cast<size_t>(e) * kLocalEntries + l] =
          element_stiffness_[e](entry.p, entry.q);
    }
  }

  // Free dofs of every tet in local order (-1 where fixed).
  std::vector<std::array<int, 12>> element_dofs(num_tets);
  for (int e = 0; e < num_tets; ++e) {
    for (int a = 0; a < 4; ++a) {
      const int node = mesh.T(e, a);
      CHECK_GE(node, 0);
      CHECK_LT(node, mesh.num_nodes());
      for (int c = 0; c < 3; ++c) element_dofs[e][3 * a + c] = dofs_.full_to_free[3 * node + c];
    }
  }

  // Rows of each column: the diagonal, then every coupling row >= col, sorted and unique.
  const int n = dofs_.num_free();
  std::vector<std::vector<int>> column_rows(n);
  for (int j = 0; j < n; ++j) column_rows[j].push_back(j);
  for (int e = 0; e < num_tets; ++e) {
    for (const LocalEntry& entry : LocalEntries()) {
      int i = element_dofs[e][entry.p], j = element_dofs[e][entry.q];
      if (i < 0 || j < 0) continue;
      if (i < j) std::swap(i, j);
      column_rows[j].push_back(i);
    }
  }
  pattern_outer_.assign(n + 1, 0);
  for (int j = 0; j < n; ++j) {
    std::vector<int>& rows = column_rows[j];
    std::sort(rows.begin(), rows.end());
    rows.erase(std::unique(rows.begin(), rows.end()), rows.end());
    pattern_outer_[j + 1] = pattern_outer_[j] + static_cast<int>(rows.size());
  }
  pattern_inner_.reserve(pattern_outer_[n]);
  for (int j = 0; j < n; ++j) {
    pattern_inner_.insert(pattern_inner_.end(), column_rows[j].begin(), column_rows[j].end());
    std::vector<int>().swap(column_rows[j]);
  }

  scatter_.resize(num_tets);
#pragma omp parallel for schedule(static)
  for (int e = 0; e < num_tets; ++e) {
    for (int l = 0; l < kLocalEntries; ++l) {
      const LocalEntry& entry = LocalEntries()[l];
      int i = element_dofs[e][entry.p], j = element_dofs[e][entry.q];
      if (i < 0 || j < 0) {
        scatter_[e][l] = -1;
        continue;
      }
      if (i < j) std::swap(i, j);
      const auto begin = pattern_inner_.begin() + pattern_outer_[j];
      const auto end = pattern_inner_.begin() + pattern_outer_[j + 1];
      scatter_[e][l] = static_cast<int>(std::lower_bound(begin, end, i) - pattern_inner_.begin());
    }
  }
}

bool StiffnessAssembler::HasPattern(const Eigen::SparseMatrix<double>& K) const {
  const int n = num_free();
  return K.rows() == n && K.cols() == n && K.isCompressed() && K.nonZeros() == num_nonzeros() &&
         std::memcmp(K.outerIndexPtr(), pattern_outer_.data(), sizeof(int) * (n + 1)) == 0 &&
         std::memcmp(K.innerIndexPtr(), pattern_inner_.data(), sizeof(int) * num_nonzeros()) == 0;
}

void StiffnessAssembler::Assemble(const Eigen::VectorXd& s, Eigen::SparseMatrix<double>* K) const {
  CHECK(K != nullptr);
  CHECK_EQ(s.size(), num_tets());
  if (!HasPattern(*K)) {
    const int n = num_free();
    K->resize(n, n);
    K->resizeNonZeros(num_nonzeros());
    std::copy(pattern_outer_.begin(), pattern_outer_.end(), K->outerIndexPtr());
    std::copy(pattern_inner_.begin(), pattern_inner_.end(), K->innerIndexPtr());
  }
  double* values = K->valuePtr();
  if (constant_values_.empty()) {
    std::fill(values, values + num_nonzeros(), 0.0);
  } else {
    std::copy(constant_values_.begin(), constant_values_.end(), values);
  }
  for (int e = 0; e < num_tets(); ++e) {
    const double s_e = s[e];
    const double* K_e = &lower_entries_[static_cast<size_t>(e) * kLocalEntries];
    const std::array<int, kLocalEntries>& scatter = scatter_[e];
    for (int l = 0; l < kLocalEntries; ++l) {
      if (scatter[l] >= 0) values[scatter[l]] += s_e * K_e[l];
    }
  }
}

void StiffnessAssembler::SetConstantTerm(const std::vector<Eigen::Triplet<double>>& lower_entries) {
  constant_values_.assign(num_nonzeros(), 0.0);
  for (const Eigen::Triplet<double>& t : lower_entries) {
    const int i = t.row(), j = t.col();
    CHECK(j >= 0 && j <= i && i < num_free()) << "constant term entry (" << i << ", " << j << ")";
    const auto begin = pattern_inner_.begin() + pattern_outer_[j];
    const auto end = pattern_inner_.begin() + pattern_outer_[j + 1];
    const auto at = std::lower_bound(begin, end, i);
    CHECK(at != end && *at == i) << "constant term entry (" << i << ", " << j
                                 << ") is outside the pattern of K";
    constant_values_[at - pattern_inner_.begin()] += t.value();
  }
  constant_entries_ = lower_entries;
  if (lower_entries.empty()) constant_values_.clear();
}

void StiffnessAssembler::MultiplyConstantTerm(const Eigen::VectorXd& x_full,
                                              Eigen::VectorXd* y_full) const {
  CHECK_EQ(x_full.size(), dofs_.num_full());
  CHECK_EQ(y_full->size(), dofs_.num_full());
  for (const Eigen::Triplet<double>& t : constant_entries_) {
    const int i = dofs_.free_to_full[t.row()], j = dofs_.free_to_full[t.col()];
    (*y_full)[i] += t.value() * x_full[j];
    if (i != j) (*y_full)[j] += t.value() * x_full[i];
  }
}

void StiffnessAssembler::AddDiagonal(const Eigen::VectorXd& d_free,
                                     Eigen::SparseMatrix<double>* K) const {
  CHECK(K != nullptr);
  CHECK_EQ(d_free.size(), num_free());
  CHECK(HasPattern(*K)) << "AddDiagonal needs a matrix produced by Assemble()";
  // The diagonal is the first entry of every column of the lower triangle.
  for (int j = 0; j < num_free(); ++j) K->valuePtr()[pattern_outer_[j]] += d_free[j];
}

const Eigen::Matrix<double, 12, 12>& StiffnessAssembler::element_stiffness(int e) const {
  CHECK_GE(e, 0);
  CHECK_LT(e, num_tets());
  return element_stiffness_[e];
}

}  // namespace symmat
