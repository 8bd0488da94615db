// Reader for Gmsh meshes (.msh), versions 2.2 and 4.1, ASCII and binary. Gmsh is the mesher most
// users of symmat have at hand; this reader keeps only what symmat computes on, the linear
// tetrahedra (element type 4) and the nodes, and notes every other element type it skips
// (surface triangles, lines and points of the physical groups, higher-order elements).
//
// Nodes keep the order in which they appear in the file: node tags, which may have gaps or be
// unordered, map to 0-based indices 0, 1, 2, ... in file order. Binary files may be of either
// byte order (detected from the int 1 in $MeshFormat). Sections other than $MeshFormat, $Nodes
// and $Elements ($PhysicalNames, $Entities, $Periodic, data sections) are skipped.
#ifndef SYMMAT_IO_READ_GMSH_H_
#define SYMMAT_IO_READ_GMSH_H_

#include <string>
#include <vector>

#include "symmat/mesh/tet_mesh.h"

namespace symmat {

// Parses the contents of a .msh file. source_name: the name used in messages. On success fills
// *mesh (not yet validated: see ValidateMesh()) and appends notes such as "skipped 120 elements
// of type 2 (triangle)" to *notes (which may be null). On failure returns false and sets *error
// to "source:line: what is wrong" (for a binary part, "source: byte offset N: what is wrong").
bool ParseGmshMsh(const std::string& bytes, const std::string& source_name, TetMesh* mesh,
                  std::vector<std::string>* notes, std::string* error);

// Reads the .msh file at `path` with ParseGmshMsh().
bool ReadGmshMsh(const std::string& path, TetMesh* mesh, std::vector<std::string>* notes,
                 std::string* error);

}  // namespace symmat

#endif  // SYMMAT_IO_READ_GMSH_H_
