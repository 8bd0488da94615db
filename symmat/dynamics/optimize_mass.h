// The mass step of the method (METHOD.md section 7): per-node mass scales r that make symmetric
// loads give symmetric rest-state accelerations, with the stiffness scales s of the static step
// fixed.
//
//   1. training loads: smooth symmetric body-force densities, discretized consistently
//      (random:K quadratic polynomials, bump:K Gaussian bumps, K = 1, 2, ..., and the band loads;
//      the held-out loads of symmat_optimize are random:1001-1020, and training seeds may not
//      reach them);
//   2. minimize the MassObjective (asymmetry + fidelity + regularizer + hinge) with bounded
//      L-BFGS-B over q in [r_min, r_max], from q = 1, with the free-node mass kept exactly by
//      normalization;
//   3. step back towards r = 1 as far as validation loads (other seeds) need, so that r does no
//      harm: no validation load worse, eigenfrequencies and the size of a kept.
//
// The result holds only at the time step it was trained for (a prototype measured it 1.5-3x
// worse at h = 0.003 than at h = 0.01), so the result stores h (MassOptimizationResult::time_step,
// written beside r by WriteMassScale()) and simulators warn when theirs differs.
#ifndef SYMMAT_DYNAMICS_OPTIMIZE_MASS_H_
#define SYMMAT_DYNAMICS_OPTIMIZE_MASS_H_

#include <string>
#include <vector>

#include <Eigen/Core>

#include "symmat/dynamics/mass_objective.h"
#include "symmat/scene/static_setup.h"
#include "symmat/solver/bounded_lbfgs.h"
#include "symmat/symmetry/asymmetry_operator.h"

namespace symmat {

struct MassOptimizationOptions {
  double time_step = 0.01;  // h of (M(r) + h^2 K(s)) a = f, seconds
  double r_min = 0.2;
  double r_max = 5.0;
  double weight_fidelity = 30.0;  // w_f
  double weight_reg = 0.1;        // w_r
  double weight_hinge = 100.0;    // w_h: no training load worse (MassObjective's P)
  int num_random_loads = 40;      // random:first_seed ... (must stay below the held-out 1001)
  int num_bump_loads = 20;        // bump:first_seed ...
  int first_seed = 1;
  bool band_loads = true;  // also train on the band loads (BandLoadNames)
  // Where the asymmetry of the training accelerations is sampled: the boundary nodes of
  // Omega_1, where the reports measure it, or all its nodes (BUILD_NOTES.md, "Mass step").
  SampleSet samples = SampleSet::kBoundaryNodes;
  int max_iterations = 200;
  double tolerance = 1e-7;
  bool progress = true;  // one line per iteration on stderr
  // Safeguard on validation loads that neither training nor the held-out set uses
  // (random:501... and bump:501..., num_validation_loads of each, and the end loads down_ends:P,
  // outward:P and, under a rotation, spin:P for each P of validation_end_pulls, reaches other
  // than the named loads' 25 percent; 0 validation loads: no safeguard). The result is
  // r(t) = MassScale(1 + t (q - 1)) for the largest t = k / num_safeguard_steps (k = n ... 0)
  // at which every validation load's ratio l2_rel(r = 1) / l2_rel(r(t)) is at least
  // min_validation_ratio, the five lowest eigenfrequencies move by at most max_frequency_change
  // and each validation load's largest |a| by at most max_acceleration_change (relative;
  // LargestPerLoadAccelerationChange); t = 0 is r = 1. The defaults were measured on the mass
  // table's scenes and ten others (BUILD_NOTES.md, "Mass step": the end loads keep the pulls on
  // the ends, and 0.98 leaves 3% to issue 5's 0.95 for loads the safeguard has not seen).
  static inline const std::vector<int> kValidationEndPulls = {10, 20, 35, 60};
  int num_validation_loads = 40;
  std::vector<int> validation_end_pulls = kValidationEndPulls;
  double min_validation_ratio = 0.98;
  double max_frequency_change = 0.015;
  double max_acceleration_change = 0.025;
  int num_safeguard_steps = 10;
};

struct MassOptimizationResult {
  Eigen::VectorXd r;  // #V mass scales, 1 on fixed nodes
  double time_step = 0;
  SolverSummary summary;
  MassObjectiveTerms initial_terms, final_terms;
  double free_mass_before = 0, free_mass_after = 0;  // sum of r_n m_n over free nodes
  std::vector<std::string> training_loads;
  std::vector<std::string> validation_loads;
  double step = 1;  // the safeguard's t (1: the optimizer's r unchanged, 0: r = 1)
  // At step: min over validation loads of l2_rel(r = 1) / l2_rel(r).
  double validation_worst_ratio = 0;
  double validation_median_ratio = 0;  // at step
  double seconds = 0;
};

// Returns false (with *error) only when nothing usable was produced (bad options, a training
// load that is not symmetric, A(1) not factorizable). A failure during the iterations keeps the
// best r found and returns true with summary.success = false.
bool OptimizeMass(const StaticSetup& setup, const Eigen::VectorXd& s,
                  const MassOptimizationOptions& options, MassOptimizationResult* result,
                  std::string* error);

}  // namespace symmat

#endif  // SYMMAT_DYNAMICS_OPTIMIZE_MASS_H_
