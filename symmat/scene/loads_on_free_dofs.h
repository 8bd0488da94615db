// Named loads that act on the free dofs only: a load whose support lies inside the fixed region
// (an end pull of a small reach on a part fixed at its ends) puts all its force into the support
// and moves nothing, so a guard or validation set made of such names leaves it out.
#ifndef SYMMAT_SCENE_LOADS_ON_FREE_DOFS_H_
#define SYMMAT_SCENE_LOADS_ON_FREE_DOFS_H_

#include <string>
#include <vector>

#include <Eigen/Core>

#include "symmat/scene/static_setup.h"
#include "symmat/symmetry/symmetric_loads.h"

namespace symmat {

// Discretizes the loads `names` (DiscretizeNamedLoads, with `integration`) on the setup's mesh
// and keeps those that load at least one free dof: *forces (3 #V by the kept loads), their names
// in *kept and the others in *skipped (if not null), both in the order of `names`. False with
// *error naming the load for a name that is not a symmetric load of the setup's group.
bool DiscretizeLoadsOnFreeDofs(const StaticSetup& setup, const std::vector<std::string>& names,
                               LoadIntegration integration, Eigen::MatrixXd* forces,
                               std::vector<std::string>* kept, std::vector<std::string>* skipped,
                               std::string* error);

}  // namespace symmat

#endif  // SYMMAT_SCENE_LOADS_ON_FREE_DOFS_H_
