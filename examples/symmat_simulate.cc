// symmat_simulate: implicit Euler dynamics of a symmetric shape on an asymmetric mesh, with the
// optimized material, to see whether symmetric loads give symmetric motion (METHOD.md section 7,
// the paper's Figs. 10 and 11).
//
//   (M(r) + h C + h^2 K) v_{t+h} = M(r) v_t + h (g(t) f + f_int(u_t)),   C = alpha M + beta K
//
// with linear or co-rotational elasticity, the stiffness scales s (cell data stiffness_scale) and
// mass scales r (point data mass_scale) of --material, and a symmetric load f whose time profile
// g is an impulse followed by free vibration (the fan) or a periodic flapping force (the bird).
// Per run it writes PREFIX_<variant>.csv (time, l2_rel and mean_rel of the displacement on the
// paper's boundary samples, max |u|, energy), PREFIX_<variant>_markers.csv (one marker per
// symmetric part, pulled back by T_k so that symmetric motion gives equal columns) and a ParaView
// series PREFIX_<variant>.pvd. --variants=compare runs the unoptimized material, stiffness only
// and stiffness plus mass; scripts/plot_simulation.sh PREFIX plots them.
//
//   symmat_optimize --scene=scenes/fan_2k.json --optimize_mass --output=fan.vtu
//   symmat_simulate --scene=scenes/fan_2k.json --material=fan.vtu --variants=compare \
//       --output_prefix=fan
//   scripts/plot_simulation.sh fan
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <gflags/gflags.h>
#include <glog/logging.h>

#include "examples/cli/scene_flags.h"
#include "symmat/dynamics/implicit_euler.h"
#include "symmat/dynamics/markers.h"
#include "symmat/dynamics/mass_material_io.h"
#include "symmat/dynamics/scenario.h"
#include "symmat/io/atomic_file.h"
#include "symmat/io/write_pvd.h"
#include "symmat/io/write_vtu.h"
#include "symmat/symmetry/asymmetry_metrics.h"
#include "symmat/symmetry/symmetric_loads.h"

DEFINE_string(scenario, "impulse",
              "Options are: impulse (the load for --impulse_steps steps, then free vibration), "
              "flap (the load times sin(2 pi t / --flap_period)).");
DEFINE_string(scenario_load, "down_ends", "The symmetric load density f (a name of --load).");
DEFINE_double(amplitude, 1.0, "Factor on the load density.");
DEFINE_int32(impulse_steps, 1, "impulse: number of steps the load acts.");
DEFINE_double(flap_period, 0.5, "flap: period in seconds.");
DEFINE_string(model, "corotational", "Options are: corotational, linear.");
DEFINE_double(time_step, 0.01, "Time step h in seconds.");
DEFINE_double(duration, 2.0, "Simulated time in seconds.");
DEFINE_double(alpha, 0.0, "Rayleigh damping: mass-proportional coefficient (1/s).");
DEFINE_double(beta, 0.0, "Rayleigh damping: stiffness-proportional coefficient (s).");
DEFINE_string(variants, "material",
              "Options are: material (one run with --material), compare (unoptimized, stiffness "
              "only, stiffness and mass of --material).");
DEFINE_string(output_prefix, "simulation", "Prefix of the output files.");
DEFINE_int32(frame_every, 5, "Write a .vtu frame every this many steps (0: no .vtu/.pvd).");

