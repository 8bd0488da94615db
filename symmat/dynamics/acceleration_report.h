// What the mass step changed, measured on loads it was not trained on (METHOD.md sections 7 and
// 8, issue 5 acceptance): for a stiffness s and two mass scales (before: usually r = 1, after:
// the optimized r), the rest-state accelerations (M(r) + h^2 K(s)) a = f of every load with their
// asymmetry on the paper's boundary samples, the largest |a|, the free-node mass and the lowest
// eigenfrequencies.
#ifndef SYMMAT_DYNAMICS_ACCELERATION_REPORT_H_
#define SYMMAT_DYNAMICS_ACCELERATION_REPORT_H_

#include <string>
#include <vector>

#include <Eigen/Core>

#include "symmat/scene/static_setup.h"
#include "symmat/symmetry/asymmetry_metrics.h"

namespace symmat {

struct MassStateReport {
  std::vector<AsymmetryMetrics> loads;  // per load, of the acceleration (boundary samples)
  double max_acceleration = 0;          // largest nodal |a| over all loads
  double free_mass = 0;                 // sum of r_n m_n over free nodes
  Eigen::VectorXd omega;                // lowest angular eigenfrequencies, rad/s
};

// loads: 3 #V by L nodal forces; s: #T; r: #V; time_step: h. num_frequencies >= 1.
bool ReportMassState(const StaticSetup& setup, const Eigen::VectorXd& s, const Eigen::VectorXd& r,
                     double time_step, const Eigen::MatrixXd& loads, int num_frequencies,
                     MassStateReport* report, std::string* error);

// The largest relative change of one load's largest |a| between two reports of the same loads:
// max_j abs(max_n |a_jn(after)| / max_n |a_jn(before)| - 1). Stricter than comparing the largest
// |a| over all loads, which only sees the load with the largest accelerations.
double LargestPerLoadAccelerationChange(const MassStateReport& before,
                                        const MassStateReport& after);

// The largest relative change of the reported eigenfrequencies: max_k abs(omega_k(after) /
// omega_k(before) - 1).
double LargestFrequencyChange(const MassStateReport& before, const MassStateReport& after);

}  // namespace symmat

#endif  // SYMMAT_DYNAMICS_ACCELERATION_REPORT_H_
