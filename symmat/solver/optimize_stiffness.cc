#include "symmat/solver/optimize_stiffness.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <ceres/ceres.h>

#include "symmat/energy/asymmetry_energy.h"
#include "symmat/energy/asymmetry_residual.h"
#include "symmat/energy/regularizer.h"
#include "symmat/energy/static_objective.h"
#include "symmat/scene/loads_on_free_dofs.h"
#include "symmat/solver/left_out_directions.h"
#include "symmat/solver/training_set.h"
#include "symmat/symmetry/symmetric_loads.h"

namespace symmat {
namespace {

double SecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// The guard loads on the free dofs (num_free by L) and their names: the end pulls of
// options.end_pull_guards that load a free dof (L-BFGS-B only), then options.guard_loads; the
// end pulls left out go to *skipped.
bool BuildGuardLoads(const StaticSetup& setup, const StiffnessOptimizationOptions& options,
                     Eigen::MatrixXd* guards, std::vector<std::string>* names,
                     std::vector<std::string>* skipped, std::string* error) {
  std::vector<std::string> pulls;
  if (options.solver == StiffnessSolver::kLbfgsb) {
    for (int percent : options.end_pull_guards)
      pulls.push_back("outward:" + std::to_string(percent));
  }
  Eigen::MatrixXd pull_forces, user_forces;
  if (!DiscretizeLoadsOnFreeDofs(setup, pulls, setup.load_integration(), &pull_forces, names,
                                 skipped, error)) {
    *error = "end-pull guards: " + *error;
    return false;
  }
  if (!DiscretizeNamedLoads(options.guard_loads, setup.mesh(), setup.group(), setup.nodal_volumes(),
                            setup.boundary_areas(), setup.load_integration(), &user_forces,
                            error)) {
    *error = "guard loads: " + *error;
    return false;
  }
  pull_forces = RestrictRows(setup.dofs(), pull_forces);
  user_forces = RestrictRows(setup.dofs(), user_forces);
  names->insert(names->end(), options.guard_loads.begin(), options.guard_loads.end());
  guards->resize(pull_forces.rows(), pull_forces.cols() + user_forces.cols());
  guards->leftCols(pull_forces.cols()) = pull_forces;
  guards->rightCols(user_forces.cols()) = user_forces;
  return true;
}

// The objective at the trust-region iterate after Ceres' iteration `it`: Ceres reports the
// rejected candidate's cost for an unsuccessful step, where the iterate stays where it was.
// (Ceres' cost is half the sum of squares.)
double IterateObjective(const ceres::IterationSummary& it, double previous) {
  return it.step_is_successful ? 2.0 * it.cost : previous;
}

// A progress line per trust-region iteration while Ceres runs (every iteration up to 10, then
// every 10th), as RunLbfgsb prints them; needs update_state_every_iteration so that s is current.
class TrustRegionProgress : public ceres::IterationCallback {
 public:
  TrustRegionProgress(const Eigen::VectorXd* s, double s_min, double s_max)
      : s_(s), s_min_(s_min), s_max_(s_max) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& it) override {
    objective_ = IterateObjective(it, objective_);
    if (it.iteration > 10 && it.iteration % 10 != 0) return ceres::SOLVER_CONTINUE;
    const int active = static_cast<int>((s_->array() <= s_min_ || s_->array() >= s_max_).count());
    std::fprintf(stderr, "  iter %4d  objective %.6e  |proj g| %.3e  active bounds %6d  %.2f s%s\n",
                 it.iteration, objective_, it.gradient_max_norm, active,
                 it.cumulative_time_in_seconds, it.step_is_successful ? "" : "  (step rejected)");
    return ceres::SOLVER_CONTINUE;
  }

