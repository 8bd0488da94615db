// Per-node and per-element measures of a tet mesh: element volumes, lumped nodal volumes and
// masses (METHOD.md sections 2 and 7), and the barycentric-dual boundary areas that weight the
// asymmetry samples and discretize tractions (METHOD.md sections 3 and 8).
//
// Lumping gives each node a quarter of the volume of every tet around it, and each boundary node
// a third of the area of every boundary triangle around it; the weights therefore sum to the
// mesh volume and to the boundary area (up to rounding).
#ifndef SYMMAT_FEM_NODAL_WEIGHTS_H_
#define SYMMAT_FEM_NODAL_WEIGHTS_H_

#include <Eigen/Core>

#include "symmat/mesh/tet_mesh.h"

namespace symmat {

// #T absolute tet volumes (length^3).
Eigen::VectorXd TetVolumes(const TetMesh& mesh);

// #V lumped nodal volumes V_n: a quarter of the volume of each adjacent tet (length^3).
Eigen::VectorXd NodalVolumes(const TetMesh& mesh);

// #V lumped masses m_n = density V_n (density in mass / length^3; density > 0).
Eigen::VectorXd LumpedMass(const TetMesh& mesh, double density);

// #V boundary areas A_n: a third of the area of each adjacent triangle of boundary_triangles
// (#F x 3 node indices into mesh.V, any orientation); zero for nodes on no triangle (length^2).
Eigen::VectorXd BoundaryNodeAreas(const TetMesh& mesh, const Eigen::MatrixX3i& boundary_triangles);

}  // namespace symmat

#endif  // SYMMAT_FEM_NODAL_WEIGHTS_H_
