// How differently a mesh resolves the places that the group maps onto each other.
//
// For every node x_n and every non-identity group element g, the local element size at x_n is
// compared with the size at g(x_n): the local size h_n at a node is the cube root of the mean
// volume of its tets, and at an image the interpolation weights of the tet that contains it (or
// of the nearest boundary triangle) average the sizes of that tet's nodes. The contrast of a pair
// is max(h_a / h_b, h_b / h_a). A material can soften one side towards the other, but where a
// part is about one element thick on one side it cannot give it the other side's deformation:
// the 10x-graded cuboid is measured in BUILD_NOTES.md ("The hard case").
#ifndef SYMMAT_SYMMETRY_MESH_SIZE_CONTRAST_H_
#define SYMMAT_SYMMETRY_MESH_SIZE_CONTRAST_H_

#include "symmat/mesh/tet_mesh.h"
#include "symmat/symmetry/point_locator.h"
#include "symmat/symmetry/symmetry_group.h"

namespace symmat {

struct MeshSizeContrast {
  double median = 1;  // over all (node, group element) pairs
  double percentile95 = 1;
  double max = 1;
  int max_node = -1;  // the node of the largest contrast (-1: no pair)
};

// Nodes that no tet uses are skipped.
MeshSizeContrast MeasureMeshSizeContrast(const TetMesh& mesh, const PointLocator& locator,
                                         const SymmetryGroup& group);

}  // namespace symmat

#endif  // SYMMAT_SYMMETRY_MESH_SIZE_CONTRAST_H_
