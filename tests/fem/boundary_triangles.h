// The boundary surface of a tet mesh for the fem tests: the triangles that belong to exactly
// one tet, oriented outwards.
#ifndef SYMMAT_TESTS_FEM_BOUNDARY_TRIANGLES_H_
#define SYMMAT_TESTS_FEM_BOUNDARY_TRIANGLES_H_

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <map>

#include "symmat/mesh/tet_mesh.h"

namespace symmat {
namespace testing {

inline Eigen::MatrixX3i BoundaryTriangles(const TetMesh& mesh) {
  // Faces opposite each corner of a positively oriented tet, oriented outwards.
  static const int kFaces[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};
  std::map<std::array<int, 3>, std::pair<int, std::array<int, 3>>> faces;
  for (int t = 0; t < mesh.num_tets(); ++t) {
    for (const auto& face : kFaces) {
      std::array<int, 3> oriented = {mesh.T(t, face[0]), mesh.T(t, face[1]), mesh.T(t, face[2])};
      std::array<int, 3> key = oriented;
      std::sort(key.begin(), key.end());
      auto& entry = faces[key];
      ++entry.first;
      entry.second = oriented;
    }
  }
  std::vector<std::array<int, 3>> boundary;
  for (const auto& face : faces) {
    if (face.second.first == 1) boundary.push_back(face.second.second);
  }
  Eigen::MatrixX3i F(boundary.size(), 3);
  for (size_t f = 0; f < boundary.size(); ++f) {
    F.row(f) << boundary[f][0], boundary[f][1], boundary[f][2];
  }
  return F;
}

}  // namespace testing
}  // namespace symmat

#endif  // SYMMAT_TESTS_FEM_BOUNDARY_TRIANGLES_H_
