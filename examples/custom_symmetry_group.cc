// custom_symmetry_group: defining a symmetry group of your own through the C++ API.
//
// A group only lists its non-identity elements g(x) = T x + t. Here: the two perpendicular mirrors
// x -> -x and y -> -y of the cuboid scene and their product, the half turn about z (the group
// C2v of order 4). symmat derives the fundamental domain (a quarter of the cuboid), the sample
// weights and the asymmetry operator S from that list alone, then optimizes the stiffness scales
// as for a built-in group.
//
//   custom_symmetry_group [--mesh=scenes/cuboid_5k.msh] [--max_iterations=100]
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include <gflags/gflags.h>
#include <glog/logging.h>

#include "symmat/fem/blas_threads.h"
#include "symmat/fem/fixed_regions.h"
#include "symmat/io/read_mesh.h"
#include "symmat/scene/evaluate_loads.h"
#include "symmat/scene/static_setup.h"
#include "symmat/solver/optimize_stiffness.h"
#include "symmat/symmetry/builtin_groups.h"
#include "symmat/symmetry/symmetric_loads.h"

DEFINE_string(mesh, SYMMAT_SCENES_DIR "/cuboid_5k.msh", "Tet mesh symmetric under both mirrors.");
DEFINE_int32(max_iterations, 100, "Optimizer iterations.");

namespace {

// The mirrors about x = 0 and y = 0 and their composition.
class TwoMirrors : public symmat::SymmetryGroup {
 public:
  std::vector<symmat::Isometry> NonIdentityElements() const override {
    const symmat::Isometry mx = symmat::MirrorIsometry({0, 0, 0}, {1, 0, 0});
    const symmat::Isometry my = symmat::MirrorIsometry({0, 0, 0}, {0, 1, 0});
    return {mx, my, mx.Compose(my)};
  }
  std::string Name() const override { return "two mirrors x = 0 and y = 0"; }
  // Optional: where the fundamental domain lies (here the quarter x >= 0, y >= 0). Without it
  // symmat picks a generic direction, which gives some quarter.
  std::optional<Eigen::Vector3d> DomainDirection() const override {
    return Eigen::Vector3d(1, 1, 0);
  }
};

int Fail(const std::string& message) {
  std::fprintf(stderr, "custom_symmetry_group: error: %s\n", message.c_str());
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  gflags::ParseCommandLineFlags(&argc, &argv, true);
  google::InitGoogleLogging(argv[0]);
  using namespace symmat;
  SetBlasThreads(1);  // OpenBLAS' idle threads would compete with symmat's OpenMP loops
  std::string error;
  TetMesh mesh;
  if (!ReadMesh(FLAGS_mesh, &mesh, nullptr, &error)) return Fail(error);
  const TwoMirrors group;
  std::vector<FixedRegion> fixed;
  if (!ParseFixedRegions("slab:0,0,0:1,0,0:0.3", &fixed, &error)) return Fail(error);
  std::unique_ptr<StaticSetup> setup =
      StaticSetup::Create(mesh, group, fixed, MaterialParameters(), nullptr, &error);
  if (!setup) return Fail(error);

  std::vector<std::string> names = SymmetricLoadNames(mesh, group);
  names.push_back("random:1");
  Eigen::MatrixXd loads;
  if (!DiscretizeNamedLoads(names, mesh, group, setup->nodal_volumes(), setup->boundary_areas(),
                            setup->load_integration(), &loads, &error))
    return Fail(error);

  StiffnessOptimizationOptions options;
  options.max_iterations = FLAGS_max_iterations;
  options.progress = false;
  StiffnessOptimizationResult result;
  if (!OptimizeStiffness(*setup, options, &result, &error)) return Fail(error);

  std::vector<LoadEvaluation> before, after;
  if (!EvaluateLoads(*setup, Eigen::VectorXd::Ones(mesh.num_tets()), loads, &before, &error) ||
      !EvaluateLoads(*setup, result.s, loads, &after, &error)) {
    return Fail(error);
  }
  std::printf("%s: %d boundary samples in the quarter domain, %zu blocks of S\n",
              group.Name().c_str(),
              static_cast<int>(setup->boundary_operator().sample_nodes.size()),
              static_cast<size_t>(setup->boundary_operator().num_blocks()));
  for (size_t j = 0; j < names.size(); ++j) {
    std::printf("  %-10s l2_rel %.3e -> %.3e\n", names[j].c_str(), before[j].boundary.l2_rel,
                after[j].boundary.l2_rel);
  }
  return 0;
}
