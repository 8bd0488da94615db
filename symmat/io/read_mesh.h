// The one call that turns a mesh file into a validated TetMesh: it picks the reader from the
// file extension and then runs ValidateMesh(), so every entry point of symmat (examples, scenes,
// tests) accepts the same formats and gets the same checks.
#ifndef SYMMAT_IO_READ_MESH_H_
#define SYMMAT_IO_READ_MESH_H_

#include <string>
#include <vector>

#include "symmat/mesh/tet_mesh.h"

namespace symmat {

// Reads `path` by its extension (case-insensitive): .msh (Gmsh 2.2 / 4.1), .node or .ele
// (TetGen; both files are read), .mesh (Medit), .vtu (VTK XML; fields are dropped). Then
// validates the mesh, reorienting inverted tets. Reader notes and validation warnings are
// appended to *notes (which may be null). On failure returns false and sets *error to a message
// naming the file and the line, node or element at fault.
bool ReadMesh(const std::string& path, TetMesh* mesh, std::vector<std::string>* notes,
              std::string* error);

}  // namespace symmat

#endif  // SYMMAT_IO_READ_MESH_H_
