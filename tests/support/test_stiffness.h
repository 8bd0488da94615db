// Stiffness matrices for the tests of the sparse Cholesky factorizations.
#ifndef SYMMAT_TESTS_SUPPORT_TEST_STIFFNESS_H_
#define SYMMAT_TESTS_SUPPORT_TEST_STIFFNESS_H_

#include <string>

#include <Eigen/SparseCore>

#include "symmat/mesh/tet_mesh.h"

namespace symmat {
namespace testing {

// The lower triangle of K(s) of mesh (E = 1e4, nu = 0.3) with the nodes in the regions `fixed`
// (ParseFixedRegions' syntax) clamped, for element scales s drawn uniformly in [0.01, 1] from
// std::rand seeded with `seed`.
Eigen::SparseMatrix<double> RandomlyScaledStiffness(const TetMesh& mesh, const std::string& fixed,
                                                    unsigned seed);

}  // namespace testing
}  // namespace symmat

#endif  // SYMMAT_TESTS_SUPPORT_TEST_STIFFNESS_H_
