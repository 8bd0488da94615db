#include "symmat/symmetry/mesh_size_contrast.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "symmat/fem/nodal_weights.h"

namespace symmat {

MeshSizeContrast MeasureMeshSizeContrast(const TetMesh& mesh, const PointLocator& locator,
                                         const SymmetryGroup& group) {
  const Eigen::VectorXd volumes = TetVolumes(mesh);
  Eigen::VectorXd volume_sum = Eigen::VectorXd::Zero(mesh.num_nodes());
  Eigen::VectorXi count = Eigen::VectorXi::Zero(mesh.num_nodes());
  for (int t = 0; t < mesh.num_tets(); ++t) {
    for (int j = 0; j < 4; ++j) {
      volume_sum[mesh.T(t, j)] += volumes[t];
      ++count[mesh.T(t, j)];
    }
  }
  Eigen::VectorXd size = Eigen::VectorXd::Zero(mesh.num_nodes());
  for (int n = 0; n < mesh.num_nodes(); ++n)
    if (count[n] > 0) size[n] = std::cbrt(volume_sum[n] / count[n]);

  MeshSizeContrast result;
  std::vector<double> contrasts;
  for (const Isometry& g : group.NonIdentityElements()) {
    for (int n = 0; n < mesh.num_nodes(); ++n) {
      if (count[n] == 0) continue;
      const PointLocation at = locator.Locate(g.Apply(mesh.V.row(n).transpose()));
      double image_size = 0;
      for (int j = 0; j < 4; ++j) image_size += at.weights[j] * size[at.nodes[j]];
      if (!(image_size > 0)) continue;  // an image on nodes no tet uses
      const double contrast = std::max(size[n] / image_size, image_size / size[n]);
      contrasts.push_back(contrast);
      if (contrast > result.max) {
        result.max = contrast;
        result.max_node = n;
      }
    }
  }
  if (contrasts.empty()) return result;
  auto quantile = [&contrasts](double q) {
    const size_t k = static_cast<size_t>(q * (contrasts.size() - 1));
    std::nth_element(contrasts.begin(), contrasts.begin() + k, contrasts.end());
    return contrasts[k];
  };
  result.median = quantile(0.5);
  result.percentile95 = quantile(0.95);
  return result;
}

}  // namespace symmat
