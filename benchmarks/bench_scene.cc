#include "benchmarks/bench_scene.h"

#include <sys/resource.h>

#include <cstdlib>
#include <sstream>

#include <glog/logging.h>

#include "symmat/io/read_mesh.h"
#include "symmat/symmetry/parse_symmetry.h"

namespace symmat {
namespace bench {

std::unique_ptr<BenchScene> LoadBenchScene(const std::string& scene_path) {
  auto scene = std::make_unique<BenchScene>();
  std::string error;
  CHECK(ReadSceneConfig(scene_path, &scene->config, &error)) << scene_path << ": " << error;
  std::vector<std::string> notes;
  CHECK(ReadMesh(scene->config.mesh_path, &scene->mesh, &notes, &error)) << error;
  CHECK(ParseSymmetry(scene->config.symmetry, &scene->group, &error)) << error;
  CHECK(ParseFixedRegions(scene->config.fix, &scene->fixed_regions, &error)) << error;
  scene->setup = StaticSetup::Create(scene->mesh, *scene->group, scene->fixed_regions,
                                     scene->config.material, nullptr, &error);
  CHECK(scene->setup) << scene_path << ": " << error;
  // The default training operator (StiffnessOptimizationOptions::samples = kDomainVolume).
  const AsymmetryOperator& op = scene->setup->volume_operator();
  scene->S_free = RestrictColumns(scene->setup->dofs(), op.S);
  scene->row_weights = op.row_weights;
  return scene;
}

void ComputeTrainingSet(const BenchScene& scene, Eigen::MatrixXd* F, Eigen::VectorXd* weights,
                        int* kernel_dofs, double* training_seconds) {
  StiffnessOptimizationOptions options;
  options.max_iterations = 1;
  options.precondition = false;
  options.progress = false;
  options.end_pull_guards.clear();  // the training set is all this needs
  StiffnessOptimizationResult result;
  std::string error;
  CHECK(OptimizeStiffness(*scene.setup, options, &result, &error)) << error;
  *F = result.training.F;
  *weights = result.training.weights;
  if (kernel_dofs) *kernel_dofs = result.training.num_dofs;
  if (training_seconds) *training_seconds = result.training_seconds;
}

std::vector<std::string> ScenePaths(const char* variable,
                                    const std::vector<std::string>& fallback) {
  const char* value = std::getenv(variable);
  if (value == nullptr || *value == '\0') return fallback;
  std::vector<std::string> paths;
  std::stringstream list(value);
  std::string path;
  while (std::getline(list, path, ',')) {
    if (!path.empty()) paths.push_back(path);
  }
  return paths;
}

double PeakRssMb() {
  rusage usage;
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0;  // ru_maxrss is in kB on Linux
}

std::string SceneName(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  const size_t dot = name.rfind(".json");
  return dot == std::string::npos ? name : name.substr(0, dot);
}

}  // namespace bench
}  // namespace symmat