namespace {

using namespace symmat;

int Fail(const std::string& message) {
  std::fprintf(stderr, "symmat_simulate: error: %s\n", message.c_str());
  return 1;
}

std::string BaseName(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

struct Variant {
  std::string name;
  Eigen::VectorXd s, r;
};

struct RunSummary {
  double mean_l2_rel = 0;  // the mean over frames of each frame's l2_rel
  // sqrt(sum_t A(u_t) / sum_t |u_t|^2): asymmetry relative to the motion over the whole run,
  // which frames where u passes through zero cannot dominate.
  double run_l2_rel = 0;
  PhaseSpread phase;
};

// One simulation of one material: CSVs, frames, and the time-averaged asymmetry.
bool Simulate(const cli::LoadedScene& scene, const Variant& variant, const Scenario& scenario,
              const ImplicitEulerOptions& options, const Eigen::VectorXd& load,
              const Markers& markers, RunSummary* summary, std::string* error) {
  const StaticSetup& setup = *scene.setup;
  ImplicitEuler euler(setup, variant.s, variant.r, options);
  if (!euler.Initialize(error)) return false;
  const std::string prefix = FLAGS_output_prefix + "_" + variant.name;
  const int steps = static_cast<int>(std::lround(FLAGS_duration / options.time_step));
  std::string csv = "time,l2_rel,mean_rel,max_displacement,energy\n", marker_csv = "time";
  for (size_t k = 0; k < markers.nodes.size(); ++k)
    for (const char* c : {"x", "y", "z"}) marker_csv += ",m" + std::to_string(k) + "_" + c;
  marker_csv += "\n";
  std::vector<Eigen::VectorXd> displacements;
  std::vector<std::pair<double, std::string>> frames;
  double l2_sum = 0, asymmetry_sum = 0, magnitude_sum = 0;
  for (int step = 0; step < steps; ++step) {
    if (!euler.Step(ScenarioLoadFactor(scenario, step, options.time_step) * load, error))
      return false;
    const Eigen::VectorXd u = euler.displacement();
    displacements.push_back(u);
    const AsymmetryMetrics m = MeasureAsymmetry(setup.boundary_operator(), u);
    l2_sum += m.l2_rel;
    asymmetry_sum += m.asymmetry;
    magnitude_sum += m.magnitude;
    char line[256];
    std::snprintf(line, sizeof(line), "%.6g,%.8g,%.8g,%.8g,%.8g\n", euler.time(), m.l2_rel,
                  m.mean_rel, m.max_displacement, euler.Energy());
    csv += line;
    marker_csv += std::to_string(euler.time());
    for (size_t k = 0; k < markers.nodes.size(); ++k) {
      const Eigen::Vector3d p = markers.T[k].transpose() * u.segment<3>(3 * markers.nodes[k]);
      for (int c = 0; c < 3; ++c) marker_csv += "," + std::to_string(p[c]);
    }
    marker_csv += "\n";
    if (FLAGS_frame_every > 0 && step % FLAGS_frame_every == 0) {
      char name[64];
      std::snprintf(name, sizeof(name), "_%05d.vtu", step);
      const std::string file = prefix + name;
      const std::vector<VtuField> point_data = {
          {"displacement",
           Eigen::Map<const Eigen::MatrixXd>(u.data(), 3, u.size() / 3).transpose()},
          {"deviation", NodalDeviation(setup.node_operator(), u)},
          {"mass_scale", variant.r}};
      if (!WriteVtu(file, scene.mesh, point_data, {{"stiffness_scale", variant.s}},
                    VtuEncoding::kBase64, error)) {
        return false;
      }
      frames.emplace_back(euler.time(), BaseName(file));
    }
  }
  summary->mean_l2_rel = steps > 0 ? l2_sum / steps : 0;
  summary->run_l2_rel = magnitude_sum > 0 ? std::sqrt(asymmetry_sum / magnitude_sum) : 0;
  summary->phase =
      MarkerPhaseSpread(PulledBackTrajectories(markers, displacements), options.time_step);
  if (!WriteFileAtomically(prefix + ".csv", csv, error) ||
      !WriteFileAtomically(prefix + "_markers.csv", marker_csv, error)) {
    return false;
  }
  if (!frames.empty() && !WritePvd(prefix + ".pvd", frames, error)) return false;
  std::printf(
      "%-15s time-averaged l2_rel %.4e   run l2_rel %.4e   marker phase spread %.4f rad at %.3f "
      "Hz, "
      "amplitude spread %.4f   (%s.csv)\n",
      variant.name.c_str(), summary->mean_l2_rel, summary->run_l2_rel, summary->phase.spread,
      summary->phase.frequency, summary->phase.amplitude_spread, prefix.c_str());
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  gflags::SetUsageMessage(
      "Simulates a scene with implicit Euler and measures the asymmetry of its motion.\n"
      "Usage: symmat_simulate [--scene=FILE.json] [--material=OPT.vtu] [--scenario=impulse|flap] "
      "[--model=corotational|linear] [--variants=material|compare] [--output_prefix=PREFIX]");
  gflags::ParseCommandLineFlags(&argc, &argv, true);
  google::InitGoogleLogging(argv[0]);
  if (argc > 1) return Fail(std::string("unexpected argument '") + argv[1] + "'");
  std::string error;
  Scenario scenario;
  if (!ParseScenarioKind(FLAGS_scenario, &scenario.kind, &error))
    return Fail("--scenario: " + error);
  scenario.amplitude = FLAGS_amplitude;
  scenario.num_impulse_steps = FLAGS_impulse_steps;
  scenario.period = FLAGS_flap_period;
  ImplicitEulerOptions options;
  options.time_step = FLAGS_time_step;
  options.alpha = FLAGS_alpha;
  options.beta = FLAGS_beta;
  if (FLAGS_model == "corotational") {
    options.model = ElasticityModel::kCorotational;
  } else if (FLAGS_model == "linear") {
    options.model = ElasticityModel::kLinear;
  } else {
    return Fail("--model: expected corotational or linear, got '" + FLAGS_model + "'");
  }
  if (!(FLAGS_time_step > 0) || !(FLAGS_duration > 0))
    return Fail("--time_step and --duration must be positive");
  if (FLAGS_alpha < 0 || FLAGS_beta < 0) return Fail("--alpha and --beta must be non-negative");
  if (FLAGS_impulse_steps < 0 || !(FLAGS_flap_period > 0))
    return Fail("--impulse_steps >= 0, --flap_period > 0");
  if (FLAGS_variants != "material" && FLAGS_variants != "compare")
    return Fail("--variants: expected material or compare");

  cli::LoadedScene scene;
  if (!cli::LoadScene(&scene, &error)) return Fail(error);
  const bool has_mass = (scene.mass_scale.array() != 1.0).any();
  if (!FLAGS_material.empty() && has_mass) {
    bool found = false;
    double trained = 0;
    if (!ReadMassTimeStep(FLAGS_material, &found, &trained, &error))
      return Fail("--material: " + error);
    if (!found) {
      std::fprintf(
          stderr,
          "warning: --material has no mass_time_step: the time step its mass scale was trained "
          "for is unknown\n");
    } else if (std::abs(trained - FLAGS_time_step) > 1e-12 * trained) {
      std::fprintf(
          stderr,
          "warning: the mass scale was trained for h = %g, this run uses h = %g; its gain holds "
          "only at the trained time step (METHOD.md section 7)\n",
          trained, FLAGS_time_step);
    }
  }
  SymmetricLoad scenario_load;
  if (!MakeSymmetricLoad(FLAGS_scenario_load, scene.mesh, *scene.group, &scenario_load, &error)) {
    return Fail("--scenario_load: " + error);
  }
  // Lumped like the mass, so that a symmetric density accelerates symmetrically at rest.
  const Eigen::VectorXd load =
      DiscretizeLoad(scene.mesh, scenario_load, scene.setup->nodal_volumes(),
                     scene.setup->boundary_areas(), LoadIntegration::kNodal);
  const Markers markers = ChooseMarkers(scene.mesh, *scene.group, scene.setup->node_is_fixed());
  std::printf(
      "symmat_simulate: %s: %d nodes, %d tets, %s elasticity, h = %g, %g s, %s of '%s'; markers at "
      "nodes",
      scene.config.name.c_str(), scene.mesh.num_nodes(), scene.mesh.num_tets(), FLAGS_model.c_str(),
      FLAGS_time_step, FLAGS_duration, FLAGS_scenario.c_str(), FLAGS_scenario_load.c_str());
  for (size_t k = 0; k < markers.nodes.size(); ++k) std::printf(" %d", markers.nodes[k]);
  std::printf("\n");

  const int num_tets = scene.mesh.num_tets(), num_nodes = scene.mesh.num_nodes();
  std::vector<Variant> variants;
  if (FLAGS_variants == "compare") {
    variants.push_back(
        {"unoptimized", Eigen::VectorXd::Ones(num_tets), Eigen::VectorXd::Ones(num_nodes)});
    variants.push_back({"stiffness", scene.stiffness_scale, Eigen::VectorXd::Ones(num_nodes)});
    variants.push_back({"stiffness_mass", scene.stiffness_scale, scene.mass_scale});
  } else {
    variants.push_back({"material", scene.stiffness_scale, scene.mass_scale});
  }
  std::vector<RunSummary> summaries(variants.size());
  for (size_t v = 0; v < variants.size(); ++v) {
    if (!Simulate(scene, variants[v], scenario, options, load, markers, &summaries[v], &error))
      return Fail(error);
  }
  for (size_t v = 1; v < variants.size(); ++v) {
    std::printf(
        "%s vs unoptimized: time-averaged l2_rel %.2fx smaller, run l2_rel %.2fx smaller, phase "
        "spread "
        "%.4f -> %.4f rad\n",
        variants[v].name.c_str(), summaries[0].mean_l2_rel / summaries[v].mean_l2_rel,
        summaries[0].run_l2_rel / summaries[v].run_l2_rel, summaries[0].phase.spread,
        summaries[v].phase.spread);
  }
  return 0;
}
