#include "symmat/energy/growth_hinge.h"

#include <glog/logging.h>

namespace symmat {

GrowthHinge EvaluateGrowthHinge(const Eigen::VectorXd& asymmetry, const Eigen::VectorXd& reference,
                                double scale) {
  CHECK_EQ(asymmetry.size(), reference.size());
  GrowthHinge hinge;
  const Eigen::Index L = asymmetry.size();
  hinge.ratios = asymmetry.cwiseQuotient(reference);
  if (L == 0) return hinge;
  const Eigen::VectorXd excess = (hinge.ratios.array() - 1).cwiseMax(0).matrix();
  hinge.value = excess.squaredNorm() / L;
  hinge.derivative = (2 * scale / L) * excess.cwiseQuotient(reference);
  return hinge;
}

}  // namespace symmat
