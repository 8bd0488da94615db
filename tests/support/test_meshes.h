// Small meshes built in code for the tests: structured boxes, and meshes made symmetric by
// construction (a half or a sector mesh replicated by the group and its seam nodes merged).
#ifndef SYMMAT_TESTS_SUPPORT_TEST_MESHES_H_
#define SYMMAT_TESTS_SUPPORT_TEST_MESHES_H_

#include <vector>

#include <Eigen/Core>

#include "symmat/mesh/tet_mesh.h"

namespace symmat {
namespace testing {

// A box [lo, hi] split into nx x ny x nz cubes of 6 positively oriented tets each (Kuhn split
// along the main diagonal, so the mesh is not mirror-symmetric).
TetMesh MakeBoxMesh(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, int nx, int ny, int nz);

// The box [-1,1] x [-0.5,0.5]^2 as two structured halves that share no nodes: n_left cubes per
// unit length for x < 0, n_right for x > 0. Every tet of a half has the same volume, so the
// element sizes of the two sides are in the ratio n_right / n_left.
TetMesh TwoStructuredHalves(int n_left, int n_right);

// An affine map x -> A x + b.
struct AffineMap {
  Eigen::Matrix3d A = Eigen::Matrix3d::Identity();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
};

// The union of the images of `piece` under every map (include the identity to keep the piece),
// with nodes closer than `merge_tolerance` merged and tets reoriented positively.
TetMesh ReplicateMesh(const TetMesh& piece, const std::vector<AffineMap>& maps,
                      double merge_tolerance = 1e-9);

// The maps of the mirror about the plane through `point` with normal `normal` (identity first).
std::vector<AffineMap> MirrorMaps(const Eigen::Vector3d& point, const Eigen::Vector3d& normal);

// The n rotations about the axis through `point` (identity first).
std::vector<AffineMap> RotationMaps(const Eigen::Vector3d& point, const Eigen::Vector3d& axis,
                                    int n);

// Moves every node by a seeded random offset of at most `amplitude` in each coordinate.
void JitterNodes(TetMesh* mesh, double amplitude, unsigned seed);

// Signed volume of tet t.
double SignedTetVolume(const TetMesh& mesh, int t);

}  // namespace testing
}  // namespace symmat

#endif  // SYMMAT_TESTS_SUPPORT_TEST_MESHES_H_
