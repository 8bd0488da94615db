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
  // A seed no element fixes: in the group's own direction if it names one and the seed moves
  // at all there (it is where the group says the domain lies, however thin); else the first of
  // a few directions in no special position that moves far enough, or the best of them.
  auto gap_of = [&elements](const Eigen::Vector3d& seed) {
    double gap = std::numeric_limits<double>::infinity();
    for (const Isometry& g : elements) gap = std::min(gap, (g.Apply(seed) - seed).norm());
    return gap;
  };
  double best_gap = -1;
  if (const std::optional<Eigen::Vector3d> d = group.DomainDirection()) {
    orbit_.assign(1, centre + 0.25 * length_scale * d->normalized());
    best_gap = gap_of(orbit_[0]);
  }
  if (!(best_gap > 1e-6 * length_scale)) {
    static const double kDirections[4][3] = {{0.5377, 0.8622, 0.3188},
                                             {-0.3077, 0.4889, 0.8163},
                                             {0.7254, -0.0631, 0.6853},
                                             {0.1, 0.2, 0.97}};
    best_gap = -1;
    for (const auto& d : kDirections) {
      const Eigen::Vector3d seed =
          centre + 0.25 * length_scale * Eigen::Vector3d(d[0], d[1], d[2]).normalized();
      const double gap = gap_of(seed);
      if (gap > best_gap) {
        best_gap = gap;
        orbit_.assign(1, seed);
      }
      if (gap > 0.05 * length_scale) break;
    }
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
