// symmat_optimize: per-element Young's modulus scales that make a mesh answer symmetric loads
// symmetrically.
//
// Minimizes  F(s)/F(1) + w_r R(s)  over  s_min <= s_e <= s_max  from s = 1 (METHOD.md section 6),
// where F sums the asymmetry of the static responses to N training forces, the lowest symmetric
// modes of the mesh (section 5), and R keeps s near 1. Reports the asymmetry before and after on
// the scene's named loads and on --num_held_out random smooth symmetric loads that training never
// saw, and writes the material (cell data stiffness_scale) for any FEM code to use.
//
//   symmat_optimize                               # the built-in cuboid scene
//   symmat_optimize --scene=scenes/fan_2k.json --output=fan.vtu --report=fan.json
//   symmat_optimize --solver=trust_region --scene=scenes/cuboid_1k.json
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include <gflags/gflags.h>
#include <glog/logging.h>

#include "examples/cli/mass_step.h"
#include "examples/cli/report.h"
#include "examples/cli/scene_flags.h"
#include "symmat/solver/optimize_stiffness.h"
#include "symmat/symmetry/symmetric_loads.h"

DEFINE_int32(num_forces, 40, "Number of training forces (lowest symmetric modes).");
DEFINE_double(weight_reg, 0.1, "Weight w_r of the regularizer R(s) = sum vol_e (s_e - 1)^2 / V.");
DEFINE_double(s_min, 0.01, "Lower bound of the stiffness scale.");
DEFINE_double(s_max, 1.0,
              "Upper bound of the stiffness scale (>= 1: the start s = 1 must be feasible).");
DEFINE_string(solver, "lbfgsb",
              "Options are: lbfgsb (bounded L-BFGS-B with a diagonal preconditioner, any size), "
              "trust_region (Ceres Levenberg-Marquardt with bounds, small scenes).");
DEFINE_int32(max_iterations, 500, "Iteration limit.");
DEFINE_double(time_limit, 0,
              "Wall-clock budget of the optimization in seconds (0: none); the best s so far "
              "is the result.");
DEFINE_double(tolerance, 1e-7,
              "Tolerance on the objective change, the step and the projected gradient.");
DEFINE_string(samples, "volume",
              "Training samples. Options are: volume (every node of the fundamental domain), "
              "boundary (its boundary nodes, as in the paper), mesh (every node of the mesh).");
DEFINE_string(force_model, "density",
              "Training forces. Options are: density (mode read as a force density, f = W_v z), "
              "nodal (mode used as nodal forces, as in the paper).");
DEFINE_int32(num_probe_loads, 30,
             "Smooth symmetric bump loads (bump:1...) trained beside the modes.");
DEFINE_double(probe_share, 1.0, "Share of the probe loads in F(1), relative to the modes.");
DEFINE_int32(num_smooth_probe_loads, 10,
             "Random smooth symmetric loads trained beside the modes and bumps: this many "
             "random:2001... (quadratic polynomials) and as many field:2001... (random fields).");
DEFINE_double(smooth_probe_share, 2.0,
              "Share of the smooth probe loads in F(1), relative to the modes.");
DEFINE_string(probe_integration, "nodal",
              "How the probe bumps become nodal forces: nodal (lumped) or consistent (the "
              "Galerkin load; --load_integration names the other loads').");
DEFINE_bool(balance_probes, false,
            "Take the asymmetric part of each probe's net force and moment out before training: "
            "the material then answers the mesh's asymmetry, not the lumping of the bumps "
            "(for smooth loads on a part held by a slender support; BUILD_NOTES.md).");
DEFINE_string(end_pull_guards, "default",
              "Guard loads outward:P, radial pulls on the outer P percent of the distance from "
              "the plane or axis, comma-separated P (lbfgsb; pulls on fixed ends are skipped); "
              "'default' for the measured set 10,15,20,30,35,45,60 (BUILD_NOTES.md); 'none': no "
              "end-pull guards.");
DEFINE_string(guard_loads, "",
              "Further loads that must not get more asymmetric than at s = 1, comma-separated "
              "load names (e.g. outward, band:6, tip:3); a hinge penalty keeps them (lbfgsb). "
              "Empty: none.");
