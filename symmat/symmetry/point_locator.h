// Locates points in a tetrahedral mesh: the tet that contains a point and its barycentric weights,
// or, for a point outside the mesh, the nearest point of the boundary surface and the weights of
// the triangle it lies on (METHOD.md section 3: images g_k(x_i) that fall outside the discrete
// mesh use the nearest boundary point).
//
// A uniform grid over the tets' and the boundary triangles' bounding boxes answers each query in
// about constant time; a query in a region with no candidates widens its search ring by ring.
#ifndef SYMMAT_SYMMETRY_POINT_LOCATOR_H_
#define SYMMAT_SYMMETRY_POINT_LOCATOR_H_

#include <array>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "symmat/mesh/tet_mesh.h"

namespace symmat {

struct PointLocation {
  // True when the point lies in a tet (within a relative tolerance of 1e-10 on the weights).
  bool inside = false;
  // The containing tet when inside, else the nearest boundary triangle (row of the triangles).
  int element = -1;
  // Nodes and weights of the interpolation; when outside only the first three are used and
  // weights[3] = 0, nodes[3] = nodes[2].
  std::array<int, 4> nodes = {{-1, -1, -1, -1}};
  Eigen::Vector4d weights = Eigen::Vector4d::Zero();
  // Distance from the point to the mesh (0 when inside).
  double distance = 0;
};

class PointLocator {
 public:
  // mesh: positively oriented tets; boundary_triangles: #F by 3 boundary faces of the mesh.
  PointLocator(const TetMesh& mesh, const Eigen::MatrixX3i& boundary_triangles);

  PointLocation Locate(const Eigen::Vector3d& y) const;

  // The same answer by a scan over every tet and triangle, for tests.
  PointLocation LocateBruteForce(const Eigen::Vector3d& y) const;

 private:
  struct Grid {
    Eigen::Vector3d origin;
    double cell = 1;
    Eigen::Vector3i dims;
    std::vector<int> start;  // CSR over cells
    std::vector<int> items;
    Eigen::Vector3i CellOf(const Eigen::Vector3d& x) const;
    int Index(const Eigen::Vector3i& c) const {
      return c.x() + dims.x() * (c.y() + dims.y() * c.z());
    }
  };
  void BuildGrid(const std::vector<Eigen::AlignedBox3d>& boxes, Grid* grid) const;
  bool TetWeights(int t, const Eigen::Vector3d& y, Eigen::Vector4d* weights) const;
  void NearestOnTriangle(int f, const Eigen::Vector3d& y, double* distance,
                         Eigen::Vector3d* weights) const;
  // Makes tet t the *location if y lies in it deeper than *depth (the least barycentric weight
  // in the tet kept so far); then *depth is t's.
  void KeepIfDeeper(int t, const Eigen::Vector3d& y, double* depth, PointLocation* location) const;
  // Makes boundary triangle f the *location if it is nearer y than *distance, or as near with a
  // smaller index; then *distance is f's.
  void KeepIfNearer(int f, const Eigen::Vector3d& y, double* distance,
                    PointLocation* location) const;

  const TetMesh& mesh_;
  Eigen::MatrixX3i triangles_;
  std::vector<Eigen::Matrix3d> inverse_edges_;  // per tet: inverse of [x1-x0, x2-x0, x3-x0]
  Eigen::AlignedBox3d bounds_;
  Grid tet_grid_, triangle_grid_;
};

}  // namespace symmat

#endif  // SYMMAT_SYMMETRY_POINT_LOCATOR_H_
