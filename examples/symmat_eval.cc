// symmat_eval: how asymmetric is the static response of a mesh to symmetric loads?
//
// For each load f (a symmetric body-force density discretized with the nodal volumes), solves
// K(s) u = f with the stiffness scales s of --material (all ones without it) and exact Dirichlet
// conditions on the nodes of the --fix regions, then measures the asymmetry of u:
//
//   mean_rel = mean_i |T_k u(x_i) - u(g_k x_i)| / max_n |u_n|
//   l2_rel   = |W^{1/2} S u| / (sum_i w_i |u(x_i)|^2)^{1/2}
//
// on the boundary nodes x_i of the fundamental domain (METHOD.md section 8).
//
// Each load also reports the asymmetric part of its resultant on the free nodes (the net force
// and moment that the mesh's nodal volumes make asymmetric, symmat/symmetry/load_resultant.h) and
// l2_rel_balanced, the l2_rel of the answer once that part is taken out: what is left is the
// mesh's and the material's, and what the difference shows no material can answer.
//
// --reference_mesh=FINE.msh solves the same scene (symmetry, fixed regions, material, loads) with
// s = 1 on another mesh of the part, typically a finer, exactly symmetric one, and reports per
// load how far the answer is from it (relative_error) and the floor of the measurement: the
// l2_rel of the reference answer interpolated at this mesh's nodes
// (symmat/scene/compare_with_reference.h).
//
//   symmat_eval                                 # the built-in cuboid scene
//   symmat_eval --scene=scenes/cross_2k.json --load=all --output=cross.vtu --report=cross.json
//   symmat_eval --mesh=part.msh --symmetry=reflection:0,0,0:1,0,0 --fix="slab:0,0,0:1,0,0:0.3"
//   symmat_eval --scene=S.json --material=M.vtu --reference_mesh=mirrored_fine.mesh
#include <cstdio>
#include <string>
#include <vector>

#include <gflags/gflags.h>
#include <glog/logging.h>

#include "examples/cli/report.h"
#include "examples/cli/scene_flags.h"
#include "symmat/io/read_mesh.h"
#include "symmat/scene/compare_with_reference.h"
#include "symmat/symmetry/symmetric_loads.h"

DEFINE_string(reference_mesh, "",
              "Another mesh of the same part (finer, or exactly symmetric): the scene is solved on "
              "it with s = 1 and each load reports its relative_error against that answer and the "
              "measurement's floor (l2_rel of the reference answer at this mesh's nodes).");

