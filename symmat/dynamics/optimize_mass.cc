#include "symmat/dynamics/optimize_mass.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <sstream>

#include "symmat/dynamics/acceleration_report.h"
#include "symmat/dynamics/mass_parameterization.h"
#include "symmat/dynamics/rest_acceleration.h"
#include "symmat/fem/dof_map.h"
#include "symmat/scene/loads_on_free_dofs.h"
#include "symmat/symmetry/symmetric_loads.h"

namespace symmat {
namespace {

bool CheckOptions(const MassOptimizationOptions& o, std::string* error) {
  std::ostringstream msg;
  if (!(o.time_step > 0))
    msg << "the time step must be positive (got " << o.time_step << ")";
  else if (!(o.r_min > 0) || !(o.r_min <= 1) || !(o.r_max >= 1))
    msg << "mass bounds need 0 < r_min <= 1 <= r_max (got " << o.r_min << ", " << o.r_max << ")";
  else if (o.weight_fidelity < 0 || o.weight_reg < 0 || o.weight_hinge < 0)
    msg << "weights must be non-negative";
  else if (o.num_random_loads < 0 || o.num_bump_loads < 0 ||
           o.num_random_loads + o.num_bump_loads < 1)
    msg << "need at least one training load";
  else if (o.first_seed < 0 || o.first_seed + o.num_random_loads > 1001)
    msg << "training seeds random:" << o.first_seed << "..."
        << o.first_seed + o.num_random_loads - 1 << " reach the held-out loads random:1001-1020";
  else if (o.max_iterations < 0)
    msg << "the iteration limit must be non-negative";
  else if (o.num_validation_loads < 0 || o.num_validation_loads > 400)
    msg << "num_validation_loads must be in [0, 400] (got " << o.num_validation_loads << ")";
  else if (!(o.min_validation_ratio > 0))
    msg << "min_validation_ratio must be positive";
  else if (std::any_of(o.validation_end_pulls.begin(), o.validation_end_pulls.end(),
                       [](int p) { return p < 1 || p > 100; }))
    msg << "validation_end_pulls: each reach must be a percentage in 1..100";
  else if (o.num_safeguard_steps < 1)
    msg << "num_safeguard_steps must be at least 1";
  else if (!(o.max_frequency_change >= 0) || !(o.max_acceleration_change >= 0))
    msg << "max_frequency_change and max_acceleration_change must be non-negative";
  else if (o.first_seed + std::max(o.num_random_loads, o.num_bump_loads) > 501)
    msg << "training seeds reach the validation loads (seed 501 and up)";
  *error = msg.str();
  return error->empty();
}

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

// Step 3 of OptimizeMass: the largest t whose r(t) passes the validation tests.
bool Safeguard(const StaticSetup& setup, const Eigen::VectorXd& s,
               const MassParameterization& parameterization, const Eigen::VectorXd& q,
               const MassOptimizationOptions& options, MassOptimizationResult* result,
               std::string* error) {
  const int n = options.num_validation_loads;
  for (int k = 0; k < n; ++k)
    result->validation_loads.push_back("random:" + std::to_string(501 + k));
  for (int k = 0; k < n; ++k) result->validation_loads.push_back("bump:" + std::to_string(501 + k));
  std::vector<std::string> pulls;
  for (const std::string& base : SymmetricLoadNames(setup.mesh(), setup.group())) {
    if (base == "gravity") continue;
    for (int percent : options.validation_end_pulls)
      pulls.push_back(base + ":" + std::to_string(percent));
  }
  Eigen::MatrixXd seeded, pull_loads;
  std::vector<std::string> kept;
  if (!DiscretizeNamedLoads(result->validation_loads, setup.mesh(), setup.group(),
                            setup.nodal_volumes(), setup.boundary_areas(), LoadIntegration::kNodal,
                            &seeded, error) ||
      !DiscretizeLoadsOnFreeDofs(setup, pulls, LoadIntegration::kNodal, &pull_loads, &kept,
                                 /*skipped=*/nullptr, error)) {
    return false;
  }
  result->validation_loads.insert(result->validation_loads.end(), kept.begin(), kept.end());
  Eigen::MatrixXd loads(seeded.rows(), seeded.cols() + pull_loads.cols());
  loads.leftCols(seeded.cols()) = seeded;
  loads.rightCols(pull_loads.cols()) = pull_loads;
  constexpr int kFrequencies = 5;
  MassStateReport reference;
  if (!ReportMassState(setup, s, Eigen::VectorXd::Ones(setup.mesh().num_nodes()), options.time_step,
                       loads, kFrequencies, &reference, error)) {
    return false;
  }
  const Eigen::VectorXd ones = Eigen::VectorXd::Ones(q.size());
  const int steps = options.num_safeguard_steps;
  for (int step = steps; step >= 1; --step) {
    const double t = static_cast<double>(step) / steps;
    const Eigen::VectorXd r = parameterization.MassScale(ones + t * (q - ones));
    MassStateReport state;
    if (!ReportMassState(setup, s, r, options.time_step, loads, kFrequencies, &state, error))
      return false;
    std::vector<double> ratios;
    for (size_t j = 0; j < state.loads.size(); ++j) {
      ratios.push_back(reference.loads[j].l2_rel / std::max(state.loads[j].l2_rel, 1e-300));
    }
    const double worst = *std::min_element(ratios.begin(), ratios.end());
    const double frequency_change = LargestFrequencyChange(reference, state);
    const double acceleration_change = LargestPerLoadAccelerationChange(reference, state);
    if (options.progress) {
      std::fprintf(
          stderr,
          "mass safeguard t = %.2f: validation median %.3fx worst %.3fx, eigenfrequencies %.2f%%, "
          "max |a| %.2f%%\n",
          t, Median(ratios), worst, 100 * frequency_change, 100 * acceleration_change);
    }
    if (worst >= options.min_validation_ratio && frequency_change <= options.max_frequency_change &&
        acceleration_change <= options.max_acceleration_change) {
      result->step = t;
      result->r = r;
      result->validation_worst_ratio = worst;
      result->validation_median_ratio = Median(ratios);
      return true;
    }
  }
  result->step = 0;
  result->r = Eigen::VectorXd::Ones(setup.mesh().num_nodes());
  result->validation_worst_ratio = result->validation_median_ratio = 1.0;
  return true;
}

}  // namespace

bool OptimizeMass(const StaticSetup& setup, const Eigen::VectorXd& s,
                  const MassOptimizationOptions& options, MassOptimizationResult* result,
                  std::string* error) {
  if (!CheckOptions(options, error)) {
    *error = "mass optimization: " + *error;
    return false;
  }
  const auto start = std::chrono::steady_clock::now();
  result->training_loads.clear();
  for (int k = 0; k < options.num_random_loads; ++k)
    result->training_loads.push_back("random:" + std::to_string(options.first_seed + k));
  for (int k = 0; k < options.num_bump_loads; ++k)
    result->training_loads.push_back("bump:" + std::to_string(options.first_seed + k));
  if (options.band_loads) {
    for (const std::string& name : BandLoadNames(setup.mesh(), setup.group()))
      result->training_loads.push_back(name);
  }
  Eigen::MatrixXd loads;
  // Lumped like the mass (a = M^-1 f at rest): symmetric densities accelerate symmetrically.
  if (!DiscretizeNamedLoads(result->training_loads, setup.mesh(), setup.group(),
                            setup.nodal_volumes(), setup.boundary_areas(), LoadIntegration::kNodal,
                            &loads, error)) {
    return false;
  }

  RestAccelerationSystem system(setup, s, options.time_step);
  if (!system.Initialize(error)) return false;
  const MassParameterization parameterization(system.lumped_mass(), setup.node_is_fixed());
  const AsymmetryOperator& op = options.samples == SampleSet::kBoundaryNodes
                                    ? setup.boundary_operator()
                                    : setup.volume_operator();
  MassObjective objective(&system, &parameterization, RestrictColumns(setup.dofs(), op.S),
                          op.row_weights, RestrictRows(setup.dofs(), loads), setup.FreeDofVolumes(),
                          options.weight_fidelity, options.weight_reg, options.weight_hinge);
  if (!objective.Initialize(error)) return false;

  Eigen::VectorXd q = Eigen::VectorXd::Ones(parameterization.num_parameters());
  double value = 0;
  if (!objective.EvaluateObjective(q, &value, nullptr, &result->initial_terms, error)) return false;
  BoundedLbfgsOptions lbfgs;
  lbfgs.max_iterations = options.max_iterations;
  lbfgs.function_tolerance = lbfgs.step_tolerance = lbfgs.gradient_tolerance = options.tolerance;
  if (options.progress) {
    lbfgs.callback = [&objective](const IterationState& it) {
      const MassObjectiveTerms& t = objective.last_terms();
      std::fprintf(stderr, "mass %4d  J %.6e  F/F1 %.4e  G %.3e  R %.3e  |pg| %.2e  active %d\n",
                   it.iteration, it.objective, t.asymmetry, t.fidelity, t.regularizer,
                   it.projected_gradient_norm, it.num_active_bounds);
      return true;
    };
  }
  result->summary =
      MinimizeWithBounds(objective, Eigen::VectorXd::Constant(q.size(), options.r_min),
                         Eigen::VectorXd::Constant(q.size(), options.r_max), lbfgs, &q);
  if (!result->summary.success && !objective.last_error().empty()) {
    result->summary.message += ": " + objective.last_error();
  }
  if (!objective.EvaluateObjective(q, &value, nullptr, &result->final_terms, error)) return false;
  result->r = parameterization.MassScale(q);
  result->step = 1;
  result->validation_loads.clear();
  if (options.num_validation_loads > 0 &&
      !Safeguard(setup, s, parameterization, q, options, result, error)) {
    return false;
  }
  result->time_step = options.time_step;
  result->free_mass_before = parameterization.reference_free_mass();
  result->free_mass_after = parameterization.FreeMass(result->r);
  result->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return true;
}

}  // namespace symmat