DEFINE_double(guard_weight, 0.3, "Weight of the hinge penalty on the guard loads.");
DEFINE_string(guard_activation, "on_violation",
              "When the guard loads' hinge enters the objective. Options are: always (from "
              "s = 1), on_violation (after an unguarded run, and only if a guard load got more "
              "asymmetric there: a second run from its result then keeps them).");
DEFINE_int32(lbfgs_memory, 10, "L-BFGS-B: number of correction pairs.");
DEFINE_double(force_compression, 1e-4,
              "Keep the directions of the training forces that carry a share 1 - this of the "
              "asymmetry energy at s = 1 (0: keep all forces as they are); the others are "
              "watched (--compression_check_ratio).");
DEFINE_double(compression_check_ratio, 0.05,
              "Watch the directions --force_compression left out: when their asymmetry exceeds "
              "this times the kept forces' at a check, the leading ones join the training set "
              "and the run goes on (0: no checks).");
DEFINE_int32(compression_check_interval, 50,
             "Iterations between the checks of --compression_check_ratio (and one when a run "
             "ends).");
DEFINE_bool(precondition, true, "Use the Gauss-Newton diagonal preconditioner (Appendix B).");
DEFINE_string(train_on_loads, "scene",
              "Train on the named loads beside the modes. Options are: scene (the scene file's "
              "train_on_loads), true, false.");
DEFINE_string(known_load_weights, "response",
              "Weights of the named loads trained on (--train_on_loads). Options are: response "
              "(1 / |u_i(1)|^2: each counts by its squared relative asymmetry, as the probes), "
              "asymmetry (1 / A_i(1): each counts by its own reduction).");
DEFINE_int32(num_held_out, 20,
             "Random smooth symmetric loads (seeds 1001...) for the held-out report.");
DEFINE_bool(progress, true, "Print one line per iteration.");

// Mass step for dynamics (issue 5, METHOD.md section 7), opt-in.
DEFINE_bool(
    optimize_mass, false,
    "After the stiffness, optimize per-node mass scales r for symmetric rest-state accelerations "
    "(M(r) + h^2 K(s)) a = f; adds point data mass_scale and mass_time_step to --output.");
DEFINE_double(mass_time_step, 0.01,
              "Time step h the mass scale is trained for (it holds at this h only).");
DEFINE_double(r_min, 0.2, "Lower bound of the mass scale.");
DEFINE_double(r_max, 5.0, "Upper bound of the mass scale.");
DEFINE_double(mass_weight_fidelity, 30.0,
              "Weight of the fidelity to the unscaled training accelerations.");
DEFINE_double(mass_weight_reg, 0.1, "Weight of the mass regularizer sum m_n (r_n - 1)^2 / m_free.");
DEFINE_double(mass_weight_hinge, 100.0,
              "Weight of the penalty on training loads whose asymmetry grows.");
DEFINE_bool(mass_band_loads, true, "Also train the mass step on the band loads (band:0...band:8).");
DEFINE_string(mass_samples, "boundary",
              "Where the mass step samples the acceleration asymmetry. Options are: boundary (the "
              "boundary nodes of "
              "the fundamental domain, as the reports), volume (all its nodes).");
DEFINE_int32(validation_loads, 40,
             "Safeguard of the static step: validation loads of each of --validation_kinds, seeds "
             "501..., this many of each (at most 500); s steps back towards 1 until none of them "
             "gets worse (0: none).");
DEFINE_string(validation_kinds, "random,field,surface",
              "Safeguard of the static step: the families of its validation loads, "
              "comma-separated, of the families with seeds: random, surface, field, bump, tip "
              "(seeds 501...).");
DEFINE_int32(safeguard_steps, 10,
             "Safeguard of the static step: the steps t = k / this that it tries.");
DEFINE_double(validation_min_ratio, 1.0,
              "Safeguard of the static step: the least accepted ratio l2_rel(s = 1) / l2_rel(s) "
              "of a validation load.");
DEFINE_int32(mass_safeguard_steps, 10,
             "Safeguard of the mass step: the steps t = k / this that it tries.");
DEFINE_int32(mass_random_loads, 40,
             "Training loads random:1... (must stay below the held-out 1001).");
