// Checks a tetrahedral mesh before anything computes on it, and fixes the one defect that has a
// unique fix: inverted tets are reoriented. Everything else that would make the FEM meaningless
// (no tets, non-finite coordinates, indices out of range, a node repeated in a tet, a tet of zero
// volume) is an error naming the node or element. Duplicate and unreferenced nodes are only
// reported: removing or merging them would renumber the nodes, and every per-node output is
// compared node by node with the input.
#ifndef SYMMAT_MESH_VALIDATE_MESH_H_
#define SYMMAT_MESH_VALIDATE_MESH_H_

#include <string>
#include <vector>

#include "symmat/mesh/tet_mesh.h"

namespace symmat {

struct MeshValidationReport {
  // Human-readable warnings, each starting with the source name.
  std::vector<std::string> warnings;
  // Tets whose node order was changed to make them positively oriented.
  int num_reoriented = 0;
  // Nodes that coincide (within 1e-12 of the bounding-box diagonal) with a lower-numbered node.
  int num_duplicate_nodes = 0;
  // Nodes not used by any tet.
  int num_unreferenced_nodes = 0;
};

// Validates *mesh in place. source_name: the file (or other origin) used in messages. Node and
// element numbers in messages are 0-based indices into mesh->V and mesh->T.
//
// A tet is degenerate when |6 vol| <= 1e-12 * (longest edge)^3. A tet with negative volume has
// its nodes 2 and 3 swapped. On an error returns false, sets *error, and leaves *mesh unchanged;
// otherwise fills *report (which is reset first) and returns true.
bool ValidateMesh(const std::string& source_name, TetMesh* mesh, MeshValidationReport* report,
                  std::string* error);

}  // namespace symmat

#endif  // SYMMAT_MESH_VALIDATE_MESH_H_
