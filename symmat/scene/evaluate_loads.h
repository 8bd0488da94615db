// Static response and asymmetry of a material under a set of symmetric loads: the measurement
// that symmat_eval prints and symmat_optimize reports before and after.
#ifndef SYMMAT_SCENE_EVALUATE_LOADS_H_
#define SYMMAT_SCENE_EVALUATE_LOADS_H_

#include <string>
#include <vector>

#include <Eigen/Core>

#include "symmat/scene/static_setup.h"
#include "symmat/scene/static_solver.h"
#include "symmat/symmetry/asymmetry_metrics.h"
#include "symmat/symmetry/load_resultant.h"

namespace symmat {

struct LoadEvaluation {
  AsymmetryMetrics boundary;      // the paper's samples: boundary nodes of Omega_1
  AsymmetryMetrics all_boundary;  // every boundary node of the mesh (any choice of Omega_1)
  AsymmetryMetrics volume;        // every node of Omega_1
  Eigen::VectorXd displacement;   // 3 #V
  Eigen::VectorXd deviation;      // #V per-node deviation (largest over the group elements)
};

// s: #T stiffness scales; loads: 3 #V by L nodal forces. One factorization, one block solve.
bool EvaluateLoads(const StaticSetup& setup, const Eigen::VectorXd& s, const Eigen::MatrixXd& loads,
                   std::vector<LoadEvaluation>* evaluations, std::string* error);

// The same with solver's analysis of K, for measuring the same loads at several s.
bool EvaluateLoads(StaticSolver* solver, const Eigen::VectorXd& s, const Eigen::MatrixXd& loads,
                   std::vector<LoadEvaluation>* evaluations, std::string* error);

// The forces of `loads` (3 #V by L) that act: those on free nodes (a fixed node's goes into its
// support).
Eigen::MatrixXd ActingLoads(const StaticSetup& setup, const Eigen::MatrixXd& loads);

// How far the resultant of each load's acting forces is from symmetric (MeasureResultantAsymmetry
// in load_resultant.h), per column of `loads`.
std::vector<ResultantAsymmetry> MeasureActingResultants(const StaticSetup& setup,
                                                        const Eigen::MatrixXd& loads);

// The acting forces with the asymmetric part of their resultant taken out (BalanceResultants in
// load_resultant.h): evaluated, they show what is left of a load's asymmetry once the discrete
// load's own is gone.
Eigen::MatrixXd BalancedActingLoads(const StaticSetup& setup, const Eigen::MatrixXd& loads);

// EvaluateLoads for `loads` and, in the same factorization and block solve, for their
// BalancedActingLoads.
bool EvaluateLoadsAndBalanced(const StaticSetup& setup, const Eigen::VectorXd& s,
                              const Eigen::MatrixXd& loads,
                              std::vector<LoadEvaluation>* evaluations,
                              std::vector<LoadEvaluation>* balanced, std::string* error);

}  // namespace symmat

#endif  // SYMMAT_SCENE_EVALUATE_LOADS_H_