 private:
  const Eigen::VectorXd* s_;
  const double s_min_, s_max_;
  double objective_ = 0;
};

bool RunTrustRegion(AsymmetryEnergy* energy, const Regularizer& regularizer,
                    const StiffnessOptimizationOptions& options,
                    StiffnessOptimizationResult* result, std::string* error) {
  std::unique_ptr<AsymmetryResidual> residual =
      AsymmetryResidual::Create(energy, options.max_jacobian_entries, error);
  if (!residual) return false;
  const int num_tets = energy->num_tets();
  Eigen::VectorXd& s = result->s;
  ceres::Problem::Options problem_options;
  problem_options.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  ceres::Problem problem(problem_options);
  std::vector<double*> blocks(num_tets);
  for (int e = 0; e < num_tets; ++e) blocks[e] = &s[e];
  problem.AddResidualBlock(residual.get(), nullptr, blocks);
  std::vector<std::unique_ptr<RegularizerResidual>> reg_terms;
  for (int e = 0; e < num_tets; ++e) {
    reg_terms.push_back(
        std::make_unique<RegularizerResidual>(options.weight_reg, regularizer.relative_volume(e)));
    problem.AddResidualBlock(reg_terms.back().get(), nullptr, &s[e]);
    problem.SetParameterLowerBound(&s[e], 0, options.s_min);
    problem.SetParameterUpperBound(&s[e], 0, options.s_max);
  }
  ceres::Solver::Options solver_options;
  solver_options.minimizer_type = ceres::TRUST_REGION;
  solver_options.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  solver_options.linear_solver_type = ceres::CGNR;
  solver_options.preconditioner_type = ceres::JACOBI;
  solver_options.max_num_iterations = options.max_iterations;
  if (options.max_seconds > 0) solver_options.max_solver_time_in_seconds = options.max_seconds;
  solver_options.function_tolerance = options.tolerance;
  solver_options.parameter_tolerance = options.tolerance;
  solver_options.gradient_tolerance = options.tolerance;
  solver_options.minimizer_progress_to_stdout = false;
  solver_options.logging_type = ceres::SILENT;
  solver_options.num_threads = 2;
  TrustRegionProgress progress(&s, options.s_min, options.s_max);
  if (options.progress) {
    solver_options.update_state_every_iteration = true;
    solver_options.callbacks.push_back(&progress);
  }
  ceres::Solver::Summary summary;
  ceres::Solve(solver_options, &problem, &summary);
  double objective = 0;
  for (const ceres::IterationSummary& it : summary.iterations) {
    objective = IterateObjective(it, objective);
    result->summary.objective_history.push_back(objective);
  }
  result->summary.iterations = static_cast<int>(summary.iterations.size()) - 1;
  result->summary.evaluations = summary.num_successful_steps + summary.num_unsuccessful_steps + 1;
  result->summary.initial_objective = 2.0 * summary.initial_cost;
  result->summary.final_objective = 2.0 * summary.final_cost;
  result->summary.success = summary.IsSolutionUsable();
  result->summary.message = summary.message;
  result->summary.seconds = summary.total_time_in_seconds;
  return true;
}

const AsymmetryOperator& TrainingOperator(const StaticSetup& setup, TrainingSamples samples) {
  switch (samples) {
    case TrainingSamples::kDomainBoundary:
      return setup.boundary_operator();
    case TrainingSamples::kDomainVolume:
      return setup.volume_operator();
    case TrainingSamples::kWholeMesh:
      break;
  }
  return setup.node_operator();
}

// L-BFGS-B on F/F(1) + w_r R (+ w_g P with guard loads) from *s, for at most max_iterations
// within max_seconds (0: no limit), stopped early when keep_going (if set) returns false; the
// progress lines number the iterations from first_iteration and time them from opt_start.
SolverSummary RunLbfgsb(AsymmetryEnergy& energy, const Regularizer& regularizer,
                        const StiffnessOptimizationOptions& options,
                        const Eigen::VectorXd& preconditioner,
                        std::chrono::steady_clock::time_point opt_start, int first_iteration,
                        int max_iterations, double max_seconds,
                        const std::function<bool(const IterationState&)>& keep_going,
                        Eigen::VectorXd* s) {
  BoundedLbfgsOptions lbfgs;
  lbfgs.max_iterations = max_iterations;
  lbfgs.max_seconds = max_seconds;
  lbfgs.memory = options.lbfgs_memory;
  lbfgs.function_tolerance = lbfgs.step_tolerance = lbfgs.gradient_tolerance = options.tolerance;
  lbfgs.preconditioner = preconditioner;
  const bool progress = options.progress;
  lbfgs.callback = [=](const IterationState& it) {
    // Every iteration up to 10, then every 10th.
    if (progress && (it.iteration <= 10 || it.iteration % 10 == 0)) {
      std::fprintf(stderr, "  iter %4d  objective %.6e  |proj g| %.3e  active bounds %6d  %.2f s\n",
                   first_iteration + it.iteration, it.objective, it.projected_gradient_norm,
                   it.num_active_bounds, SecondsSince(opt_start));
    }
    return !keep_going || keep_going(it);
  };
  const StaticObjective objective(&energy, &regularizer, options.weight_reg);
  const int num_tets = static_cast<int>(s->size());
  const Eigen::VectorXd lower = Eigen::VectorXd::Constant(num_tets, options.s_min);
  const Eigen::VectorXd upper = Eigen::VectorXd::Constant(num_tets, options.s_max);
  SolverSummary summary = MinimizeWithBounds(objective, lower, upper, lbfgs, s);
  if (!summary.success && !objective.last_error().empty()) {
    summary.message += ": " + objective.last_error();
  }
  return summary;
}

// Appends a second run to *first: the counts add up, the history continues with the second run's
// initial value (the objective it minimizes differs), the message and success are the second's,
// after `label`.
void AppendRun(const SolverSummary& second, const std::string& label, SolverSummary* first) {
  first->iterations += second.iterations;
  first->evaluations += second.evaluations;
  first->final_objective = second.final_objective;
  first->objective_history.insert(first->objective_history.end(), second.objective_history.begin(),
                                  second.objective_history.end());
  first->seconds += second.seconds;
  first->success = second.success;
  first->message = label + second.message;
}

// What is left of options.max_seconds since opt_start, for BoundedLbfgsOptions::max_seconds:
// 0 (no limit) without a budget, and never 0 or below with one, so that a run that starts out of
// time stops after its first iteration.
double SecondsLeft(const StiffnessOptimizationOptions& options,
                   std::chrono::steady_clock::time_point opt_start) {
  if (options.max_seconds <= 0) return 0;
  return std::max(options.max_seconds - SecondsSince(opt_start), 1e-9);
}

bool TimeLeft(const StiffnessOptimizationOptions& options,
              std::chrono::steady_clock::time_point opt_start) {
  return options.max_seconds <= 0 || SecondsSince(opt_start) < options.max_seconds;
}

// L-BFGS-B from result->s on *energy, within one budget of options.max_iterations, watching the
// directions compression left out (left_out_directions.h): a run stops at a check
// (every compression_check_interval iterations) that finds them above compression_check_ratio of
// the kept forces' asymmetry, or ends on its own and is checked at its result. Then the leading
// ones join result->training and *energy's forces, and the run goes on from its iterate;
// *summary gets the runs, appended.
bool RunWatchingLeftOut(AsymmetryEnergy* energy, LeftOutDirections* left_out,
                        const Regularizer& regularizer, const StiffnessOptimizationOptions& options,
                        const Eigen::VectorXd& preconditioner,
                        std::chrono::steady_clock::time_point opt_start, int first_iteration,
                        StiffnessOptimizationResult* result, SolverSummary* summary,
                        std::string* error) {
  const double max_ratio = options.compression_check_ratio;
  const bool watch = max_ratio > 0 && left_out->size() > 0;
  const int interval = std::max(1, options.compression_check_interval);
  int used = 0;
  for (bool first_run = true;; first_run = false) {
    bool exceeded = false;
    const auto measure = [&](const Eigen::VectorXd& s, std::string* measure_error) {
      if (!left_out->Measure(*energy, s, measure_error)) return false;
      exceeded = left_out->ratio() > max_ratio;
      return true;
    };
    std::string check_error;
    std::function<bool(const IterationState&)> check;  // none without the watch
    if (watch) {
      check = [&](const IterationState& it) {
        return it.iteration % interval != 0 || (measure(it.x, &check_error) && !exceeded);
      };
    }
    const double seconds_left = SecondsLeft(options, opt_start);
    const SolverSummary run =
        RunLbfgsb(*energy, regularizer, options, preconditioner, opt_start, first_iteration + used,
                  options.max_iterations - used, seconds_left, check, &result->s);
    if (!check_error.empty()) {
      *error = "measuring the directions compression left out: " + check_error;
      return false;
    }
    if (first_run) {
      *summary = run;
    } else {
      AppendRun(run, "with directions compression had left out: ", summary);
    }
    used += run.iterations;
    if (!watch) return true;
    if (!exceeded && !measure(result->s, error)) return false;
    const bool time_left = TimeLeft(options, opt_start);
    if (!exceeded || !run.success || used >= options.max_iterations || !time_left) return true;
    const double ratio = left_out->ratio();
    // Down to half the allowed ratio, so that the next check does not come at once.
    const int moved =
        left_out->PromoteInto(0.5 * max_ratio, &result->training.F, &result->training.weights);
    result->compression.num_promoted += moved;
    if (options.progress) {
      std::fprintf(stderr,
                   "  compression: at iteration %d the directions left out carry %.3f x the kept "
                   "forces' asymmetry; %d of them join the training set (%d forces)\n",
                   first_iteration + used, ratio, moved,
                   static_cast<int>(result->training.F.cols()));
    }
    energy->SetForces(result->training.F, result->training.weights);
    if (!energy->Initialize(error)) return false;
  }
}

// GuardActivation::kOnViolation, after the unguarded run that left result->s: the hinge is
// zero, with a zero gradient, wherever no guard load is more asymmetric than at s = 1, and there
// that result stands for the guarded objective too. Otherwise a second run minimizes the
// guarded objective from the better start of the two: that result, or s = 1 when the hinge
// makes it worse than s = 1 (a short first run can leave a guard load several times as
// asymmetric).
bool ContinueWithGuards(AsymmetryEnergy* guarded, LeftOutDirections* left_out,
                        const Regularizer& regularizer, const StiffnessOptimizationOptions& options,
                        const Eigen::VectorXd& preconditioner,
                        std::chrono::steady_clock::time_point opt_start,
                        StiffnessOptimizationResult* result, std::string* error) {
  double value;
  if (!guarded->Evaluate(result->s, &value, nullptr, error)) return false;
  const double worst_ratio = guarded->last_guard_ratios().maxCoeff();
  const bool time_left = TimeLeft(options, opt_start);
  if (!result->summary.success || !time_left || !(worst_ratio > 1.0)) return true;
  result->guards_activated = true;
  result->guard_activation_iteration = result->summary.iterations;
  const double guarded_objective = value + options.weight_reg * regularizer.Value(result->s);
  result->guards_restarted = guarded_objective > result->summary.initial_objective;
  if (result->guards_restarted) result->s.setOnes();
  if (options.progress) {
    std::fprintf(stderr,
                 "  guards on (the most asymmetric guard load is at %.3f x A(1)), from %s\n",
                 worst_ratio, result->guards_restarted ? "s = 1" : "the unguarded result");
  }
  SolverSummary guarded_runs;
  if (!RunWatchingLeftOut(guarded, left_out, regularizer, options, preconditioner, opt_start,
                          result->summary.iterations, result, &guarded_runs, error))
    return false;
  AppendRun(guarded_runs, "with the guards on: ", &result->summary);
  return true;
}

}  // namespace

