#include "symmat/solver/stiffness_safeguard.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "symmat/scene/evaluate_loads.h"
#include "symmat/symmetry/symmetric_loads.h"

namespace symmat {

constexpr double kSymmetricL2Rel = 1e-9;

bool ApplyStiffnessSafeguard(const StaticSetup& setup, const StiffnessSafeguardOptions& options,
                             Eigen::VectorXd* s, StiffnessSafeguardResult* result,
                             std::string* error) {
  result->step = 1;
  result->worst_ratio = 1;
  result->validation_loads.clear();
  result->worse_at_optimum.clear();
  if (options.num_validation_loads <= 0) return true;
  if (options.steps < 1) {
    *error = "safeguard: steps must be at least 1";
    return false;
  }
  if (options.num_validation_loads > 500) {
    *error =
        "safeguard: at most 500 validation loads of each kind (their seeds 501... stay below "
        "the held-out 1001...)";
    return false;
  }
  for (const std::string& kind : options.kinds)
    for (int k = 0; k < options.num_validation_loads; ++k)
      result->validation_loads.push_back(kind + ":" + std::to_string(501 + k));
  Eigen::MatrixXd loads;
  if (!DiscretizeNamedLoads(result->validation_loads, setup.mesh(), setup.group(),
                            setup.nodal_volumes(), setup.boundary_areas(), setup.load_integration(),
                            &loads, error))
    return false;
  const Eigen::VectorXd ones = Eigen::VectorXd::Ones(s->size());
  std::vector<LoadEvaluation> start, stepped;
  StaticSolver solver(setup);  // one analysis of K for all the steps
  if (!EvaluateLoads(&solver, ones, loads, &start, error)) return false;
  const Eigen::VectorXd optimized = *s;
  for (int k = options.steps; k >= 1; --k) {
    const double t = static_cast<double>(k) / options.steps;
    const Eigen::VectorXd candidate =
        k == options.steps ? optimized : ones + t * (optimized - ones);
    if (!EvaluateLoads(&solver, candidate, loads, &stepped, error)) return false;
    double worst = std::numeric_limits<double>::infinity();
    for (size_t j = 0; j < start.size(); ++j) {
      double load_worst = std::numeric_limits<double>::infinity();
      for (auto measure : {&LoadEvaluation::boundary, &LoadEvaluation::all_boundary}) {
        const double before = (start[j].*measure).l2_rel, after = (stepped[j].*measure).l2_rel;
        // An exactly symmetric answer (a symmetric mesh) stays one, whatever its rounding.
        if (std::max(before, after) < kSymmetricL2Rel) continue;
        load_worst = std::min(load_worst, before / after);
      }
      worst = std::min(worst, load_worst);
      if (k == options.steps && load_worst < options.min_ratio)
        result->worse_at_optimum.push_back(result->validation_loads[j]);
    }
    if (worst >= options.min_ratio) {
      result->step = t;
      result->worst_ratio = std::isfinite(worst) ? worst : 1.0;  // infinite: all symmetric
      *s = candidate;
      return true;
    }
  }
  result->step = 0;
  *s = ones;
  return true;
}

}  // namespace symmat