DEFINE_int32(mass_bump_loads, 20, "Training loads bump:1...");
DEFINE_int32(mass_validation_loads, 40,
             "Safeguard of the mass step: validation loads random:501... and bump:501..., this "
             "many of each, beside the end loads of --mass_validation_end_pulls; r steps back "
             "towards 1 until none of them gets worse than --mass_validation_min_ratio allows "
             "(0: no safeguard).");
DEFINE_string(mass_validation_end_pulls, "default",
              "Safeguard of the mass step: also validate on down_ends:P, outward:P and (under a "
              "rotation) spin:P, comma-separated P; 'default' for 10,20,35,60 (BUILD_NOTES.md, "
              "\"Mass step\"); 'none': the seeded validation loads only.");
DEFINE_double(mass_validation_min_ratio, 0.98,
              "Safeguard of the mass step: the least accepted ratio l2_rel(r = 1) / l2_rel(r) of a "
              "validation load.");
DEFINE_double(mass_max_acceleration_change, 0.025,
              "Safeguard of the mass step: the largest accepted relative change of a validation "
              "load's largest |a|.");
DEFINE_double(mass_max_frequency_change, 0.015,
              "Safeguard of the mass step: the largest accepted relative change of the five lowest "
              "eigenfrequencies.");
DEFINE_int32(mass_max_iterations, 200, "Iteration limit of the mass step.");

