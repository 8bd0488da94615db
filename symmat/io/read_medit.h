// Reader for Medit meshes (.mesh, ASCII), the format of MMG, TetGen's -g output and many
// research codes. It keeps the Vertices and Tetrahedra sections (1-based indices, reference
// numbers ignored) and skips the other sections it knows (Triangles, Edges, Corners, Normals,
// ...), noting each one skipped.
#ifndef SYMMAT_IO_READ_MEDIT_H_
#define SYMMAT_IO_READ_MEDIT_H_

#include <string>
#include <vector>

#include "symmat/mesh/tet_mesh.h"

namespace symmat {

// Parses the contents of a .mesh file. source_name: the name used in messages. On success fills
// *mesh (not yet validated: see ValidateMesh()) and appends notes such as "skipped 120 Triangles"
// to *notes (which may be null). On failure returns false and sets *error to
// "source:line: what is wrong".
bool ParseMedit(const std::string& bytes, const std::string& source_name, TetMesh* mesh,
                std::vector<std::string>* notes, std::string* error);

// Reads the .mesh file at `path` with ParseMedit().
bool ReadMedit(const std::string& path, TetMesh* mesh, std::vector<std::string>* notes,
               std::string* error);

}  // namespace symmat

#endif  // SYMMAT_IO_READ_MEDIT_H_
