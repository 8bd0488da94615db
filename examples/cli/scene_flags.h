// The flags every symmat example shares, and the scene they describe.
//
// A run starts from a scene file (--scene, default: the built-in cuboid scene) and every flag the
// user sets on the command line overrides the file. LoadScene() reads and checks everything and
// reports the first problem as an error naming the flag or the file.
#ifndef SYMMAT_EXAMPLES_CLI_SCENE_FLAGS_H_
#define SYMMAT_EXAMPLES_CLI_SCENE_FLAGS_H_

#include <memory>
#include <string>
#include <vector>

#include <gflags/gflags.h>

#include "symmat/fem/fixed_regions.h"
#include "symmat/io/write_vtu.h"
#include "symmat/mesh/tet_mesh.h"
#include "symmat/scene/scene_config.h"
#include "symmat/scene/static_setup.h"
#include "symmat/symmetry/symmetry_group.h"

DECLARE_string(scene);
DECLARE_string(mesh);
DECLARE_string(symmetry);
DECLARE_string(fix);
DECLARE_double(youngs_modulus);
DECLARE_double(poisson_ratio);
DECLARE_double(density);
DECLARE_string(load);
DECLARE_string(material);
DECLARE_string(output);
DECLARE_string(report);
DECLARE_string(vtu_encoding);
DECLARE_int32(blas_threads);

namespace symmat {
namespace cli {

struct LoadedScene {
  SceneConfig config;
  TetMesh mesh;
  std::unique_ptr<SymmetryGroup> group;
  std::vector<FixedRegion> fixed_regions;
  std::unique_ptr<StaticSetup> setup;
  Eigen::VectorXd stiffness_scale;  // from --material, or ones
  Eigen::VectorXd mass_scale;       // from --material point data, or ones
};

// Checks that --output and --report can be written and --vtu_encoding is known (before any work),
// then reads the scene file, applies the flags, reads the mesh and --material, builds the setup.
// Prints notes and warnings to stderr.
bool LoadScene(LoadedScene* scene, std::string* error);

// The loads --load asks for: a comma-separated list of names, in which "all" stands for every
// named load that is symmetric under the group, "scene" for the scene file's loads (the default)
// and "band:all" for the bands symmetric under the group. Each load appears once, in the order
// first named.
bool ResolveLoadNames(const LoadedScene& scene, const std::string& flag,
                      std::vector<std::string>* names, std::string* error);

// Nodal forces (3 #V by L) of the named loads, the body forces by `integration`.
bool BuildLoads(const LoadedScene& scene, const std::vector<std::string>& names,
                LoadIntegration integration, Eigen::MatrixXd* loads, std::string* error);

bool ParseEncoding(const std::string& flag, VtuEncoding* encoding, std::string* error);

}  // namespace cli
}  // namespace symmat

#endif  // SYMMAT_EXAMPLES_CLI_SCENE_FLAGS_H_
