#include "examples/cli/mass_step.h"

#include <algorithm>
#include <cstdio>

#include "symmat/dynamics/acceleration_report.h"
#include "symmat/dynamics/mass_material_io.h"

namespace symmat {
namespace cli {
namespace {

double Median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

std::vector<double> ToVector(const Eigen::VectorXd& x) {
  return std::vector<double>(x.data(), x.data() + x.size());
}

}  // namespace

bool RunMassStep(const LoadedScene& scene, const Eigen::VectorXd& s,
                 const std::vector<std::string>& names, const Eigen::MatrixXd& loads,
                 size_t num_named, const MassOptimizationOptions& options,
                 const std::string& output_vtu, nlohmann::json* report, std::string* error) {
  const StaticSetup& setup = *scene.setup;
  MassOptimizationResult result;
  if (!OptimizeMass(setup, s, options, &result, error)) return false;
  std::printf(
      "mass: %d training loads, %d iterations in %.2f s (%s); objective %.4e -> %.4e "
      "(F/F1 %.4f, fidelity %.2e, R %.2e); r in [%.4f, %.4f]\n",
      static_cast<int>(result.training_loads.size()), result.summary.iterations, result.seconds,
      result.summary.message.c_str(), result.summary.initial_objective,
      result.summary.final_objective, result.final_terms.asymmetry, result.final_terms.fidelity,
      result.final_terms.regularizer, result.r.minCoeff(), result.r.maxCoeff());
  const int num_frequencies = 5;
  MassStateReport before, after;
  if (!ReportMassState(setup, s, Eigen::VectorXd::Ones(scene.mesh.num_nodes()), options.time_step,
                       loads, num_frequencies, &before, error) ||
      !ReportMassState(setup, s, result.r, options.time_step, loads, num_frequencies, &after,
                       error)) {
    return false;
  }
  nlohmann::json mass = {{"time_step", result.time_step},
                         {"iterations", result.summary.iterations},
                         {"seconds", result.seconds},
                         {"message", result.summary.message},
                         {"training_loads", result.training_loads},
                         {"r", {{"min", result.r.minCoeff()}, {"max", result.r.maxCoeff()}}},
                         {"safeguard",
                          {{"step", result.step},
                           {"validation_loads", result.validation_loads},
                           {"validation_median_ratio", result.validation_median_ratio},
                           {"validation_worst_ratio", result.validation_worst_ratio}}}};
  if (!result.validation_loads.empty()) {
    std::printf(
        "mass safeguard: r = MassScale(1 + t (q - 1)) with t = %.2f on %d validation loads (median "
        "%.3fx, "
        "worst %.3fx)%s\n",
        result.step, static_cast<int>(result.validation_loads.size()),
        result.validation_median_ratio, result.validation_worst_ratio,
        result.step == 0 ? ": no safe gain, r = 1" : "");
  }
  std::printf("rest-state acceleration (M(r) + h^2 K(s)) a = f, h = %g, stiffness-optimized s:\n",
              options.time_step);
  std::printf("%-14s %14s %14s %9s\n", "load", "l2_rel r = 1", "l2_rel r opt", "ratio");
  std::vector<double> held_out;
  for (size_t j = 0; j < names.size(); ++j) {
    const double ratio = before.loads[j].l2_rel / std::max(after.loads[j].l2_rel, 1e-300);
    if (j >= num_named) held_out.push_back(ratio);
    std::printf("%-14s %14.4e %14.4e %8.3fx%s\n", names[j].c_str(), before.loads[j].l2_rel,
                after.loads[j].l2_rel, ratio, j >= num_named ? "  (held out)" : "");
    mass["loads"][names[j]] = {{"held_out", j >= num_named},
                               {"l2_rel_before", before.loads[j].l2_rel},
                               {"l2_rel_after", after.loads[j].l2_rel},
                               {"ratio", ratio}};
  }
  const double worst = held_out.empty() ? 0.0 : *std::min_element(held_out.begin(), held_out.end());
  const double max_a_change = after.max_acceleration / before.max_acceleration - 1;
  const double per_load_a_change = LargestPerLoadAccelerationChange(before, after);
  const double mass_change = after.free_mass / before.free_mass - 1;
  const double omega_change = LargestFrequencyChange(before, after);
  std::printf(
      "held-out random loads: median %.3fx, worst %.3fx; max |a| %+.3f%% (each load's within "
      "%.3f%%); "
      "free-node mass %+.2e; 5 lowest eigenfrequencies within %.3f%%\n",
      Median(held_out), worst, 100 * max_a_change, 100 * per_load_a_change, mass_change,
      100 * omega_change);
  mass["summary"] = {{"median_held_out_ratio", Median(held_out)},
                     {"worst_held_out_ratio", worst},
                     {"max_acceleration_change", max_a_change},
                     {"max_per_load_acceleration_change", per_load_a_change},
                     {"free_mass_change", mass_change},
                     {"max_eigenfrequency_change", omega_change},
                     {"omega_before", ToVector(before.omega)},
                     {"omega_after", ToVector(after.omega)}};
  (*report)["mass"] = mass;
  if (!output_vtu.empty()) {
    if (!WriteMassScale(output_vtu, result.r, result.time_step, error)) return false;
    std::printf("added mass_scale (h = %g) to %s\n", result.time_step, output_vtu.c_str());
  }
  return true;
}

}  // namespace cli
}  // namespace symmat
