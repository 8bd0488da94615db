#include "symmat/scene/point_constraints.h"

#include <glog/logging.h>

namespace symmat {

std::vector<PointConstraint> SymmetricPointConstraints(const TetMesh& mesh,
                                                       const SymmetryGroup& group,
                                                       const std::vector<bool>& selected,
                                                       const PointLocator& locator) {
  CHECK_EQ(static_cast<int>(selected.size()), mesh.num_nodes());
  const std::vector<Isometry> elements = group.NonIdentityElements();
  std::vector<PointConstraint> points;
  for (int n = 0; n < mesh.num_nodes(); ++n) {
    if (!selected[n]) continue;
    const Eigen::Vector3d x = mesh.V.row(n).transpose();
    points.push_back({x, {{n, n, n, n}}, Eigen::Vector4d(1, 0, 0, 0)});
    for (const Isometry& g : elements) {
      const Eigen::Vector3d y = g.Apply(x);
      const PointLocation at = locator.Locate(y);
      points.push_back({y, at.nodes, at.weights});
    }
  }
  return points;
}

std::vector<Eigen::Triplet<double>> PenaltyEntries(const std::vector<PointConstraint>& points,
                                                   const DofMap& dofs, double kappa) {
  std::vector<Eigen::Triplet<double>> entries;
  for (const PointConstraint& p : points) {
    for (int a = 0; a < 4; ++a)
      for (int b = 0; b < 4; ++b) {
        const double w = kappa * p.weights[a] * p.weights[b];
        if (w == 0) continue;
        for (int c = 0; c < 3; ++c) {
          const int i = dofs.full_to_free[3 * p.nodes[a] + c],
                    j = dofs.full_to_free[3 * p.nodes[b] + c];
          // Both orders of (a, b) are visited: keep the lower one of each pair, and the diagonal.
          if (i < 0 || j < 0 || i < j) continue;
          entries.emplace_back(i, j, w);
        }
      }
  }
  return entries;
}

Eigen::Matrix3Xd ConstrainedDisplacements(const std::vector<PointConstraint>& points,
                                          const Eigen::VectorXd& u) {
  Eigen::Matrix3Xd d = Eigen::Matrix3Xd::Zero(3, static_cast<Eigen::Index>(points.size()));
  for (size_t k = 0; k < points.size(); ++k)
    for (int a = 0; a < 4; ++a)
      d.col(k) += points[k].weights[a] * u.segment<3>(3 * points[k].nodes[a]);
  return d;
}

}  // namespace symmat
