#include "examples/cli/scene_flags.h"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <sstream>

#include "symmat/fem/blas_threads.h"
#include "symmat/io/read_mesh.h"
#include "symmat/io/read_vtu.h"
#include "symmat/io/write_vtu.h"
#include "symmat/symmetry/parse_symmetry.h"
#include "symmat/symmetry/symmetric_loads.h"

DEFINE_string(scene, SYMMAT_DEFAULT_SCENE,
              "Scene file (JSON) with the mesh, material, symmetry, fixed regions and loads. "
              "Flags given on the command line override it.");
DEFINE_string(mesh, "", "Tet mesh: .msh (Gmsh 2.2/4.1), .node/.ele (TetGen), .mesh (Medit), .vtu.");
DEFINE_string(symmetry, "",
              "reflection:px,py,pz:nx,ny,nz | cyclic:px,py,pz:ax,ay,az:n | "
              "dihedral:px,py,pz:ax,ay,az:n:mx,my,mz");
DEFINE_string(fix, "",
              "Fixed regions separated by ';': box:xmin,ymin,zmin,xmax,ymax,zmax | "
              "cylinder:px,py,pz:ax,ay,az:r | sphere:cx,cy,cz:r | slab:px,py,pz:nx,ny,nz:d");
DEFINE_string(constraints, "dirichlet",
              "How the --fix regions hold the mesh. Options are: dirichlet (the nodes inside, "
              "exactly), point_pairs "
              "(those nodes and their images under the group, by stiff springs: a symmetric set, "
              "the paper's model).");
DEFINE_string(load_integration, "nodal",
              "How the static step's body-force loads (the reported, guard and validation loads) "
              "become nodal forces. Options are: nodal (the density at the node times the nodal "
              "volume, METHOD.md section 8's convention), consistent (the Galerkin load, the "
              "integral of N_n b: a symmetric density has a symmetric resultant on any mesh). The "
              "mass step and symmat_simulate always lump, like the mass.");
DEFINE_double(youngs_modulus, 1e4, "Young's modulus E of the unscaled material.");
DEFINE_double(poisson_ratio, 0.3, "Poisson's ratio nu.");
DEFINE_double(density, 1.0, "Mass density (lumped mass).");
DEFINE_string(
    load, "scene",
    "Loads to evaluate, comma-separated: gravity, down_ends, outward, spin, random:SEED, "
    "surface:SEED (a traction on the boundary), field:SEED (a random smooth field), bump:SEED, "
    "tip:SEED, band:K (symmat/symmetry/symmetric_loads.h); and, anywhere in the list, band:all "
    "(the bands symmetric under the group), all (every named load symmetric under the group) "
    "and scene (the scene's loads). A load named twice is measured once.");
DEFINE_string(material, "",
              ".vtu with cell data stiffness_scale (and optional point data mass_scale).");
DEFINE_string(output, "", "Output .vtu (input mesh, input node order).");
DEFINE_string(report, "", "Output report .json.");
DEFINE_string(vtu_encoding, "base64", "Output .vtu encoding: base64 or ascii.");
DEFINE_int32(
    blas_threads, 1,
    "Threads of the BLAS behind the sparse Cholesky (OpenBLAS only; 1 is the measured best on "
    "small machines, see BUILD_NOTES.md).");

