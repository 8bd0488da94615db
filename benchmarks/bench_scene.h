// A scene for the benchmarks, loaded through the library exactly as the example binaries do
// (scene JSON -> mesh -> symmetry group -> fixed regions -> StaticSetup), plus the training set
// of the real pipeline (40 symmetric modes + the probe loads), which the energy benchmarks need.
//
// Benchmarks measure the kernels on gmsh meshes (scenes/*.msh and generated series), not on
// structured boxes: the fill of the Cholesky factor and the locator's grid occupancy depend on
// the element shapes.
#ifndef SYMMAT_BENCHMARKS_BENCH_SCENE_H_
#define SYMMAT_BENCHMARKS_BENCH_SCENE_H_

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "symmat/fem/fixed_regions.h"
#include "symmat/mesh/tet_mesh.h"
#include "symmat/scene/scene_config.h"
#include "symmat/scene/static_setup.h"
#include "symmat/solver/optimize_stiffness.h"
#include "symmat/symmetry/symmetry_group.h"

namespace symmat {
namespace bench {

struct BenchScene {
  SceneConfig config;
  TetMesh mesh;
  std::unique_ptr<SymmetryGroup> group;
  std::vector<FixedRegion> fixed_regions;
  std::unique_ptr<StaticSetup> setup;
  // The training operator's S restricted to the free dofs (columns) and its row weights W.
  Eigen::SparseMatrix<double> S_free;
  Eigen::VectorXd row_weights;
};

// Reads the scene file (its "mesh" resolved against the file's folder). Aborts with a message on
// any failure: a benchmark with a broken input has nothing to measure.
std::unique_ptr<BenchScene> LoadBenchScene(const std::string& scene_path);

// The training set of OptimizeStiffness (default options: 40 modes, 30 probe loads, volume
// samples), from a run with one iteration: F (num_free by N) and weights (N).
void ComputeTrainingSet(const BenchScene& scene, Eigen::MatrixXd* F, Eigen::VectorXd* weights,
                        int* kernel_dofs, double* training_seconds);

// Scene files from the comma-separated environment variable `variable`, or `fallback`.
std::vector<std::string> ScenePaths(const char* variable, const std::vector<std::string>& fallback);

// Peak resident set size of this process so far, in MB (getrusage).
double PeakRssMb();

// The file name of a scene path without its folder and .json extension, for benchmark names.
std::string SceneName(const std::string& path);

}  // namespace bench
}  // namespace symmat

#endif  // SYMMAT_BENCHMARKS_BENCH_SCENE_H_
