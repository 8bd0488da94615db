#include "symmat/symmetry/asymmetry_operator.h"

#include <algorithm>

#include "symmat/fem/nodal_weights.h"
#include "symmat/symmetry/fundamental_domain.h"

namespace symmat {

AsymmetryOperator BuildAsymmetryOperator(const TetMesh& mesh,
                                         const Eigen::MatrixX3i& boundary_triangles,
                                         const PointLocator& locator, const SymmetryGroup& group,
                                         const AsymmetryOperatorOptions& options) {
  const std::vector<Isometry> elements = group.NonIdentityElements();
  const Eigen::Vector3d lo = mesh.V.colwise().minCoeff(), hi = mesh.V.colwise().maxCoeff();
  const double length_scale = (hi - lo).norm();
  const Eigen::Vector3d centre = GroupCentre(group, 0.5 * (lo + hi));
  const FundamentalDomain domain(group, centre, length_scale);
  const Eigen::VectorXd measure = options.samples == SampleSet::kBoundaryNodes
                                      ? BoundaryNodeAreas(mesh, boundary_triangles)
                                      : NodalVolumes(mesh);

  AsymmetryOperator op;
  op.num_group_elements = static_cast<int>(elements.size());
  std::vector<double> weights;
  for (int n = 0; n < mesh.num_nodes(); ++n) {
    if (measure[n] <= 0) continue;  // interior node for boundary samples, or unreferenced node
    const int multiplicity =
        options.restrict_to_domain ? domain.Multiplicity(mesh.V.row(n).transpose()) : 1;
    if (multiplicity == 0) continue;
    op.sample_nodes.push_back(n);
    weights.push_back(measure[n] / multiplicity);
  }
  op.sample_weights = Eigen::Map<Eigen::VectorXd>(weights.data(), weights.size());

  std::vector<Eigen::Triplet<double>> entries;
  std::vector<double> row_weights;
  const double fixed_tolerance = 1e-8 * length_scale;
  for (size_t i = 0; i < op.sample_nodes.size(); ++i) {
    const int n = op.sample_nodes[i];
    const Eigen::Vector3d x = mesh.V.row(n).transpose();
    for (size_t k = 0; k < elements.size(); ++k) {
      const Isometry& g = elements[k];
      const int row = 3 * op.num_blocks();
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) entries.emplace_back(row + r, 3 * n + c, g.T(r, c));
      const Eigen::Vector3d y = g.Apply(x);
      if ((y - x).norm() <= fixed_tolerance) {
        for (int r = 0; r < 3; ++r) entries.emplace_back(row + r, 3 * n + r, -1.0);
        ++op.num_fixed_point_blocks;
      } else {
        const PointLocation at = locator.Locate(y);
        if (!at.inside) {
          ++op.num_outside_images;
          op.max_outside_distance = std::max(op.max_outside_distance, at.distance);
        }
        const int num_nodes = at.inside ? 4 : 3;
        for (int j = 0; j < num_nodes; ++j) {
          for (int r = 0; r < 3; ++r)
            entries.emplace_back(row + r, 3 * at.nodes[j] + r, -at.weights[j]);
        }
      }
      op.block_node.push_back(n);
      op.block_element.push_back(static_cast<int>(k));
      row_weights.insert(row_weights.end(), 3, weights[i]);
    }
  }
  op.S.resize(3 * op.num_blocks(), 3 * mesh.num_nodes());
  op.S.setFromTriplets(entries.begin(), entries.end());  // duplicates (fixed points) are summed
  op.S.prune(0.0);
  op.row_weights = Eigen::Map<Eigen::VectorXd>(row_weights.data(), row_weights.size());
  return op;
}

}  // namespace symmat
