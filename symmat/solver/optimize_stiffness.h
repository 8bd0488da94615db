// The static step of the method: per-element Young's modulus scales s in [s_min, s_max] that make
// symmetric loads give symmetric displacements (METHOD.md sections 5 and 6).
//
//   1. the training set (BuildTrainingSet, training_set.h): the N lowest symmetric modes, the
//      probe loads, optionally the scene's known loads, compressed to the directions that carry
//      F(1);
//   2. minimize F(s)/F(1) + w_r R(s) over the box from s = 1, with either
//      - kLbfgsb: L-BFGS-B on the scalar form with the Gauss-Newton diagonal preconditioner
//        (any size), or
//      - kTrustRegion: Ceres' Levenberg-Marquardt on the residual form with per-element bounds
//        (small scenes: the Jacobian is dense);
//   3. (L-BFGS-B) if that left a guard load (by default the pulls on the ends) more asymmetric
//      than at s = 1, minimize again with the guards' hinge w_g P(s) added;
//   4. the safeguard (stiffness_safeguard.h): validation loads no training used, and the result
//      stepped back towards s = 1 until none of them is more asymmetric than at s = 1.
//
// Bounds are enforced by the solvers; the result is never clamped afterwards.
#ifndef SYMMAT_SOLVER_OPTIMIZE_STIFFNESS_H_
#define SYMMAT_SOLVER_OPTIMIZE_STIFFNESS_H_

#include <string>
#include <vector>

#include <Eigen/Core>

#include "symmat/energy/training_forces.h"
#include "symmat/scene/static_setup.h"
#include "symmat/solver/bounded_lbfgs.h"
#include "symmat/solver/compress_training_forces.h"
#include "symmat/solver/stiffness_safeguard.h"

