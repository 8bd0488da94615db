#include "symmat/fem/nodal_weights.h"

#include <glog/logging.h>

#include <Eigen/Geometry>
#include <cmath>

#include "symmat/fem/tet_geometry.h"

namespace symmat {

Eigen::VectorXd TetVolumes(const TetMesh& mesh) {
  Eigen::VectorXd volumes(mesh.num_tets());
  for (int t = 0; t < mesh.num_tets(); ++t) volumes[t] = std::abs(TetVolume(TetCorners(mesh, t)));
  return volumes;
}

Eigen::VectorXd NodalVolumes(const TetMesh& mesh) {
  const Eigen::VectorXd tet_volumes = TetVolumes(mesh);
  Eigen::VectorXd volumes = Eigen::VectorXd::Zero(mesh.num_nodes());
  for (int t = 0; t < mesh.num_tets(); ++t) {
    for (int a = 0; a < 4; ++a) volumes[mesh.T(t, a)] += 0.25 * tet_volumes[t];
  }
  return volumes;
}

Eigen::VectorXd LumpedMass(const TetMesh& mesh, double density) {
  CHECK_GT(density, 0.0);
  return density * NodalVolumes(mesh);
}

Eigen::VectorXd BoundaryNodeAreas(const TetMesh& mesh, const Eigen::MatrixX3i& boundary_triangles) {
  Eigen::VectorXd areas = Eigen::VectorXd::Zero(mesh.num_nodes());
  for (Eigen::Index f = 0; f < boundary_triangles.rows(); ++f) {
    for (int a = 0; a < 3; ++a) {
      CHECK_GE(boundary_triangles(f, a), 0);
      CHECK_LT(boundary_triangles(f, a), mesh.num_nodes());
    }
    const Eigen::Vector3d x0 = mesh.V.row(boundary_triangles(f, 0));
    const Eigen::Vector3d x1 = mesh.V.row(boundary_triangles(f, 1));
    const Eigen::Vector3d x2 = mesh.V.row(boundary_triangles(f, 2));
    const double area = 0.5 * (x1 - x0).cross(x2 - x0).norm();
    for (int a = 0; a < 3; ++a) areas[boundary_triangles(f, a)] += area / 3.0;
  }
  return areas;
}

}  // namespace symmat
