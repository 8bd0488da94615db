// Writer for VTK XML unstructured grids (.vtu), the format ParaView opens directly. symmat writes
// its meshes with per-node fields (displacements, deviations) and per-element fields (material
// parameters, symmetry residuals) this way; ReadVtu() reads the files back.
//
// Coordinates and fields are Float64, connectivity and offsets Int64, cell types UInt8 (10 =
// tetra). kBase64 writes the inline 'binary' format (base64 of a UInt64 byte count followed by
// the raw values, uncompressed), which is exact and about a third the size of kAscii; kAscii
// writes the shortest decimal that reads back to the same double, so it is exact too.
#ifndef SYMMAT_IO_WRITE_VTU_H_
#define SYMMAT_IO_WRITE_VTU_H_

#include <Eigen/Core>
#include <string>
#include <vector>

#include "symmat/mesh/tet_mesh.h"

namespace symmat {

struct VtuField {
  std::string name;
  // rows = #nodes (point data) or #tets (cell data); cols = components (1 for a scalar, 3 for a
  // vector; any positive count is written).
  Eigen::MatrixXd values;
};

enum class VtuEncoding { kAscii, kBase64 };

// Writes `mesh` with its fields to `path`, atomically (see WriteFileAtomically()). On failure
// (a field of the wrong size or without a name, a tet index out of range, an unwritable path)
// returns false, sets *error to a message naming the field or the path, and writes nothing.
bool WriteVtu(const std::string& path, const TetMesh& mesh, const std::vector<VtuField>& point_data,
              const std::vector<VtuField>& cell_data, VtuEncoding encoding, std::string* error);

}  // namespace symmat

#endif  // SYMMAT_IO_WRITE_VTU_H_
