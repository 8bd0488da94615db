// The training set of the static step (METHOD.md section 5; the choices we measured are in
// BUILD_NOTES.md, "Numerical choices"): up to four groups of forces,
//
//   - the modes: the N lowest symmetric modes inside Ker(S) (ComputeTrainingForces) with the
//     paper's weights 1/lambda;
//   - the probes: options.num_probe_loads smooth symmetric bumps, "bump:1", "bump:2", ...;
//   - the smooth probes: options.num_smooth_probe_loads random polynomial loads and as many
//     random fields (SmoothProbeLoadNames);
//   - the known loads, when the scene gives them (paper section 5.4);
//
// the probe groups and the known loads each weighted within their group by 1 / |u_i(1)|^2 (or the
// known ones by 1 / A_i(1)), every group scaled to its share of F(1), then compressed to the
// directions that carry F(1) (CompressTrainingForces).
#ifndef SYMMAT_SOLVER_TRAINING_SET_H_
#define SYMMAT_SOLVER_TRAINING_SET_H_

#include <string>
#include <vector>

#include <Eigen/SparseCore>

#include "symmat/energy/training_forces.h"
#include "symmat/scene/static_setup.h"
#include "symmat/solver/compress_training_forces.h"
#include "symmat/solver/optimize_stiffness.h"
#include "symmat/symmetry/asymmetry_operator.h"

namespace symmat {

// First seed of the smooth probe loads: above the validation (501...) and held-out (1001...)
// seeds of the reports and tables.
inline constexpr int kSmoothProbeSeed = 2001;

// "random:2001", ..., then "field:2001", ...: count of each.
std::vector<std::string> SmoothProbeLoadNames(int count);

// op: the operator the training samples with, S_free its columns of the free dofs. Reads the
// training fields of `options`: training, num_probe_loads, probe_share, probe_integration,
// balance_probes, num_smooth_probe_loads, smooth_probe_share, known_loads, known_share,
// known_weights_by_asymmetry and force_compression.
// *training gets the compressed forces and weights (free dofs by forces) and the modes'
// eigenvalues, kernel residual and dof count; *left_out (if not null) the directions the
// compression left out (CompressTrainingForces).
bool BuildTrainingSet(const StaticSetup& setup, const AsymmetryOperator& op,
                      const Eigen::SparseMatrix<double>& S_free,
                      const StiffnessOptimizationOptions& options, TrainingForces* training,
                      ForceCompression* compression, std::string* error,
                      Eigen::MatrixXd* left_out = nullptr);

}  // namespace symmat

#endif  // SYMMAT_SOLVER_TRAINING_SET_H_
