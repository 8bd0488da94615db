// Geometry of one linear tetrahedron: signed volume, gradients of the barycentric (P1 shape)
// functions, and the gather of a tet's corner positions from a mesh.
//
// These are the building blocks of the element stiffness K_e (METHOD.md section 2), the lumped
// nodal volumes and the point location of the asymmetry operator. Corners are passed as a 4x3
// matrix whose row i is the position of local node i.
#ifndef SYMMAT_FEM_TET_GEOMETRY_H_
#define SYMMAT_FEM_TET_GEOMETRY_H_

#include <Eigen/Core>

#include "symmat/mesh/tet_mesh.h"

namespace symmat {

// Signed volume det[x1 - x0, x2 - x0, x3 - x0] / 6 of the tet with corners X (row i = x_i, in
// length units). Positive for a positively oriented tet.
double TetVolume(const Eigen::Matrix<double, 4, 3>& X);

// Gradients of the four barycentric functions lambda_0..lambda_3 of the tet with corners X:
// row i is grad lambda_i (units 1/length). The rows sum to zero. Valid for either orientation;
// CHECK-fails on a tet of exactly zero volume.
Eigen::Matrix<double, 4, 3> TetShapeGradients(const Eigen::Matrix<double, 4, 3>& X);

// The corners of tet t of mesh: row i is mesh.V.row(mesh.T(t, i)). 0 <= t < mesh.num_tets().
Eigen::Matrix<double, 4, 3> TetCorners(const TetMesh& mesh, int t);

}  // namespace symmat

#endif  // SYMMAT_FEM_TET_GEOMETRY_H_