namespace {

using namespace symmat;

int Fail(const std::string& message) {
  std::fprintf(stderr, "symmat_optimize: error: %s\n", message.c_str());
  return 1;
}

// The reaches P of end loads (down_ends:P, outward:P, spin:P) in flag --NAME: "default" for
// `defaults`, "none", or comma-separated percentages in 1..100.
bool ParseReaches(const std::string& name, const std::string& value,
                  const std::vector<int>& defaults, std::vector<int>* reaches, std::string* error) {
  reaches->clear();
  if (value == "default") {
    *reaches = defaults;
    return true;
  }
  if (value == "none") return true;
  std::stringstream percents(value);
  for (std::string token; std::getline(percents, token, ',');) {
    const bool digits = !token.empty() && token.size() <= 3 &&
                        token.find_first_not_of("0123456789") == std::string::npos;
    const int percent = digits ? std::atoi(token.c_str()) : 0;
    if (percent < 1 || percent > 100) {
      *error = "--" + name + ": '" + token +
               "' is not a percentage in 1..100 (expected e.g. 10,20,30, default or none)";
      return false;
    }
    reaches->push_back(percent);
  }
  return true;
}

bool ParseOptions(StiffnessOptimizationOptions* options, std::string* error) {
  options->training.num_forces = FLAGS_num_forces;
  options->weight_reg = FLAGS_weight_reg;
  options->s_min = FLAGS_s_min;
  options->s_max = FLAGS_s_max;
  options->max_iterations = FLAGS_max_iterations;
  options->max_seconds = FLAGS_time_limit;
  options->tolerance = FLAGS_tolerance;
  options->precondition = FLAGS_precondition;
  options->force_compression = FLAGS_force_compression;
  options->compression_check_ratio = FLAGS_compression_check_ratio;
  options->compression_check_interval = FLAGS_compression_check_interval;
  options->lbfgs_memory = FLAGS_lbfgs_memory;
  options->num_probe_loads = FLAGS_num_probe_loads;
  options->probe_share = FLAGS_probe_share;
  options->num_smooth_probe_loads = FLAGS_num_smooth_probe_loads;
  options->smooth_probe_share = FLAGS_smooth_probe_share;
  if (!ParseLoadIntegration(FLAGS_probe_integration, &options->probe_integration)) {
    *error =
        "--probe_integration: expected consistent or nodal, got '" + FLAGS_probe_integration + "'";
    return false;
  }
  options->balance_probes = FLAGS_balance_probes;
  options->guard_weight = FLAGS_guard_weight;
  if (!(FLAGS_guard_weight >= 0)) return *error = "--guard_weight must be non-negative", false;
  if (FLAGS_guard_activation == "always") {
    options->guard_activation = GuardActivation::kAlways;
  } else if (FLAGS_guard_activation == "on_violation") {
    options->guard_activation = GuardActivation::kOnViolation;
  } else {
    return *error = "--guard_activation: expected always or on_violation, got '" +
                    FLAGS_guard_activation + "'",
           false;
  }
  options->guard_loads.clear();
  std::stringstream guard_list(FLAGS_guard_loads);
  for (std::string name; std::getline(guard_list, name, ',');) {
    if (!name.empty()) options->guard_loads.push_back(name);
  }
  if (!ParseReaches("end_pull_guards", FLAGS_end_pull_guards,
                    StiffnessOptimizationOptions::kEndPullGuards, &options->end_pull_guards,
                    error)) {
    return false;
  }
  options->progress = FLAGS_progress;
  if (FLAGS_num_forces < 1) return *error = "--num_forces must be at least 1", false;
  if (FLAGS_num_probe_loads < 0) return *error = "--num_probe_loads must be non-negative", false;
  if (FLAGS_num_smooth_probe_loads < 0)
    return *error = "--num_smooth_probe_loads must be non-negative", false;
  if (!(FLAGS_probe_share > 0) || !std::isfinite(FLAGS_probe_share))
    return *error = "--probe_share must be positive", false;
  if (!(FLAGS_smooth_probe_share > 0) || !std::isfinite(FLAGS_smooth_probe_share))
    return *error = "--smooth_probe_share must be positive", false;
  if (FLAGS_max_iterations < 0) return *error = "--max_iterations must be non-negative", false;
  if (!(FLAGS_time_limit >= 0)) return *error = "--time_limit must be non-negative", false;
  if (!(FLAGS_force_compression >= 0 && FLAGS_force_compression < 1)) {
    return *error = "--force_compression must be in [0, 1)", false;
  }
  if (!(FLAGS_compression_check_ratio >= 0) || !std::isfinite(FLAGS_compression_check_ratio))
    return *error = "--compression_check_ratio must be non-negative", false;
  if (FLAGS_compression_check_interval < 1)
    return *error = "--compression_check_interval must be at least 1", false;
  if (!(FLAGS_s_min > 0) || !(FLAGS_s_min <= FLAGS_s_max)) {
    return *error = "--s_min and --s_max: need 0 < s_min <= s_max (got " +
                    std::to_string(FLAGS_s_min) + " and " + std::to_string(FLAGS_s_max) + ")",
           false;
  }
  if (FLAGS_solver == "lbfgsb") {
    options->solver = StiffnessSolver::kLbfgsb;
  } else if (FLAGS_solver == "trust_region") {
    options->solver = StiffnessSolver::kTrustRegion;
  } else {
    return *error = "--solver: expected lbfgsb or trust_region, got '" + FLAGS_solver + "'", false;
  }
  if (FLAGS_samples == "volume") {
    options->samples = TrainingSamples::kDomainVolume;
  } else if (FLAGS_samples == "boundary") {
    options->samples = TrainingSamples::kDomainBoundary;
  } else if (FLAGS_samples == "mesh") {
    options->samples = TrainingSamples::kWholeMesh;
  } else {
    return *error = "--samples: expected volume, boundary or mesh, got '" + FLAGS_samples + "'",
           false;
  }
  if (FLAGS_force_model == "density") {
    options->training.model = ForceModel::kDensity;
  } else if (FLAGS_force_model == "nodal") {
    options->training.model = ForceModel::kNodal;
  } else {
    return *error = "--force_model: expected density or nodal, got '" + FLAGS_force_model + "'",
           false;
  }
  if (FLAGS_train_on_loads != "scene" && FLAGS_train_on_loads != "true" &&
      FLAGS_train_on_loads != "false") {
    return *error = "--train_on_loads: expected scene, true or false", false;
  }
  if (FLAGS_known_load_weights != "response" && FLAGS_known_load_weights != "asymmetry") {
    return *error = "--known_load_weights: expected response or asymmetry, got '" +
                    FLAGS_known_load_weights + "'",
           false;
  }
  options->known_weights_by_asymmetry = FLAGS_known_load_weights == "asymmetry";
  if (FLAGS_num_held_out < 0) return *error = "--num_held_out must be non-negative", false;
  if (FLAGS_validation_loads < 0 || FLAGS_validation_loads > 500)
    return *error =
               "--validation_loads must be in 0..500 (their seeds 501... stay below the "
               "held-out 1001...)",
           false;
  if (FLAGS_safeguard_steps < 1) return *error = "--safeguard_steps must be at least 1", false;
  options->safeguard.num_validation_loads = FLAGS_validation_loads;
  options->safeguard.kinds.clear();
  std::stringstream kinds(FLAGS_validation_kinds);
  for (std::string kind; std::getline(kinds, kind, ',');) {
    if (!IsSeededLoadFamily(kind)) {
      std::string expected;
      for (const std::string& family : SeededLoadFamilies())
        expected += (expected.empty() ? "" : ", ") + family;
      return *error = "--validation_kinds: '" + kind + "' is not a load family with seeds (" +
                      expected + ", comma-separated)",
             false;
    }
    options->safeguard.kinds.push_back(kind);
  }
  if (options->safeguard.kinds.empty() && FLAGS_validation_loads > 0)
    return *error = "--validation_kinds: empty (use --validation_loads=0 for no safeguard)", false;
  options->safeguard.steps = FLAGS_safeguard_steps;
  options->safeguard.min_ratio = FLAGS_validation_min_ratio;
  // Mass-step flags, checked before the static step runs.
  if (FLAGS_mass_samples != "boundary" && FLAGS_mass_samples != "volume") {
    return *error = "--mass_samples: expected boundary or volume, got '" + FLAGS_mass_samples + "'",
           false;
  }
  if (FLAGS_mass_safeguard_steps < 1)
    return *error = "--mass_safeguard_steps must be at least 1", false;
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  gflags::SetUsageMessage(
      "Optimizes per-element stiffness scales for symmetric static behaviour.\n"
      "Usage: symmat_optimize [--scene=FILE.json] [flags of symmat_eval] "
      "[--num_forces=40] [--solver=lbfgsb] [--output=OUT.vtu] [--report=OUT.json]");
  gflags::ParseCommandLineFlags(&argc, &argv, true);
  google::InitGoogleLogging(argv[0]);
  if (argc > 1) return Fail(std::string("unexpected argument '") + argv[1] + "'");
  std::string error;
  cli::LoadedScene scene;
  StiffnessOptimizationOptions options;
  if (!cli::LoadScene(&scene, &error) || !ParseOptions(&options, &error)) return Fail(error);
  std::vector<int> mass_validation_end_pulls;  // checked here, before the static step runs
  if (!ParseReaches("mass_validation_end_pulls", FLAGS_mass_validation_end_pulls,
                    MassOptimizationOptions::kValidationEndPulls, &mass_validation_end_pulls,
                    &error)) {
    return Fail(error);
  }

  // Named loads (the scene's) and held-out random loads, evaluated before and after.
  std::vector<std::string> names;
  if (!cli::ResolveLoadNames(scene, FLAGS_load, &names, &error)) return Fail(error);
  const size_t num_named = names.size();
  // A held-out seed the named loads already list is not added twice: trained on, it is not
  // held out, and the report keeps one entry per load.
  for (int k = 0; k < FLAGS_num_held_out; ++k) {
    const std::string name = "random:" + std::to_string(1001 + k);
    if (std::find(names.begin(), names.begin() + num_named, name) == names.begin() + num_named)
      names.push_back(name);
  }
  Eigen::MatrixXd loads;
  if (!cli::BuildLoads(scene, names, scene.setup->load_integration(), &loads, &error))
    return Fail(error);
  const bool train_on_loads = FLAGS_train_on_loads == "scene" ? scene.config.train_on_loads
                                                              : FLAGS_train_on_loads == "true";
  if (train_on_loads) options.known_loads = loads.leftCols(num_named);

  const StaticSetup& setup = *scene.setup;
  std::printf("symmat_optimize: %s: %d nodes, %d tets, %s, %d fixed nodes, %d free dofs\n",
              scene.config.name.c_str(), scene.mesh.num_nodes(), scene.mesh.num_tets(),
              scene.group->Name().c_str(), setup.num_fixed_nodes(), setup.dofs().num_free());
  // Each load also with the asymmetric part of its resultant taken out (load_resultant.h).
  std::vector<LoadEvaluation> before, after, before_balanced, after_balanced;
  if (!EvaluateLoadsAndBalanced(setup, Eigen::VectorXd::Ones(scene.mesh.num_tets()), loads, &before,
                                &before_balanced, &error))
    return Fail(error);

  StiffnessOptimizationResult result;
  if (!OptimizeStiffness(setup, options, &result, &error)) return Fail(error);
  std::printf(
      "training: %d forces, compressed to %d (share of F(1) kept %.7f), in %.2f s (kernel residual "
      "%.1e); "
      "optimization: %d iterations in %.2f s\n",
      result.compression.num_before, result.compression.num_after, result.compression.kept_share,
      result.training_seconds, result.training.max_kernel_residual, result.summary.iterations,
      result.optimization_seconds);
  std::printf("solver: %s\n", result.summary.message.c_str());
  std::printf(
      "directions compression left out: %d moved back; at the result they carry %.4f x the "
      "kept forces' asymmetry\n",
      result.compression.num_promoted, result.compression.left_out_ratio);
  if (!result.summary.success)
    std::fprintf(stderr, "warning: the solver stopped early; the best material found is kept\n");
  std::printf("objective %.4e -> %.4e (asymmetry F/F(1) = %.4e, R = %.4e); s in [%.4f, %.4f]\n",
              result.summary.initial_objective, result.summary.final_objective,
              result.final_asymmetry, result.final_regularizer, result.s.minCoeff(),
              result.s.maxCoeff());
  if (options.solver == StiffnessSolver::kTrustRegion && !options.end_pull_guards.empty()) {
    std::printf(
        "note: the trust-region solver has no guard penalty; the end-pull guards are off\n");
  }
  for (const std::string& name : result.skipped_end_pulls) {
    std::printf("note: end-pull guard %s skipped: it loads only fixed nodes\n", name.c_str());
  }
  if (result.guards_activated) {
    std::printf(
        "guards: switched on after %d unguarded iterations (a guard load had got more "
        "asymmetric), from %s\n",
        result.guard_activation_iteration,
        result.guards_restarted ? "s = 1 (the hinge made that result worse than s = 1)"
                                : "that result");
  }
  for (size_t j = 0; j < result.guard_names.size(); ++j) {
    std::printf("guard load %s: asymmetry A(s) / A(1) = %.3f\n", result.guard_names[j].c_str(),
                result.guard_ratios[j]);
  }
  if (!result.safeguard.validation_loads.empty()) {
    std::string worse;
    for (const std::string& name : result.safeguard.worse_at_optimum)
      worse += (worse.empty() ? "" : ", ") + name;
    std::printf(
        "safeguard: s = 1 + t (s_opt - 1) with t = %.2f on %zu validation loads (worst "
        "ratio %.3f)%s%s\n",
        result.safeguard.step, result.safeguard.validation_loads.size(),
        result.safeguard.worst_ratio,
        worse.empty() ? "" : "; more asymmetric at the optimizer's s: ", worse.c_str());
  }
  if (!EvaluateLoadsAndBalanced(setup, result.s, loads, &after, &after_balanced, &error))
    return Fail(error);

  nlohmann::json report = {{"scene", cli::SceneToJson(scene)}};
  report["training_seconds"] = result.training_seconds;
  report["optimization_seconds"] = result.optimization_seconds;
  report["iterations"] = result.summary.iterations;
  report["evaluations"] = result.summary.evaluations;
  report["objective_history"] = result.summary.objective_history;
  report["solver"] = {{"name", FLAGS_solver},
                      {"message", result.summary.message},
                      {"success", result.summary.success},
                      {"factor_nnz", result.factor_nnz}};
  report["guard_loads"] = result.guard_names;
  report["guard_activation"] = FLAGS_guard_activation;
  report["guards_activated"] = result.guards_activated;
  report["guard_activation_iteration"] = result.guard_activation_iteration;
  report["guards_restarted"] = result.guards_restarted;
  report["safeguard"] = {{"step", result.safeguard.step},
                         {"validation_loads", result.safeguard.validation_loads},
                         {"validation_worst_ratio", result.safeguard.worst_ratio},
                         {"worse_at_optimum", result.safeguard.worse_at_optimum}};
  report["training"] = {
      {"num_forces", result.compression.num_before},
      {"compressed_forces", result.compression.num_after},
      {"compression_kept_share", result.compression.kept_share},
      {"compression_promoted", result.compression.num_promoted},
      {"compression_left_out_ratio", result.compression.left_out_ratio},
      {"samples", FLAGS_samples},
      {"force_model", FLAGS_force_model},
      {"probe_integration", FLAGS_probe_integration},
      {"balance_probes", FLAGS_balance_probes},
      {"num_probe_loads", FLAGS_num_probe_loads},
      {"num_smooth_probe_loads", FLAGS_num_smooth_probe_loads},
      {"train_on_loads", train_on_loads},
      {"kernel_residual", result.training.max_kernel_residual},
      {"eigenvalues", std::vector<double>(result.training.eigenvalues.data(),
                                          result.training.eigenvalues.data() +
                                              result.training.eigenvalues.size())}};
  report["stiffness_scale"] = {
      {"min", result.s.minCoeff()}, {"max", result.s.maxCoeff()}, {"mean", result.s.mean()}};
  // ratio: l2_rel before / after on Omega_1's boundary samples; ratio_all: the same on every
  // boundary node of the mesh (any choice of Omega_1).
  // compliance_ratio: f^T u after / f^T u before, how much softer the part answers the load (the
  // scales only soften, s <= 1; symmat_eval --reference_mesh measures the error this makes).
  std::vector<double> ratios, held_out_ratios, ratios_all, compliance_ratios, balanced_ratios;
  const std::vector<ResultantAsymmetry> resultants = MeasureActingResultants(setup, loads);
  std::printf("%-14s %12s %12s %9s   %12s %12s %10s\n", "load", "l2_rel before", "l2_rel after",
              "ratio", "mean_rel bef", "mean_rel aft", "all-domain");
  for (size_t j = 0; j < names.size(); ++j) {
    const double ratio = before[j].boundary.l2_rel / std::max(after[j].boundary.l2_rel, 1e-300);
    const double ratio_all =
        before[j].all_boundary.l2_rel / std::max(after[j].all_boundary.l2_rel, 1e-300);
    ratios.push_back(ratio);
    ratios_all.push_back(ratio_all);
    // A load that acts on fixed nodes only has no compliance to compare: 1.
    const double compliance_before = loads.col(j).dot(before[j].displacement);
    const double compliance_ratio =
        compliance_before > 0 ? loads.col(j).dot(after[j].displacement) / compliance_before : 1.0;
    compliance_ratios.push_back(compliance_ratio);
    if (j >= num_named) held_out_ratios.push_back(ratio);
    std::printf("%-14s %12.4e %12.4e %8.2fx   %12.4e %12.4e %9.2fx\n", names[j].c_str(),
                before[j].boundary.l2_rel, after[j].boundary.l2_rel, ratio,
                before[j].boundary.mean_rel, after[j].boundary.mean_rel, ratio_all);
    const bool guarded = std::find(result.guard_names.begin(), result.guard_names.end(),
                                   names[j]) != result.guard_names.end();
    report["loads"][names[j]] = {{"held_out", (j >= num_named || !train_on_loads) && !guarded},
                                 {"before", cli::EvaluationToJson(before[j])},
                                 {"after", cli::EvaluationToJson(after[j])},
                                 {"l2_rel_reduction", ratio},
                                 {"l2_rel_all_reduction", ratio_all},
                                 {"compliance_ratio", compliance_ratio}};
    const ResultantAsymmetry& resultant = resultants[j];
    const double balanced_before = before_balanced[j].boundary.l2_rel;
    const double balanced_after = after_balanced[j].boundary.l2_rel;
    balanced_ratios.push_back(balanced_before / std::max(balanced_after, 1e-300));
    report["loads"][names[j]]["resultant_force_asymmetry"] = resultant.force;
    report["loads"][names[j]]["resultant_moment_asymmetry"] = resultant.moment;
    report["loads"][names[j]]["l2_rel_balanced_before"] = balanced_before;
    report["loads"][names[j]]["l2_rel_balanced_after"] = balanced_after;
  }
  auto median = [](std::vector<double> v) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
  };
  auto smallest = [](const std::vector<double>& v) {
    return v.empty() ? 0.0 : *std::min_element(v.begin(), v.end());
  };
  const double worst = smallest(ratios), worst_all = smallest(ratios_all);
  report["summary"] = {{"median_l2_rel_reduction", median(ratios)},
                       {"median_l2_rel_reduction_held_out_random", median(held_out_ratios)},
                       {"worst_l2_rel_reduction", worst},
                       {"median_l2_rel_all_reduction", median(ratios_all)},
                       {"worst_l2_rel_all_reduction", worst_all},
                       {"median_compliance_ratio", median(compliance_ratios)},
                       {"median_l2_rel_balanced_reduction", median(balanced_ratios)}};
  std::printf(
      "median l2_rel reduction %.2fx (random held-out %.2fx), worst %.2fx; "
      "on every boundary node: median %.2fx, worst %.2fx\n"
      "with each load's resultant made symmetric (l2_rel_balanced): median reduction %.2fx\n"
      "compliance f^T u: median %.3f times the unscaled mesh's (E times that restores the "
      "unscaled stiffness and leaves every relative asymmetry as it is)\n",
      median(ratios), median(held_out_ratios), worst, median(ratios_all), worst_all,
      median(balanced_ratios), median(compliance_ratios));

