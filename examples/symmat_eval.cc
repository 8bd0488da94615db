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
//   symmat_eval                                 # the built-in cuboid scene
//   symmat_eval --scene=scenes/cross_2k.json --load=all --output=cross.vtu --report=cross.json
//   symmat_eval --mesh=part.msh --symmetry=reflection:0,0,0:1,0,0 --fix="slab:0,0,0:1,0,0:0.3"
#include <cstdio>
#include <string>
#include <vector>

#include <gflags/gflags.h>
#include <glog/logging.h>

#include "examples/cli/report.h"
#include "examples/cli/scene_flags.h"

namespace {

int Fail(const std::string& message) {
  std::fprintf(stderr, "symmat_eval: error: %s\n", message.c_str());
  return 1;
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
      !cli::BuildLoads(scene, names, &loads, &error)) {
    return Fail(error);
  }
  std::vector<LoadEvaluation> evaluations;
  if (!EvaluateLoads(*scene.setup, scene.stiffness_scale, loads, &evaluations, &error))
    return Fail(error);

  std::printf("symmat_eval: %s: %d nodes, %d tets, %s, %d fixed nodes\n", scene.config.name.c_str(),
              scene.mesh.num_nodes(), scene.mesh.num_tets(), scene.group->Name().c_str(),
              scene.setup->num_fixed_nodes());
  nlohmann::json report = {{"scene", cli::SceneToJson(scene)}, {"material", FLAGS_material}};
  for (size_t j = 0; j < names.size(); ++j) {
    cli::PrintEvaluation(names[j], evaluations[j]);
    report["loads"][names[j]] = cli::EvaluationToJson(evaluations[j]);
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