namespace symmat {
namespace cli {
namespace {

bool FlagSet(const char* name) { return !gflags::GetCommandLineFlagInfoOrDie(name).is_default; }

const VtuField* FindField(const std::vector<VtuField>& fields, const std::string& name) {
  for (const VtuField& f : fields) {
    if (f.name == name) return &f;
  }
  return nullptr;
}

bool ReadMaterial(const std::string& path, LoadedScene* scene, std::string* error) {
  const int num_tets = scene->mesh.num_tets(), num_nodes = scene->mesh.num_nodes();
  scene->stiffness_scale = Eigen::VectorXd::Ones(num_tets);
  scene->mass_scale = Eigen::VectorXd::Ones(num_nodes);
  if (path.empty()) return true;
  TetMesh material_mesh;
  std::vector<VtuField> point_data, cell_data;
  if (!ReadVtu(path, &material_mesh, &point_data, &cell_data, error)) {
    *error = "--material: " + *error;
    return false;
  }
  if (material_mesh.num_tets() != num_tets || material_mesh.num_nodes() != num_nodes) {
    std::ostringstream msg;
    msg << "--material=" << path << ": its mesh (" << material_mesh.num_nodes() << " nodes, "
        << material_mesh.num_tets() << " tets) is not the input mesh (" << num_nodes << " nodes, "
        << num_tets << " tets, same elements required)";
    *error = msg.str();
    return false;
  }
  // Element by element the same four nodes; their order may differ (a reader reorients
  // inverted tets by swapping two of them).
  for (int e = 0; e < num_tets; ++e) {
    Eigen::Vector4i a = material_mesh.T.row(e).transpose(), b = scene->mesh.T.row(e).transpose();
    std::sort(a.data(), a.data() + 4);
    std::sort(b.data(), b.data() + 4);
    if (a != b) {
      std::ostringstream msg;
      msg << "--material=" << path << ": element " << e << " has the nodes " << a.transpose()
          << " there and " << b.transpose() << " in the input mesh (same elements required)";
      *error = msg.str();
      return false;
    }
  }
  const VtuField* s = FindField(cell_data, "stiffness_scale");
  if (s == nullptr || s->values.cols() != 1) {
    *error = "--material=" + path + ": no scalar cell data array 'stiffness_scale'";
    return false;
  }
  for (int e = 0; e < num_tets; ++e) {
    if (!(s->values(e, 0) > 0) || !std::isfinite(s->values(e, 0))) {
      std::ostringstream msg;
      msg << "--material=" << path << ": stiffness_scale of element " << e << " is "
          << s->values(e, 0) << "; it must be positive and finite";
      *error = msg.str();
      return false;
    }
  }
  scene->stiffness_scale = s->values.col(0);
  if (const VtuField* r = FindField(point_data, "mass_scale")) {
    if (r->values.cols() != 1 || !(r->values.array() > 0).all() || !r->values.allFinite()) {
      *error = "--material=" + path +
               ": point data 'mass_scale' must be one positive finite value per node";
      return false;
    }
    scene->mass_scale = r->values.col(0);
  }
  return true;
}

// Checks before any work that an output flag names a file that can be written: its folder
// exists and is writable and the path is not a folder. A run that optimizes for minutes and
// then cannot write its result is a poor way to learn of a typo. (The write itself is atomic,
// see WriteFileAtomically(), so a later failure still leaves nothing behind.)
bool CheckOutputPath(const char* flag, const std::string& path, std::string* error) {
  if (path.empty()) return true;
  const size_t slash = path.find_last_of('/');
  const std::string dir = slash == std::string::npos ? "."
                          : slash == 0               ? "/"
                                                     : path.substr(0, slash);
  struct stat info;
  std::string reason;
  if (slash + 1 == path.size()) {
    reason = "it names a folder, not a file";
  } else if (stat(dir.c_str(), &info) != 0) {
    reason = "folder " + dir + ": " + std::strerror(errno);
  } else if (!S_ISDIR(info.st_mode)) {
    reason = dir + " is not a folder";
  } else if (access(dir.c_str(), W_OK | X_OK) != 0) {
    reason = "folder " + dir + ": " + std::strerror(errno);
  } else if (stat(path.c_str(), &info) == 0 && S_ISDIR(info.st_mode)) {
    reason = "it is a folder";
  }
  if (reason.empty()) return true;
  *error = std::string("--") + flag + "=" + path + ": cannot write the file: " + reason;
  return false;
}

}  // namespace

bool LoadScene(LoadedScene* scene, std::string* error) {
  SceneConfig& config = scene->config;
  VtuEncoding encoding;
  if (!CheckOutputPath("output", FLAGS_output, error) ||
      !CheckOutputPath("report", FLAGS_report, error) ||
      !ParseEncoding(FLAGS_vtu_encoding, &encoding, error)) {
    return false;
  }
  if (FLAGS_blas_threads < 1) {
    *error = "--blas_threads: must be at least 1, got " + std::to_string(FLAGS_blas_threads);
    return false;
  }
  SetBlasThreads(FLAGS_blas_threads);
  const bool scene_given =
      FlagSet("scene") || !(FlagSet("mesh") && FlagSet("symmetry") && FlagSet("fix"));
  if (scene_given && !ReadSceneConfig(FLAGS_scene, &config, error)) {
    *error = "--scene: " + *error;
    return false;
  }
  if (FlagSet("mesh")) config.mesh_path = FLAGS_mesh;
  if (FlagSet("symmetry")) config.symmetry = FLAGS_symmetry;
  if (FlagSet("fix")) config.fix = FLAGS_fix;
  if (FlagSet("constraints") && !ParseConstraintModel(FLAGS_constraints, &config.constraints)) {
    *error = "--constraints: expected dirichlet or point_pairs, got '" + FLAGS_constraints + "'";
    return false;
  }
  if (FlagSet("load_integration") &&
      !ParseLoadIntegration(FLAGS_load_integration, &config.load_integration)) {
    *error =
        "--load_integration: expected consistent or nodal, got '" + FLAGS_load_integration + "'";
    return false;
  }
  if (FlagSet("youngs_modulus") || !scene_given)
    config.material.youngs_modulus = FLAGS_youngs_modulus;
  if (FlagSet("poisson_ratio") || !scene_given) config.material.poisson_ratio = FLAGS_poisson_ratio;
  if (FlagSet("density") || !scene_given) config.material.density = FLAGS_density;
  if (config.name.empty()) config.name = config.mesh_path;

  std::vector<std::string> notes;
  if (!ReadMesh(config.mesh_path, &scene->mesh, &notes, error)) {
    *error = "--mesh: " + *error;
    return false;
  }
  for (const std::string& note : notes) std::fprintf(stderr, "note: %s\n", note.c_str());
  if (!ParseSymmetry(config.symmetry, &scene->group, error)) {
    *error = "--symmetry: " + *error;
    return false;
  }
  if (!ParseFixedRegions(config.fix, &scene->fixed_regions, error)) {
    *error = "--fix: " + *error;
    return false;
  }
  std::vector<std::string> warnings;
  scene->setup =
      StaticSetup::Create(scene->mesh, *scene->group, scene->fixed_regions, config.material,
                          &warnings, error, config.constraints, config.load_integration);
  if (!scene->setup) return false;
  for (const std::string& w : warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
  return ReadMaterial(FLAGS_material, scene, error);
}

namespace {

// The scene file's loads (every named load when it lists none). Under a --symmetry that replaced
// the scene's group they need not be symmetric: those that are not are left out, with a note.
std::vector<std::string> SceneLoadNames(const LoadedScene& scene) {
  const std::vector<std::string> names = scene.config.loads.empty()
                                             ? SymmetricLoadNames(scene.mesh, *scene.group)
                                             : scene.config.loads;
  if (!FlagSet("symmetry")) return names;
  std::vector<std::string> kept;
  for (const std::string& name : names) {
    SymmetricLoad load;
    std::string reason;
    if (MakeSymmetricLoad(name, scene.mesh, *scene.group, &load, &reason)) {
      kept.push_back(name);
    } else {
      std::fprintf(stderr, "note: scene load '%s' left out: %s\n", name.c_str(), reason.c_str());
    }
  }
  return kept;
}

// The load names one item of --load stands for.
std::vector<std::string> ExpandLoadItem(const LoadedScene& scene, const std::string& item) {
  if (item == "all") return SymmetricLoadNames(scene.mesh, *scene.group);
  if (item == "scene") return SceneLoadNames(scene);
  if (item == "band:all") return BandLoadNames(scene.mesh, *scene.group);
  if (item.empty()) return {};
  return {item};
}

}  // namespace

bool ResolveLoadNames(const LoadedScene& scene, const std::string& flag,
                      std::vector<std::string>* names, std::string* error) {
  names->clear();
  std::stringstream list(flag);
  std::string item;
  while (std::getline(list, item, ',')) {
    for (const std::string& name : ExpandLoadItem(scene, item)) {
      // A load named twice ("all,outward") is measured once.
      if (std::find(names->begin(), names->end(), name) == names->end()) names->push_back(name);
    }
  }
  if (names->empty()) {
    *error = "--load: no load named in '" + flag + "'";
    return false;
  }
  return true;
}

bool BuildLoads(const LoadedScene& scene, const std::vector<std::string>& names,
                LoadIntegration integration, Eigen::MatrixXd* loads, std::string* error) {
  if (!DiscretizeNamedLoads(names, scene.mesh, *scene.group, scene.setup->nodal_volumes(),
                            scene.setup->boundary_areas(), integration, loads, error)) {
    *error = "--load: " + *error;
    return false;
  }
  return true;
}

bool ParseEncoding(const std::string& flag, VtuEncoding* encoding, std::string* error) {
  if (flag == "base64") {
    *encoding = VtuEncoding::kBase64;
  } else if (flag == "ascii") {
    *encoding = VtuEncoding::kAscii;
  } else {
    *error = "--vtu_encoding: expected base64 or ascii, got '" + flag + "'";
    return false;
  }
  return true;
}

}  // namespace cli
}  // namespace symmat
