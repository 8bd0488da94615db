#include "symmat/mesh/boundary_surface.h"

#include <algorithm>
#include <array>

namespace symmat {

namespace {

// Local node triples of the four faces of a tet, each ordered to point away from the fourth
// node when det[x1 - x0, x2 - x0, x3 - x0] > 0. Face f is opposite local node f.
constexpr int kFaces[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};

}  // namespace

BoundarySurface ExtractBoundarySurface(const TetMesh& mesh) {
  // Sort the faces by their node sets; a face whose set appears once is on the boundary.
  struct Face {
    std::array<int, 3> key;
    int index;  // 4 * tet + local face
  };
  std::vector<Face> faces(4 * static_cast<size_t>(mesh.num_tets()));
  for (int t = 0; t < mesh.num_tets(); ++t) {
    for (int f = 0; f < 4; ++f) {
      Face& face = faces[4 * t + f];
      for (int j = 0; j < 3; ++j) face.key[j] = mesh.T(t, kFaces[f][j]);
      std::sort(face.key.begin(), face.key.end());
      face.index = 4 * t + f;
    }
  }
  std::sort(faces.begin(), faces.end(), [](const Face& a, const Face& b) { return a.key < b.key; });
  std::vector<int> boundary;
  for (size_t i = 0; i < faces.size();) {
    size_t j = i + 1;
    while (j < faces.size() && faces[j].key == faces[i].key) ++j;
    if (j == i + 1) boundary.push_back(faces[i].index);
    i = j;
  }
  std::sort(boundary.begin(), boundary.end());

  BoundarySurface surface;
  surface.F.resize(static_cast<Eigen::Index>(boundary.size()), 3);
  surface.face_tet.resize(static_cast<Eigen::Index>(boundary.size()));
  for (size_t i = 0; i < boundary.size(); ++i) {
    const int t = boundary[i] / 4, f = boundary[i] % 4;
    for (int j = 0; j < 3; ++j) {
      surface.F(i, j) = mesh.T(t, kFaces[f][j]);
      surface.nodes.push_back(surface.F(i, j));
    }
    surface.face_tet(i) = t;
  }
  std::sort(surface.nodes.begin(), surface.nodes.end());
  surface.nodes.erase(std::unique(surface.nodes.begin(), surface.nodes.end()), surface.nodes.end());
  return surface;
}

}  // namespace symmat
