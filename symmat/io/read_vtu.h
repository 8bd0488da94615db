// Reader for the VTK XML unstructured grids that WriteVtu() writes, so that a result can be
// loaded again (to restart, to compare runs, or as an input mesh with its fields). It is a small
// scan of the tags symmat writes, not a general XML parser: one Piece, inline DataArrays in
// 'ascii' or uncompressed 'binary' (base64) format with a UInt32 or UInt64 header, of type
// Float32, Float64 or a signed or unsigned 8 to 64 bit integer. Only tetra cells (VTK type 10)
// are accepted. Appended data and compression are rejected with a clear message.
#ifndef SYMMAT_IO_READ_VTU_H_
#define SYMMAT_IO_READ_VTU_H_

#include <string>
#include <vector>

#include "symmat/io/write_vtu.h"
#include "symmat/mesh/tet_mesh.h"

namespace symmat {

// Parses the contents of a .vtu file. source_name: the name used in messages. On success fills
// *mesh (not yet validated: see ValidateMesh()) and *point_data / *cell_data (either may be
// null to drop the fields) in file order. On failure returns false and sets *error to
// "source:line: what is wrong", naming the DataArray where one is at fault.
bool ParseVtu(const std::string& bytes, const std::string& source_name, TetMesh* mesh,
              std::vector<VtuField>* point_data, std::vector<VtuField>* cell_data,
              std::string* error);

// Reads the .vtu file at `path` with ParseVtu().
bool ReadVtu(const std::string& path, TetMesh* mesh, std::vector<VtuField>* point_data,
             std::vector<VtuField>* cell_data, std::string* error);

}  // namespace symmat

#endif  // SYMMAT_IO_READ_VTU_H_
