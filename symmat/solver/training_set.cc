#include "symmat/solver/training_set.h"

#include <string>
#include <vector>

#include "symmat/scene/evaluate_loads.h"
#include "symmat/symmetry/symmetric_loads.h"

namespace symmat {
namespace {

// Sum over the operator's samples of w_x |u(x)|^2 for each column of U (3 #V rows).
Eigen::VectorXd SampleMagnitudes(const AsymmetryOperator& op, const Eigen::MatrixXd& U) {
  Eigen::VectorXd magnitude = Eigen::VectorXd::Zero(U.cols());
  for (int i = 0; i < U.cols(); ++i)
    for (size_t k = 0; k < op.sample_nodes.size(); ++k) {
      magnitude[i] +=
          op.sample_weights[k] * U.col(i).segment<3>(3 * op.sample_nodes[k]).squaredNorm();
    }
  return magnitude;
}

// Weighted asymmetry w_x |(S u)_x|^2 summed, per column.
Eigen::VectorXd Asymmetries(const AsymmetryOperator& op, const Eigen::MatrixXd& U) {
  return (op.row_weights.asDiagonal() * (op.S * U).cwiseAbs2()).colwise().sum().transpose();
}

struct TrainingGroup {
  std::string name;
  Eigen::MatrixXd F;          // free dofs by forces
  Eigen::VectorXd weights;    // relative weights within the group; empty: as by_asymmetry says
  double share;               // the group's share of F(1)
  bool by_asymmetry = false;  // empty weights: 1 / A_i(1) if true, else 1 / |u_i(1)|^2
};

// Stacks the groups into one training set whose weights give each group its share of F(1).
// responses: W^{1/2} S u_i(1) sqrt(w_i), rows of S by N.
bool CombineTrainingGroups(const StaticSetup& setup, const AsymmetryOperator& op,
                           const std::vector<TrainingGroup>& groups, TrainingForces* training,
                           Eigen::MatrixXd* responses, std::string* error) {
  int total = 0;
  for (const TrainingGroup& g : groups) total += static_cast<int>(g.F.cols());
  training->F.resize(setup.dofs().num_free(), total);
  training->weights.resize(total);
  int column = 0;
  for (const TrainingGroup& g : groups)
    training->F.middleCols(column, g.F.cols()) = g.F, column += g.F.cols();
  Eigen::MatrixXd U;
  if (!setup.Solve(Eigen::VectorXd::Ones(setup.mesh().num_tets()),
                   ExpandRows(setup.dofs(), training->F), &U, error)) {
    return false;
  }
  const Eigen::VectorXd asymmetry = Asymmetries(op, U), magnitude = SampleMagnitudes(op, U);
  column = 0;
  for (const TrainingGroup& g : groups) {
    const int n = static_cast<int>(g.F.cols());
    Eigen::VectorXd w = g.weights;
    if (w.size() != n) {
      // A force with no asymmetry at s = 1 has nothing to reduce: weight 0 when by asymmetry.
      const Eigen::VectorXd scale = (g.by_asymmetry ? asymmetry : magnitude).segment(column, n);
      w = (scale.array() > 0).select(scale.cwiseInverse(), 0.0);
    }
    const double group_asymmetry = asymmetry.segment(column, n).dot(w);
    if (!(group_asymmetry > 0)) {
      *error = "the " + g.name + " training forces give no asymmetry at s = 1";
      return false;
    }
    training->weights.segment(column, n) = w * (g.share / group_asymmetry);
    column += n;
  }
  *responses = op.row_weights.cwiseSqrt().asDiagonal() * (op.S * U) *
               training->weights.cwiseSqrt().asDiagonal();
  return true;
}

}  // namespace

std::vector<std::string> SmoothProbeLoadNames(int count) {
  std::vector<std::string> names;
  for (const char* family : {"random:", "field:"})
    for (int j = 0; j < count; ++j) names.push_back(family + std::to_string(kSmoothProbeSeed + j));
  return names;
}

bool BuildTrainingSet(const StaticSetup& setup, const AsymmetryOperator& op,
                      const Eigen::SparseMatrix<double>& S_free,
                      const StiffnessOptimizationOptions& options, TrainingForces* training,
                      ForceCompression* compression, std::string* error,
                      Eigen::MatrixXd* left_out) {
  TrainingForces modes;
  if (!ComputeTrainingForces(setup.assembler(), S_free, op.row_weights, setup.FreeDofVolumes(),
                             options.training, &modes, error)) {
    return false;
  }
  std::vector<TrainingGroup> groups = {{"modes", modes.F, modes.weights, 1.0}};
  const auto discretize_probes = [&](const std::vector<std::string>& names, Eigen::MatrixXd* F) {
    return DiscretizeNamedLoads(names, setup.mesh(), setup.group(), setup.nodal_volumes(),
                                setup.boundary_areas(), options.probe_integration, F, error);
  };
  if (options.num_probe_loads > 0) {
    std::vector<std::string> names;
    for (int j = 1; j <= options.num_probe_loads; ++j) names.push_back("bump:" + std::to_string(j));
    Eigen::MatrixXd probes;
    if (!discretize_probes(names, &probes)) return false;
    if (options.balance_probes) probes = BalancedActingLoads(setup, probes);
    groups.push_back(
        {"probes", RestrictRows(setup.dofs(), probes), Eigen::VectorXd(), options.probe_share});
  }
  if (options.num_smooth_probe_loads > 0) {
    Eigen::MatrixXd smooth;
    if (!discretize_probes(SmoothProbeLoadNames(options.num_smooth_probe_loads), &smooth))
      return false;
    groups.push_back({"smooth probe", RestrictRows(setup.dofs(), smooth), Eigen::VectorXd(),
                      options.smooth_probe_share});
  }
  if (options.known_loads.cols() > 0) {
    groups.push_back({"known", RestrictRows(setup.dofs(), options.known_loads), Eigen::VectorXd(),
                      options.known_share, options.known_weights_by_asymmetry});
  }
  Eigen::MatrixXd responses;
  if (!CombineTrainingGroups(setup, op, groups, training, &responses, error)) return false;
  const int num_forces = static_cast<int>(training->F.cols());
  *compression = ForceCompression{num_forces, num_forces, 1.0};
  if (options.force_compression > 0) {
    *compression = CompressTrainingForces(responses, options.force_compression, &training->F,
                                          &training->weights, left_out);
  } else if (left_out != nullptr) {
    left_out->resize(training->F.rows(), 0);
  }
  training->eigenvalues = modes.eigenvalues;
  training->max_kernel_residual = modes.max_kernel_residual;
  training->num_dofs = modes.num_dofs;
  return true;
}

}  // namespace symmat
