// The boundary of a tetrahedral mesh as a triangle surface: the faces used by exactly one tet,
// oriented so that their normals point out of the mesh. Loads, supports and contact are applied
// on it, and it is what a viewer draws.
#ifndef SYMMAT_MESH_BOUNDARY_SURFACE_H_
#define SYMMAT_MESH_BOUNDARY_SURFACE_H_

#include <Eigen/Core>
#include <vector>

#include "symmat/mesh/tet_mesh.h"

namespace symmat {

struct BoundarySurface {
  // #F by 3 node indices of the boundary triangles; (x1 - x0) x (x2 - x0) points outward.
  Eigen::MatrixX3i F;
  // #F owning tet of each face.
  Eigen::VectorXi face_tet;
  // Sorted unique ids of the nodes on the boundary.
  std::vector<int> nodes;
};

// Faces are listed in the order of their owning tets (and of the face opposite node 0, 1, 2, 3
// within a tet). The orientation is outward when the tets are positively oriented, as they are
// after ValidateMesh(). Faces shared by more than two tets (a non-manifold mesh) are not
// boundary faces.
BoundarySurface ExtractBoundarySurface(const TetMesh& mesh);

}  // namespace symmat

#endif  // SYMMAT_MESH_BOUNDARY_SURFACE_H_
