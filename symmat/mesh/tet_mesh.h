// A linear tetrahedral mesh: the one geometry type every module of symmat shares.
//
// Nodes keep the order of the input file, so every per-node array (displacements, mass scales,
// deviations) written back out lines up with the user's own node numbering. Elements keep the
// input order too; after ValidateMesh() each tet is positively oriented (det[x1-x0, x2-x0,
// x3-x0] > 0).
#ifndef SYMMAT_MESH_TET_MESH_H_
#define SYMMAT_MESH_TET_MESH_H_

#include <Eigen/Core>

namespace symmat {

struct TetMesh {
  // #V by 3 node positions.
  Eigen::MatrixX3d V;
  // #T by 4 node indices into V (0-based).
  Eigen::MatrixX4i T;

  int num_nodes() const { return static_cast<int>(V.rows()); }
  int num_tets() const { return static_cast<int>(T.rows()); }
};

}  // namespace symmat

#endif  // SYMMAT_MESH_TET_MESH_H_
