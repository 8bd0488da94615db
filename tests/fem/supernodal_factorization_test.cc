// The numeric supernodal factorization of our own against CHOLMOD's, on the same symbolic
// analysis: stiffness matrices of a jittered bar in the natural order (a band) and in METIS's
// order (a tree), with supernodes as CHOLMOD relaxes them by default, unrelaxed and relaxed
// much further.
#include "symmat/internal/supernodal_factorization.h"

#include <glog/logging.h>
#include <gtest/gtest.h>

#include <array>
#include <cstring>
#include <string>
#include <vector>

#include "symmat/internal/cholmod_support.h"
#include "tests/support/test_meshes.h"
#include "tests/support/test_stiffness.h"

namespace symmat {
namespace {

using internal::SupernodalFactorization;

// The lower triangle of K(s) of a jittered bar fixed at x = 0, for random element scales s.
Eigen::SparseMatrix<double> BarStiffness(unsigned seed) {
  TetMesh mesh = testing::MakeBoxMesh({0, 0, 0}, {4, 1, 1}, 12, 3, 3);
  testing::JitterNodes(&mesh, 0.03, 7);
  return testing::RandomlyScaledStiffness(mesh, "box:-1,-1,-1,0.05,2,2", seed);
}

// tril(P K P^T) for an order P (perm[i]: the row of K that is row i), in compressed columns.
struct Permuted {
  std::vector<int> outer, inner, source;
  std::vector<double> values;
  void SetValues(const Eigen::SparseMatrix<double>& K) {
    values.resize(source.size());
    for (size_t k = 0; k < source.size(); ++k) values[k] = K.valuePtr()[source[k]];
  }
  cholmod_sparse View() {
    return internal::ViewLower(static_cast<int>(outer.size()) - 1, outer.data(), inner.data(),
                               values.data());
  }
};

// One CHOLMOD workspace analyzing its matrix in its natural order, supernodal, LL'.
class Cholmod {
 public:
  explicit Cholmod(const std::array<int, 3>& nrelax) {
    cholmod_start(&common_);
    common_.print = 0;
    common_.supernodal = CHOLMOD_SUPERNODAL;
    common_.final_ll = 1;
    common_.quick_return_if_not_posdef = 1;
    common_.nmethods = 1;
    common_.method[0].ordering = CHOLMOD_NATURAL;
    common_.postorder = 0;
    for (int k = 0; k < 3; ++k) common_.nrelax[k] = nrelax[k];
  }
  ~Cholmod() { cholmod_finish(&common_); }
  cholmod_factor* Analyze(cholmod_sparse* A) {
    cholmod_factor* L = cholmod_analyze(A, &common_);
    CHECK(L != nullptr && L->is_super);
    return L;
  }
  void Free(cholmod_factor* L) { cholmod_free_factor(&L, &common_); }
  cholmod_common* common() { return &common_; }