namespace symmat {

enum class StiffnessSolver { kLbfgsb, kTrustRegion };

// When the guard loads' hinge enters the objective.
enum class GuardActivation {
  kAlways,       // from s = 1
  kOnViolation,  // after an unguarded run, only if a guard load got more asymmetric there; a
                 // second run from its result then minimizes the guarded objective
};

// Where the training energy samples the asymmetry (METHOD.md section 3).
enum class TrainingSamples {
  kDomainBoundary,  // boundary nodes of Omega_1 (the paper)
  kDomainVolume,    // every node of Omega_1
  kWholeMesh,       // every node of the mesh, compared with its images
};

struct StiffnessOptimizationOptions {
  TrainingForceOptions training;
  TrainingSamples samples = TrainingSamples::kDomainVolume;
  // Probe loads: num_probe_loads smooth symmetric bumps (loads "bump:1", "bump:2", ...), each
  // weighted by its relative asymmetry; the group's share of F(1) is probe_share (the modes' is 1).
  int num_probe_loads = 30;
  double probe_share = 1.0;
  // How the probe bumps become nodal forces. Lumped (kNodal) on a graded mesh, a bump a few
  // elements wide has an asymmetric resultant, and the material learns to answer it.
  LoadIntegration probe_integration = LoadIntegration::kNodal;
  // Takes the asymmetric part of each probe's net force and moment out (BalanceResultants in
  // load_resultant.h), so that the probes carry the mesh's asymmetry and not their lumping's.
  // Lumped on a mesh refined on one side, a bump a few elements wide gets an asymmetric
  // resultant; on a part held by a slender support that can dominate its answer, and the
  // material then learns the lumping of 30 bumps instead of the mesh. Off by default: the
  // lumped probes' resultants also teach the material the lumping of other local loads
  // (BUILD_NOTES.md, "Probes with balanced resultants").
  bool balance_probes = false;
  // Smooth probe loads: num_smooth_probe_loads random smooth symmetric loads of each of two
  // families, "random:2001"... (quadratic polynomials) and "field:2001"... (Gaussian random
  // fields), seeds that no table, validation or held-out load uses; one group, each weighted by
  // 1 / |u_i(1)|^2 as the bumps are, its share of F(1) smooth_probe_share. The bumps teach local
  // loads, these the global smooth ones (BUILD_NOTES.md, "Smooth probe loads and a wider
  // safeguard").
  int num_smooth_probe_loads = 10;
  double smooth_probe_share = 2.0;
  // Guard loads, none of which may get more asymmetric than at s = 1: the hinge penalty of
  // AsymmetryEnergy::SetGuardLoads with weight guard_weight (0: their ratios are reported, not
  // enforced), entering the objective as guard_activation says. L-BFGS-B only: the trust
  // region's residual form has no guard penalty.
  //
  // End-pull guards (on by default): the loads outward:P, radial pulls on the outer P percent of
  // the distance from the plane or axis, for each P of end_pull_guards; kEndPullGuards is the set
  // we measured. Without them the material trades these stretch loads for the bending ones, and
  // the pull on the ends gets more asymmetric on 4 of our 21 scenes; with them none does
  // (BUILD_NOTES.md, "End-pull guards"). They hold one another (a pull between two guarded ones
  // stays in check), so 25, the named load `outward`, is left out and stays a held-out check. A
  // pull that loads no free dof (fixed ends) is skipped; the trust-region solver skips them all.
  static inline const std::vector<int> kEndPullGuards = {10, 15, 20, 30, 35, 45, 60};
  std::vector<int> end_pull_guards = kEndPullGuards;
  // Further guard loads (named loads, symmetric_loads.h), e.g. loads a user knows matter.
  std::vector<std::string> guard_loads;
  double guard_weight = 0.3;
  // kOnViolation leaves every run where no guard load gets worse as it was without guards, and
  // its iterations with them; kAlways costs the mass step and early convergence (BUILD_NOTES.md).
  GuardActivation guard_activation = GuardActivation::kOnViolation;
  double weight_reg = 0.1;
  double s_min = 0.01;
  double s_max = 1.0;
  StiffnessSolver solver = StiffnessSolver::kLbfgsb;
  int max_iterations = 500;
  // Wall-clock budget of the optimization (not the training) in seconds; 0: none. L-BFGS-B
  // stops after the iteration that reaches it; the trust region checks it per iteration too.
  double max_seconds = 0;
  double tolerance = 1e-7;   // on the objective change, the step and the projected gradient
  int lbfgs_memory = 10;     // L-BFGS correction pairs
  bool precondition = true;  // L-BFGS-B: Gauss-Newton diagonal preconditioner (Appendix B)
  int preconditioner_probes = 16;
  // Keep only the directions of the training set that carry a share 1 - force_compression of
  // F(1) (CompressTrainingForces); 0 keeps all (an exact rotation of the set).
  double force_compression = 1e-4;
  // Watch the directions compression left out (left_out_directions.h): every
  // compression_check_interval iterations of L-BFGS-B and when a run ends, their asymmetry is
  // measured at the iterate; above compression_check_ratio times the kept forces', the leading
  // ones join the training set and the run goes on from there (0: no checks).
  double compression_check_ratio = 0.05;
  int compression_check_interval = 50;
  // Extra training loads (3 #V by L nodal forces), e.g. the scene's known loads (paper 5.4),
  // with their group's share known_share. Within the group each is weighted like the probe
  // loads, by 1 / |u_i(1)|^2 (it counts by its squared relative asymmetry), or, with
  // known_weights_by_asymmetry, by 1 / A_i(1) (each counts by its own reduction A_i(s) / A_i(1),
  // however asymmetric it starts).
  Eigen::MatrixXd known_loads;
  double known_share = 1.0;
  bool known_weights_by_asymmetry = false;
  // After the runs: s stepped back towards 1 until no validation load is more asymmetric than at
  // s = 1 (stiffness_safeguard.h); num_validation_loads = 0 turns it off.
  StiffnessSafeguardOptions safeguard;
  // Print progress lines to stderr (every iteration up to 10, then every 10th).
  bool progress = true;
  // Trust region: refuse residual forms with a Jacobian larger than this.
  int64_t max_jacobian_entries = 40'000'000;
};

struct StiffnessOptimizationResult {
  Eigen::VectorXd s;  // #T scales
  SolverSummary summary;
  TrainingForces training;  // after compression
  ForceCompression compression;
  double training_seconds = 0;
  double optimization_seconds = 0;
  double final_asymmetry = 0;  // F(s)/F(1) at the result
  double final_regularizer = 0;
  int64_t factor_nnz = 0;
  // The guard loads used (the end pulls kept, then guard_loads), their A_j(s) / A_j(1) at the
  // result, and the penalty P(s) (final_asymmetry is F alone; the objective is
  // final_asymmetry + w_r final_regularizer + w_g final_guard_penalty).
  std::vector<std::string> guard_names;
  Eigen::VectorXd guard_ratios;
  // The end pulls of end_pull_guards left out because they load only fixed nodes.
  std::vector<std::string> skipped_end_pulls;
  double final_guard_penalty = 0;
  // GuardActivation::kOnViolation: whether the guarded second run took place, the iterations of
  // the unguarded run before it, and whether the second run started from s = 1 instead of the
  // unguarded result (when the hinge made that worse than s = 1). summary counts both runs; its
  // objective history holds the first run, then the second from its initial value.
  bool guards_activated = false;
  int guard_activation_iteration = 0;
  bool guards_restarted = false;
  StiffnessSafeguardResult safeguard;  // s is the safeguarded scales
};

// Returns false (with *error) only when nothing usable was produced (bad options, training
// failed, K(1) not factorizable). A failure during the iterations keeps the best s found and
// returns true with summary.success = false and the reason in summary.message.
bool OptimizeStiffness(const StaticSetup& setup, const StiffnessOptimizationOptions& options,
                       StiffnessOptimizationResult* result, std::string* error);

}  // namespace symmat

#endif  // SYMMAT_SOLVER_OPTIMIZE_STIFFNESS_H_
