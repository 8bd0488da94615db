// A scene file: what a scene needs, in one JSON object, so that a run models only that.
//
//   {
//     "name": "cuboid_5k",
//     "mesh": "cuboid_5k.msh",                 path relative to the scene file
//     "youngs_modulus": 10000, "poisson_ratio": 0.3, "density": 1.0,
//     "symmetry": "reflection:0,0,0:1,0,0",    the --symmetry grammar
//     "fix": "slab:0,0,0:1,0,0:0.3",           the --fix grammar
//     "constraints": "dirichlet",              or "point_pairs" (static_setup.h)
//     "load_integration": "nodal",             or "consistent" (symmetric_loads.h)
//     "loads": ["down_ends", "outward"],       loads the scene will see, when known
//     "train_on_loads": false,                 train on these loads beside the modes
//     "dynamics": false                        whether mass optimization is wanted
//   }
//
// Only "mesh", "symmetry" and "fix" are required; unknown keys are an error (a misspelt key
// would otherwise be silently ignored). Command-line flags override the file.
#ifndef SYMMAT_SCENE_SCENE_CONFIG_H_
#define SYMMAT_SCENE_SCENE_CONFIG_H_

#include <string>
#include <vector>

#include "symmat/scene/static_setup.h"

namespace symmat {

struct SceneConfig {
  std::string name;
  std::string mesh_path;  // resolved against the scene file's folder
  MaterialParameters material;
  std::string symmetry;
  std::string fix;
  ConstraintModel constraints = ConstraintModel::kDirichlet;
  LoadIntegration load_integration = LoadIntegration::kNodal;
  std::vector<std::string> loads;
  bool train_on_loads = false;
  bool dynamics = false;
};

bool ReadSceneConfig(const std::string& path, SceneConfig* scene, std::string* error);

// "dirichlet" or "point_pairs"; false for anything else.
bool ParseConstraintModel(const std::string& text, ConstraintModel* model);

}  // namespace symmat

#endif  // SYMMAT_SCENE_SCENE_CONFIG_H_