  if (!FLAGS_output.empty()) {
    if (!cli::WriteResultVtu(FLAGS_output, scene, result.s, nullptr, names, after, &error)) {
      return Fail("--output: " + error);
    }
    std::printf("wrote %s\n", FLAGS_output.c_str());
  }
  // --- Mass step (--optimize_mass): rest-state acceleration asymmetry before and after on the
  // same loads, mass_scale added to --output.
  if (FLAGS_optimize_mass) {
    MassOptimizationOptions mass_options;
    mass_options.time_step = FLAGS_mass_time_step;
    mass_options.r_min = FLAGS_r_min;
    mass_options.r_max = FLAGS_r_max;
    mass_options.weight_fidelity = FLAGS_mass_weight_fidelity;
    mass_options.weight_reg = FLAGS_mass_weight_reg;
    mass_options.weight_hinge = FLAGS_mass_weight_hinge;
    mass_options.band_loads = FLAGS_mass_band_loads;
    mass_options.num_safeguard_steps = FLAGS_mass_safeguard_steps;
    mass_options.samples =
        FLAGS_mass_samples == "volume" ? SampleSet::kAllNodes : SampleSet::kBoundaryNodes;
    mass_options.num_random_loads = FLAGS_mass_random_loads;
    mass_options.num_bump_loads = FLAGS_mass_bump_loads;
    mass_options.max_iterations = FLAGS_mass_max_iterations;
    mass_options.num_validation_loads = FLAGS_mass_validation_loads;
    mass_options.min_validation_ratio = FLAGS_mass_validation_min_ratio;
    mass_options.validation_end_pulls = mass_validation_end_pulls;
    mass_options.max_acceleration_change = FLAGS_mass_max_acceleration_change;
    mass_options.max_frequency_change = FLAGS_mass_max_frequency_change;
    mass_options.progress = FLAGS_progress;
    // Accelerations a = M^-1 f with the lumped mass: the loads lumped the same way, so that a
    // symmetric density gives symmetric accelerations at rest on any mesh (symmetric_loads.h);
    // rebuilt only when the static step integrated them.
    Eigen::MatrixXd lumped_loads;
    if (scene.setup->load_integration() != LoadIntegration::kNodal &&
        !cli::BuildLoads(scene, names, LoadIntegration::kNodal, &lumped_loads, &error)) {
      return Fail(error);
    }
    const Eigen::MatrixXd& mass_loads = lumped_loads.size() > 0 ? lumped_loads : loads;
    if (!cli::RunMassStep(scene, result.s, names, mass_loads, num_named, mass_options, FLAGS_output,
                          &report, &error)) {
      return Fail("--optimize_mass: " + error);
    }
  }
  // --- end of the mass step.
  if (!FLAGS_report.empty()) {
    if (!cli::WriteJson(FLAGS_report, report, &error)) return Fail("--report: " + error);
    std::printf("wrote %s\n", FLAGS_report.c_str());
  }
  return 0;
}