bool OptimizeStiffness(const StaticSetup& setup, const StiffnessOptimizationOptions& options,
                       StiffnessOptimizationResult* result, std::string* error) {
  if (!(options.s_min > 0) || !(options.s_min <= options.s_max) || !(options.s_max >= 1.0)) {
    std::ostringstream msg;
    msg << "bounds: need 0 < s_min <= s_max and s_max >= 1 (the start s = 1 must be feasible); got "
           "s_min = "
        << options.s_min << ", s_max = " << options.s_max;
    *error = msg.str();
    return false;
  }
  if (!(options.force_compression >= 0 && options.force_compression < 1)) {
    *error = "force_compression must be in [0, 1)";
    return false;
  }
  if (!(options.weight_reg >= 0)) {
    *error = "weight_reg must be non-negative";
    return false;
  }
  if (!(options.guard_weight >= 0)) {
    *error = "guard_weight must be non-negative";
    return false;
  }
  if (!options.guard_loads.empty() && options.solver == StiffnessSolver::kTrustRegion) {
    *error = "guard loads need the L-BFGS-B solver (the residual form has no guard penalty)";
    return false;
  }
  const auto start = std::chrono::steady_clock::now();
  const AsymmetryOperator& op = TrainingOperator(setup, options.samples);
  const Eigen::SparseMatrix<double> S_free = RestrictColumns(setup.dofs(), op.S);
  Eigen::MatrixXd left_out_forces;
  if (!BuildTrainingSet(setup, op, S_free, options, &result->training, &result->compression, error,
                        &left_out_forces)) {
    return false;
  }
  LeftOutDirections left_out(std::move(left_out_forces));
  result->training_seconds = SecondsSince(start);

  const auto opt_start = std::chrono::steady_clock::now();
  Eigen::MatrixXd guards;
  if (!BuildGuardLoads(setup, options, &guards, &result->guard_names, &result->skipped_end_pulls,
                       error)) {
    return false;
  }
  // With weight 0 the guards are only reported, so there is no second run to make.
  const bool guards_later = guards.cols() > 0 && options.guard_weight > 0 &&
                            options.guard_activation == GuardActivation::kOnViolation;
  auto make_energy = [&](bool with_guards) {
    auto energy =
        std::make_unique<AsymmetryEnergy>(setup.mesh(), &setup.assembler(), S_free, op.row_weights,
                                          result->training.F, result->training.weights);
    if (with_guards) energy->SetGuardLoads(guards, options.guard_weight);
    return energy;
  };
  std::unique_ptr<AsymmetryEnergy> energy = make_energy(guards.cols() > 0 && !guards_later);
  if (!energy->Initialize(error)) return false;
  result->factor_nnz = energy->factor_nnz();
  const Regularizer regularizer(setup.tet_volumes());
  const int num_tets = setup.mesh().num_tets();
  result->s = Eigen::VectorXd::Ones(num_tets);

  if (options.solver == StiffnessSolver::kTrustRegion) {
    if (!RunTrustRegion(energy.get(), regularizer, options, result, error)) return false;
  } else {
    Eigen::VectorXd preconditioner;
    if (options.precondition) {
      Eigen::VectorXd diagonal;
      if (!energy->GaussNewtonDiagonal(result->s, options.preconditioner_probes, 1, &diagonal,
                                       error))
        return false;
      // Never let the preconditioner go below the regularizer's curvature, so an element the
      // asymmetry does not see keeps a sensible scale.
      preconditioner = diagonal + options.weight_reg * regularizer.HessianDiagonal() +
                       Eigen::VectorXd::Constant(num_tets, 1e-3 * diagonal.mean());
    }
    if (!RunWatchingLeftOut(energy.get(), &left_out, regularizer, options, preconditioner,
                            opt_start, 0, result, &result->summary, error))
      return false;
    if (guards_later) {
      // The guards join the unguarded energy, which keeps its analysis of K.
      energy->SetGuardLoads(guards, options.guard_weight);
      if (!energy->Initialize(error)) return false;
      if (!ContinueWithGuards(energy.get(), &left_out, regularizer, options, preconditioner,
                              opt_start, result, error))
        return false;
    }
  }
  // The final values at the optimizer's s, then the safeguard (with its own factorizations, so
  // the energy's is released first); only a stepped-back s needs them evaluated again.
  auto record_final_values = [&] {
    std::string ignored;
    if (energy->Evaluate(result->s, &result->final_asymmetry, nullptr, &ignored)) {
      result->guard_ratios = energy->last_guard_ratios();
      result->final_guard_penalty = energy->last_guard_penalty();
      result->final_asymmetry -= options.guard_weight * result->final_guard_penalty;
      result->final_regularizer = regularizer.Value(result->s);
      if (left_out.Measure(*energy, result->s, &ignored))
        result->compression.left_out_ratio = left_out.ratio();
    }
  };
  // The optimization's time counts the safeguard, not the evaluations of the final values.
  result->optimization_seconds = SecondsSince(opt_start);
  record_final_values();
  if (options.safeguard.num_validation_loads > 0) {
    energy.reset();
    const auto safeguard_start = std::chrono::steady_clock::now();
    if (!ApplyStiffnessSafeguard(setup, options.safeguard, &result->s, &result->safeguard, error))
      return false;
    result->optimization_seconds += SecondsSince(safeguard_start);
    if (result->safeguard.step < 1) {
      energy = make_energy(guards.cols() > 0);
      if (!energy->Initialize(error)) return false;
      record_final_values();
    }
  }
  return true;
}

}  // namespace symmat
