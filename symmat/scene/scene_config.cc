#include "symmat/scene/scene_config.h"

#include <set>

#include <nlohmann/json.hpp>

#include "symmat/io/read_file.h"

namespace symmat {
namespace {

std::string Folder(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? std::string() : path.substr(0, slash + 1);
}

}  // namespace

bool ParseConstraintModel(const std::string& text, ConstraintModel* model) {
  if (text == "dirichlet") {
    *model = ConstraintModel::kDirichlet;
  } else if (text == "point_pairs") {
    *model = ConstraintModel::kPointPairs;
  } else {
    return false;
  }
  return true;
}

bool ReadSceneConfig(const std::string& path, SceneConfig* scene, std::string* error) {
  std::string text;
  if (!ReadFileToString(path, &text, error)) return false;
  const nlohmann::json json = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (json.is_discarded() || !json.is_object()) {
    *error = path + ": not a JSON object (check for a syntax error)";
    return false;
  }
  static const std::set<std::string> kKeys = {
      "name", "mesh",        "youngs_modulus",   "poisson_ratio", "density",        "symmetry",
      "fix",  "constraints", "load_integration", "loads",         "train_on_loads", "dynamics"};
  for (auto it = json.begin(); it != json.end(); ++it) {
    if (!kKeys.count(it.key())) {
      *error = path + ": unknown key \"" + it.key() + "\"";
      return false;
    }
  }
  auto bad = [&](const char* key, const char* what) {
    *error = path + ": \"" + key + "\" must be " + what;
    return false;
  };
  auto get_string = [&](const char* key, bool required, std::string* value) {
    if (!json.contains(key)) return required ? bad(key, "given (a string)") : true;
    if (!json[key].is_string()) return bad(key, "a string");
    *value = json[key].get<std::string>();
    return true;
  };
  auto get_number = [&](const char* key, double* value) {
    if (!json.contains(key)) return true;
    if (!json[key].is_number()) return bad(key, "a number");
    *value = json[key].get<double>();
    return true;
  };
  auto get_bool = [&](const char* key, bool* value) {
    if (!json.contains(key)) return true;
    if (!json[key].is_boolean()) return bad(key, "true or false");
    *value = json[key].get<bool>();
    return true;
  };
  std::string mesh;
  if (!get_string("name", false, &scene->name) || !get_string("mesh", true, &mesh) ||
      !get_string("symmetry", true, &scene->symmetry) || !get_string("fix", true, &scene->fix) ||
      !get_number("youngs_modulus", &scene->material.youngs_modulus) ||
      !get_number("poisson_ratio", &scene->material.poisson_ratio) ||
      !get_number("density", &scene->material.density) ||
      !get_bool("train_on_loads", &scene->train_on_loads) ||
      !get_bool("dynamics", &scene->dynamics)) {
    return false;
  }
  scene->mesh_path = (!mesh.empty() && mesh[0] == '/') ? mesh : Folder(path) + mesh;
  std::string constraints = "dirichlet";
  if (!get_string("constraints", false, &constraints)) return false;
  if (!ParseConstraintModel(constraints, &scene->constraints))
    return bad("constraints", "\"dirichlet\" or \"point_pairs\"");
  std::string load_integration = "nodal";
  if (!get_string("load_integration", false, &load_integration)) return false;
  if (!ParseLoadIntegration(load_integration, &scene->load_integration))
    return bad("load_integration", "\"consistent\" or \"nodal\"");
  if (json.contains("loads")) {
    if (!json["loads"].is_array()) return bad("loads", "an array of load names");
    scene->loads.clear();
    for (const auto& load : json["loads"]) {
      if (!load.is_string()) return bad("loads", "an array of load names");
      scene->loads.push_back(load.get<std::string>());
    }
  }
  return true;
}

}  // namespace symmat