namespace {

int Fail(const std::string& message) {
  std::fprintf(stderr, "symmat_eval: error: %s\n", message.c_str());
  return 1;
}

// Solves the scene's loads on --reference_mesh with s = 1 and compares each evaluation with it.
// reference_l2_rel: each reference answer's own asymmetry on its mesh (about 1e-13 for an exactly
// symmetric reference mesh, the case in which the floor means what it says).
bool CompareWithReferenceMesh(const symmat::cli::LoadedScene& scene,
                              const std::vector<std::string>& names,
                              const std::vector<symmat::LoadEvaluation>& evaluations,
                              std::vector<symmat::ReferenceComparison>* comparisons,
                              std::vector<double>* reference_l2_rel, std::string* error) {
  using namespace symmat;
  const std::string flag = "--reference_mesh=" + FLAGS_reference_mesh + ": ";
  TetMesh mesh;
  std::vector<std::string> notes, warnings;
  if (!ReadMesh(FLAGS_reference_mesh, &mesh, &notes, error)) {
    *error = flag + *error;
    return false;
  }
  std::unique_ptr<StaticSetup> setup =
      StaticSetup::Create(mesh, *scene.group, scene.fixed_regions, scene.config.material, &warnings,
                          error, scene.config.constraints, scene.config.load_integration);
  if (!setup) {
    *error = flag + *error;
    return false;
  }
  for (const std::string& note : notes)
    std::fprintf(stderr, "%snote: %s\n", flag.c_str(), note.c_str());
  for (const std::string& w : warnings)
    std::fprintf(stderr, "%swarning: %s\n", flag.c_str(), w.c_str());
  Eigen::MatrixXd loads, U;
  if (!DiscretizeNamedLoads(names, mesh, *scene.group, setup->nodal_volumes(),
                            setup->boundary_areas(), setup->load_integration(), &loads, error) ||
      !setup->Solve(Eigen::VectorXd::Ones(mesh.num_tets()), loads, &U, error)) {
    *error = flag + *error;
    return false;
  }
  double distance = 0;
  const Eigen::MatrixXd reference = InterpolateAtNodes(setup->locator(), U, scene.mesh, &distance);
  comparisons->clear();
  reference_l2_rel->clear();
  for (size_t j = 0; j < names.size(); ++j) {
    reference_l2_rel->push_back(MeasureAsymmetry(setup->boundary_operator(), U.col(j)).l2_rel);
    comparisons->push_back(CompareWithReference(*scene.setup, evaluations[j].displacement,
                                                reference.col(j), distance));
  }
  const double diagonal =
      (scene.mesh.V.colwise().maxCoeff() - scene.mesh.V.colwise().minCoeff()).norm();
  if (distance > 0.01 * diagonal) {
    std::fprintf(
        stderr,
        "%swarning: a node of the mesh lies %.3g outside the reference mesh (%.2g%% of the "
        "bounding-box diagonal): is it a mesh of the same part?\n",
        flag.c_str(), distance, 100 * distance / diagonal);
  }
  std::printf("reference: %s, %d nodes, %d tets, %d fixed nodes\n", FLAGS_reference_mesh.c_str(),
              mesh.num_nodes(), mesh.num_tets(), setup->num_fixed_nodes());
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  gflags::SetUsageMessage(
      "Measures the asymmetry of static displacements under symmetric loads.\n"
      "Usage: symmat_eval [--scene=FILE.json] [--mesh=... --symmetry=... --fix=...] "
      "[--load=all] [--material=M.vtu] [--output=OUT.vtu] [--report=OUT.json]");
  gflags::ParseCommandLineFlags(&argc, &argv, true);
  google::InitGoogleLogging(argv[0]);
  if (argc > 1) return Fail(std::string("unexpected argument '") + argv[1] + "'");
  using namespace symmat;
  std::string error;
  cli::LoadedScene scene;
  if (!cli::LoadScene(&scene, &error)) return Fail(error);
  std::vector<std::string> names;
  Eigen::MatrixXd loads;
  if (!cli::ResolveLoadNames(scene, FLAGS_load, &names, &error) ||
      !cli::BuildLoads(scene, names, scene.setup->load_integration(), &loads, &error)) {
    return Fail(error);
  }
  std::vector<LoadEvaluation> evaluations, balanced_evaluations;
  if (!EvaluateLoadsAndBalanced(*scene.setup, scene.stiffness_scale, loads, &evaluations,
                                &balanced_evaluations, &error))
    return Fail(error);

  std::printf("symmat_eval: %s: %d nodes, %d tets, %s, %d fixed nodes\n", scene.config.name.c_str(),
              scene.mesh.num_nodes(), scene.mesh.num_tets(), scene.group->Name().c_str(),
              scene.setup->num_fixed_nodes());
  nlohmann::json report = {{"scene", cli::SceneToJson(scene)}, {"material", FLAGS_material}};
  std::vector<ReferenceComparison> comparisons;
  std::vector<double> reference_l2_rel;
  if (!FLAGS_reference_mesh.empty()) {
    if (!CompareWithReferenceMesh(scene, names, evaluations, &comparisons, &reference_l2_rel,
                                  &error))
      return Fail(error);
    report["reference_mesh"] = FLAGS_reference_mesh;
  }
  const std::vector<ResultantAsymmetry> resultants = MeasureActingResultants(*scene.setup, loads);
  for (size_t j = 0; j < names.size(); ++j) {
    cli::PrintEvaluation(names[j], evaluations[j]);
    report["loads"][names[j]] = cli::EvaluationToJson(evaluations[j]);
    const ResultantAsymmetry& resultant = resultants[j];
    const double l2_rel_balanced = balanced_evaluations[j].boundary.l2_rel;
    std::printf(
        "  %-14s resultant on the free nodes: asymmetric part %.2e of the force, %.2e of the "
        "moment; l2_rel with it taken out %.4e\n",
        "", resultant.force, resultant.moment, l2_rel_balanced);
    report["loads"][names[j]]["resultant_force_asymmetry"] = resultant.force;
    report["loads"][names[j]]["resultant_moment_asymmetry"] = resultant.moment;
    report["loads"][names[j]]["l2_rel_balanced"] = l2_rel_balanced;
    if (comparisons.empty()) continue;
    const ReferenceComparison& c = comparisons[j];
    std::printf(
        "  %-14s against the reference: relative_error %.4e (%.4e after a factor %.4f)  "
        "floor l2_rel %.4e (all domains %.4e; the reference's own l2_rel %.2e)\n",
        "", c.relative_error, c.relative_error_scaled, c.best_scale, c.floor.l2_rel,
        c.floor_all.l2_rel, reference_l2_rel[j]);
    report["loads"][names[j]]["reference"] = {{"relative_error", c.relative_error},
                                              {"relative_error_scaled", c.relative_error_scaled},
                                              {"best_scale", c.best_scale},
                                              {"l2_rel_floor", c.floor.l2_rel},
                                              {"l2_rel_all_floor", c.floor_all.l2_rel},
                                              {"mean_rel_floor", c.floor.mean_rel},
                                              {"largest_distance", c.largest_distance},
                                              {"reference_l2_rel", reference_l2_rel[j]}};
  }
  if (!FLAGS_output.empty()) {
    if (!cli::WriteResultVtu(FLAGS_output, scene, scene.stiffness_scale, &scene.mass_scale, names,
                             evaluations, &error)) {
      return Fail("--output: " + error);
    }
    std::printf("wrote %s\n", FLAGS_output.c_str());
  }
  if (!FLAGS_report.empty()) {
    if (!cli::WriteJson(FLAGS_report, report, &error)) return Fail("--report: " + error);
    std::printf("wrote %s\n", FLAGS_report.c_str());
  }
  return 0;
}
