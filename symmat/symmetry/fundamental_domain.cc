#include "symmat/symmetry/fundamental_domain.h"

#include <limits>
#include <optional>
#include <vector>

#include <glog/logging.h>

namespace symmat {

FundamentalDomain::FundamentalDomain(const SymmetryGroup& group, const Eigen::Vector3d& centre,
                                     double length_scale)
    : tolerance_(1e-8 * length_scale) {
  const std::vector<Isometry> elements = group.NonIdentityElements();
  // A seed no element fixes or nearly fixes: the group's own direction if it names one, else
  // the first of a few directions in no special position that moves far enough.
  static const double kDirections[4][3] = {{0.5377, 0.8622, 0.3188},
                                           {-0.3077, 0.4889, 0.8163},
                                           {0.7254, -0.0631, 0.6853},
                                           {0.1, 0.2, 0.97}};
  std::vector<Eigen::Vector3d> directions;
  if (const std::optional<Eigen::Vector3d> d = group.DomainDirection()) directions.push_back(*d);
  for (const auto& d : kDirections) directions.emplace_back(d[0], d[1], d[2]);
  double best_gap = -1;
  for (const Eigen::Vector3d& d : directions) {
    const Eigen::Vector3d seed = centre + 0.25 * length_scale * d.normalized();
    double gap = std::numeric_limits<double>::infinity();
    for (const Isometry& g : elements) gap = std::min(gap, (g.Apply(seed) - seed).norm());
    if (gap > best_gap) {
      best_gap = gap;
      orbit_.assign(1, seed);
    }
    if (gap > 0.05 * length_scale) break;
  }
  CHECK_GT(best_gap, 1e-6 * length_scale)
      << "no seed point for the fundamental domain of " << group.Name();
  for (const Isometry& g : elements) orbit_.push_back(g.Apply(orbit_[0]));
}

int FundamentalDomain::Multiplicity(const Eigen::Vector3d& x) const {
  const Eigen::Vector3d& c = orbit_[0];
  int multiplicity = 1;
  for (size_t k = 1; k < orbit_.size(); ++k) {
    // Signed distance of x from the bisector plane of c and g_k(c), positive on c's side.
    const Eigen::Vector3d d = orbit_[k] - c;
    const double distance = (orbit_[k] + c - 2.0 * x).dot(d) / (2.0 * d.norm());
    if (distance < -tolerance_) return 0;
    if (distance <= tolerance_) ++multiplicity;
  }
  return multiplicity;
}

}  // namespace symmat
