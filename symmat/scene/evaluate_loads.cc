#include "symmat/scene/evaluate_loads.h"

#include "symmat/fem/dof_map.h"

namespace symmat {

bool EvaluateLoads(const StaticSetup& setup, const Eigen::VectorXd& s, const Eigen::MatrixXd& loads,
                   std::vector<LoadEvaluation>* evaluations, std::string* error) {
  StaticSolver solver(setup);
  return EvaluateLoads(&solver, s, loads, evaluations, error);
}

bool EvaluateLoads(StaticSolver* solver, const Eigen::VectorXd& s, const Eigen::MatrixXd& loads,
                   std::vector<LoadEvaluation>* evaluations, std::string* error) {
  const StaticSetup& setup = solver->setup();
  Eigen::MatrixXd U;
  if (!solver->Solve(s, loads, &U, error)) return false;
  evaluations->resize(loads.cols());
#pragma omp parallel for schedule(static)
  for (int j = 0; j < loads.cols(); ++j) {
    LoadEvaluation& e = (*evaluations)[j];
    e.displacement = U.col(j);
    e.boundary = MeasureAsymmetry(setup.boundary_operator(), e.displacement);
    e.all_boundary = MeasureAsymmetry(setup.all_boundary_operator(), e.displacement);
    e.volume = MeasureAsymmetry(setup.volume_operator(), e.displacement);
    e.deviation = NodalDeviation(setup.node_operator(), e.displacement);
  }
  return true;
}

Eigen::MatrixXd ActingLoads(const StaticSetup& setup, const Eigen::MatrixXd& loads) {
  return ExpandRows(setup.dofs(), RestrictRows(setup.dofs(), loads));
}

std::vector<ResultantAsymmetry> MeasureActingResultants(const StaticSetup& setup,
                                                        const Eigen::MatrixXd& loads) {
  const Eigen::MatrixXd acting = ActingLoads(setup, loads);
  std::vector<ResultantAsymmetry> resultants;
  for (int j = 0; j < acting.cols(); ++j)
    resultants.push_back(MeasureResultantAsymmetry(setup.mesh(), setup.group(), acting.col(j)));
  return resultants;
}

Eigen::MatrixXd BalancedActingLoads(const StaticSetup& setup, const Eigen::MatrixXd& loads) {
  Eigen::MatrixXd balanced = ActingLoads(setup, loads);
  BalanceResultants(setup.mesh(), setup.group(), &balanced);
  return balanced;
}

bool EvaluateLoadsAndBalanced(const StaticSetup& setup, const Eigen::VectorXd& s,
                              const Eigen::MatrixXd& loads,
                              std::vector<LoadEvaluation>* evaluations,
                              std::vector<LoadEvaluation>* balanced, std::string* error) {
  Eigen::MatrixXd both(loads.rows(), 2 * loads.cols());
  both << loads, BalancedActingLoads(setup, loads);
  std::vector<LoadEvaluation> all;
  if (!EvaluateLoads(setup, s, both, &all, error)) return false;
  evaluations->assign(all.begin(), all.begin() + loads.cols());
  balanced->assign(all.begin() + loads.cols(), all.end());
  return true;
}

}  // namespace symmat
