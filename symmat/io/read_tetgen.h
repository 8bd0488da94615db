// Reader for TetGen meshes: a .node file (points) and a .ele file (tetrahedra) sharing a name
// stem, as written by `tetgen -p`. Point numbering may start at 0 or 1 (detected from the first
// point of the .node file, as TetGen does) and must be consecutive, so nodes keep the file order.
// Point attributes, boundary markers and tetrahedron attributes are read past and ignored.
#ifndef SYMMAT_IO_READ_TETGEN_H_
#define SYMMAT_IO_READ_TETGEN_H_

#include <string>
#include <vector>

#include "symmat/mesh/tet_mesh.h"

namespace symmat {

// Parses the contents of a .node and a .ele file. node_name, ele_name: the names used in
// messages. On success fills *mesh (not yet validated: see ValidateMesh()) and may append notes
// to *notes (which may be null). On failure returns false and sets *error to
// "name:line: what is wrong".
bool ParseTetgen(const std::string& node_bytes, const std::string& node_name,
                 const std::string& ele_bytes, const std::string& ele_name, TetMesh* mesh,
                 std::vector<std::string>* notes, std::string* error);

// Reads `stem.node` and `stem.ele`. path: the stem, or the path of either file.
bool ReadTetgen(const std::string& path, TetMesh* mesh, std::vector<std::string>* notes,
                std::string* error);

}  // namespace symmat

#endif  // SYMMAT_IO_READ_TETGEN_H_
