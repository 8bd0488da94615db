#include "symmat/scene/loads_on_free_dofs.h"

#include "symmat/fem/dof_map.h"

namespace symmat {

bool DiscretizeLoadsOnFreeDofs(const StaticSetup& setup, const std::vector<std::string>& names,
                               LoadIntegration integration, Eigen::MatrixXd* forces,
                               std::vector<std::string>* kept, std::vector<std::string>* skipped,
                               std::string* error) {
  Eigen::MatrixXd all;
  if (!DiscretizeNamedLoads(names, setup.mesh(), setup.group(), setup.nodal_volumes(),
                            setup.boundary_areas(), integration, &all, error)) {
    return false;
  }
  const Eigen::MatrixXd on_free = RestrictRows(setup.dofs(), all);
  std::vector<Eigen::Index> columns;
  kept->clear();
  if (skipped != nullptr) skipped->clear();
  for (Eigen::Index j = 0; j < all.cols(); ++j) {
    if (on_free.col(j).squaredNorm() > 0) {
      columns.push_back(j);
      kept->push_back(names[j]);
    } else if (skipped != nullptr) {
      skipped->push_back(names[j]);
    }
  }
  forces->resize(all.rows(), static_cast<Eigen::Index>(columns.size()));
  for (size_t k = 0; k < columns.size(); ++k) {
    forces->col(static_cast<Eigen::Index>(k)) = all.col(columns[k]);
  }
  return true;
}

}  // namespace symmat