 private:
  cholmod_common common_;
};

// The METIS order of K (CHOLMOD's), or the natural one.
std::vector<int> Order(const Eigen::SparseMatrix<double>& K, bool metis) {
  std::vector<int> perm(K.rows());
  for (int i = 0; i < K.rows(); ++i) perm[i] = i;
  if (!metis) return perm;
  cholmod_common c;
  cholmod_start(&c);
  c.print = 0;
  c.nmethods = 1;
  c.method[0].ordering = CHOLMOD_METIS;
  cholmod_sparse A = internal::ViewLower(K);
  cholmod_factor* L = cholmod_analyze(&A, &c);
  CHECK(L != nullptr);
  std::memcpy(perm.data(), L->Perm, perm.size() * sizeof(int));
  cholmod_free_factor(&L, &c);
  cholmod_finish(&c);
  return perm;
}

Permuted PermutedLower(const Eigen::SparseMatrix<double>& K, const std::vector<int>& perm) {
  Permuted P;
  internal::LowerOfSubmatrix(K, perm, &P.outer, &P.inner, &P.source);
  P.SetValues(K);
  return P;
}

void ExpectSameValues(const cholmod_factor& ours, const cholmod_factor& cholmods) {
  ASSERT_EQ(ours.xsize, cholmods.xsize);
  const double* a = static_cast<const double*>(ours.x);
  const double* b = static_cast<const double*>(cholmods.x);
  int differing = 0;
  for (size_t k = 0; k < ours.xsize; ++k) differing += a[k] != b[k];
  EXPECT_EQ(differing, 0) << "of " << ours.xsize << " values";
}

const std::array<int, 3> kRelaxations[] = {{4, 16, 48}, {0, 0, 0}, {64, 128, 256}};

TEST(SupernodalFactorization, GivesCholmodsFactorToTheLastBit) {
  const Eigen::SparseMatrix<double> K = BarStiffness(1);
  for (const bool metis : {false, true}) {
    Permuted A = PermutedLower(K, Order(K, metis));
    for (const std::array<int, 3>& nrelax : kRelaxations) {
      SCOPED_TRACE(std::string(metis ? "METIS" : "natural") + " order, nrelax " +
                   std::to_string(nrelax[0]) + "," + std::to_string(nrelax[1]) + "," +
                   std::to_string(nrelax[2]));
      Cholmod cholmod(nrelax);
      cholmod_sparse view = A.View();
      cholmod_factor* reference = cholmod.Analyze(&view);
      ASSERT_TRUE(cholmod_factorize(&view, reference, cholmod.common()));
      ASSERT_EQ(reference->minor, reference->n);
      cholmod_factor* L = cholmod.Analyze(&view);
      SupernodalFactorization factorization;
      ASSERT_TRUE(factorization.Prepare(L, cholmod.common()));
      EXPECT_EQ(factorization.Factorize(view, L), -1);
      EXPECT_EQ(L->minor, L->n);
      ASSERT_EQ(L->nsuper, reference->nsuper);
      ExpectSameValues(*L, *reference);
      cholmod.Free(L);
      cholmod.Free(reference);
    }
  }
}

TEST(SupernodalFactorization, FactorsNewValuesOfThePatternAgainOnTheSameWorkspace) {
  const Eigen::SparseMatrix<double> K1 = BarStiffness(1), K2 = BarStiffness(2);
  const std::vector<int> perm = Order(K1, /*metis=*/true);
  Permuted A = PermutedLower(K1, perm);
  Cholmod cholmod(kRelaxations[0]);
  cholmod_sparse view = A.View();
  cholmod_factor* L = cholmod.Analyze(&view);
  SupernodalFactorization factorization;
  ASSERT_TRUE(factorization.Prepare(L, cholmod.common()));
  ASSERT_EQ(factorization.Factorize(view, L), -1);
  A.SetValues(K2);
  ASSERT_EQ(factorization.Factorize(view, L), -1);
  cholmod_factor* reference = cholmod.Analyze(&view);
  ASSERT_TRUE(cholmod_factorize(&view, reference, cholmod.common()));
  ExpectSameValues(*L, *reference);
  cholmod.Free(L);
  cholmod.Free(reference);
}

TEST(SupernodalFactorization, ReportsTheColumnWhereCholmodBreaksDownAndRecovers) {
  const Eigen::SparseMatrix<double> K = BarStiffness(3);
  for (const bool metis : {false, true}) {
    Permuted A = PermutedLower(K, Order(K, metis));
    Cholmod cholmod(kRelaxations[0]);
    cholmod_sparse view = A.View();
    cholmod_factor* L = cholmod.Analyze(&view);
    SupernodalFactorization factorization;
    ASSERT_TRUE(factorization.Prepare(L, cholmod.common()));
    // Negate a diagonal entry in the middle of the order: the matrix is indefinite there.
    const int column = static_cast<int>(L->n) / 2;
    const int diagonal = A.outer[column];  // the rows of each column are sorted
    ASSERT_EQ(A.inner[diagonal], column);
    A.values[diagonal] = -A.values[diagonal];
    cholmod_factor* reference = cholmod.Analyze(&view);
    cholmod_factorize(&view, reference, cholmod.common());
    ASSERT_LT(reference->minor, reference->n);
    const int breakdown = factorization.Factorize(view, L);
    EXPECT_EQ(breakdown, static_cast<int>(reference->minor)) << (metis ? "METIS" : "natural");
    EXPECT_EQ(L->minor, reference->minor);
    // Its pivots before that column are the positive definite matrix's.
    EXPECT_EQ(breakdown, column);

    A.values[diagonal] = -A.values[diagonal];
    EXPECT_EQ(factorization.Factorize(view, L), -1);
    EXPECT_EQ(L->minor, L->n);
    cholmod.Free(L);
    cholmod.Free(reference);
  }
}

}  // namespace
}  // namespace symmat
