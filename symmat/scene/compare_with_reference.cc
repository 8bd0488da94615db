#include "symmat/scene/compare_with_reference.h"

#include <algorithm>
#include <cmath>

namespace symmat {

Eigen::MatrixXd InterpolateAtNodes(const PointLocator& reference_locator,
                                   const Eigen::MatrixXd& reference_fields, const TetMesh& mesh,
                                   double* largest_distance) {
  Eigen::MatrixXd fields = Eigen::MatrixXd::Zero(3 * mesh.num_nodes(), reference_fields.cols());
  double distance = 0;
  for (int n = 0; n < mesh.num_nodes(); ++n) {
    const PointLocation at = reference_locator.Locate(mesh.V.row(n).transpose());
    distance = std::max(distance, at.distance);
    for (int j = 0; j < 4; ++j) {
      if (at.weights[j] == 0) continue;
      fields.middleRows<3>(3 * n) +=
          at.weights[j] * reference_fields.middleRows<3>(3 * at.nodes[j]);
    }
  }
  if (largest_distance) *largest_distance = distance;
  return fields;
}

ReferenceComparison CompareWithReference(const StaticSetup& setup, const Eigen::VectorXd& u,
                                         const Eigen::VectorXd& reference,
                                         double largest_distance) {
  ReferenceComparison result;
  result.floor = MeasureAsymmetry(setup.boundary_operator(), reference);
  result.floor_all = MeasureAsymmetry(setup.all_boundary_operator(), reference);
  const Eigen::VectorXd& volumes = setup.nodal_volumes();
  // Volume-weighted inner products <u,u>, <u,r>, <r,r> of the nodal vectors.
  double uu = 0, ur = 0, rr = 0;
  for (int n = 0; n < volumes.size(); ++n) {
    const Eigen::Vector3d a = u.segment<3>(3 * n), r = reference.segment<3>(3 * n);
    uu += volumes[n] * a.squaredNorm();
    ur += volumes[n] * a.dot(r);
    rr += volumes[n] * r.squaredNorm();
  }
  if (rr > 0) {
    result.relative_error = std::sqrt(std::max(0.0, uu - 2 * ur + rr) / rr);
    if (uu > 0) {
      result.best_scale = ur / uu;
      result.relative_error_scaled = std::sqrt(std::max(0.0, rr - ur * ur / uu) / rr);
    }
  }
  result.largest_distance = largest_distance;
  return result;
}

}  // namespace symmat
