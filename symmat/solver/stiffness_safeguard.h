// The static step's safeguard on loads that neither training nor the reports use.
//
// Training sees modes, bumps, smooth probe loads and end pulls; an unseen part can still make some
// other load more asymmetric than at s = 1 (the 10x-graded cuboid of BUILD_NOTES.md, "The hard
// case"). The safeguard measures validation loads, by default random:501..., field:501... and
// surface:501... (kinds below), at the optimized scales stepped back towards 1,
// s(t) = 1 + t (s - 1), and keeps the largest t = k / steps (k = steps ... 0) at which none of
// them is more asymmetric than at s = 1 by l2_rel, on the boundary nodes of Omega_1 and on every
// boundary node. s(t) stays in the bounds (a convex combination of s and
// the start 1), and t = 0 is s = 1. The mass step's safeguard is the same rule on r.
#ifndef SYMMAT_SOLVER_STIFFNESS_SAFEGUARD_H_
#define SYMMAT_SOLVER_STIFFNESS_SAFEGUARD_H_

#include <string>
#include <vector>

#include <Eigen/Core>

#include "symmat/scene/static_setup.h"

namespace symmat {

struct StiffnessSafeguardOptions {
  int num_validation_loads = 40;  // of each kind, at most 500; 0: no safeguard
  // Load families of the validation loads (symmetric_loads.h), seeds 501...: the body-force
  // polynomials and fields, and the tractions, a family no training group uses.
  std::vector<std::string> kinds = {"random", "field", "surface"};
  int steps = 10;
  double min_ratio = 1.0;  // the least accepted l2_rel(s = 1) / l2_rel(s(t)) of a validation load
};

struct StiffnessSafeguardResult {
  double step = 1;  // the t kept
  std::vector<std::string> validation_loads;
  double worst_ratio = 1;  // of the validation loads at that t, over both measures
  // The validation loads below min_ratio at t = 1 (the optimizer's s), in validation_loads' order.
  std::vector<std::string> worse_at_optimum;
};

// Replaces *s by s(t) for the t kept. False with *error when a load cannot be built or solved.
bool ApplyStiffnessSafeguard(const StaticSetup& setup, const StiffnessSafeguardOptions& options,
                             Eigen::VectorXd* s, StiffnessSafeguardResult* result,
                             std::string* error);

}  // namespace symmat

#endif  // SYMMAT_SOLVER_STIFFNESS_SAFEGUARD_H_
