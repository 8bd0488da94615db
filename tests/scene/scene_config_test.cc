#include "symmat/scene/scene_config.h"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "symmat/fem/fixed_regions.h"
#include "symmat/symmetry/parse_symmetry.h"
#include "tests/support/scoped_temp_dir.h"

namespace symmat {
namespace {

::testing::AssertionResult HasText(const std::string& message, const std::string& text) {
  if (message.find(text) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "'" << message << "' does not contain '" << text << "'";
}

// Writes `text` to `name` in a folder of this test binary's own, removed when it exits.
std::string WriteScene(const std::string& name, const std::string& text) {
  static const testing::ScopedTempDir dir("scene_config_test");
  const std::string path = dir.File(name);
  std::ofstream(path) << text;
  return path;
}

// Expects the file to be rejected with a message naming it and containing `text`.
void ExpectRejected(const std::string& name, const std::string& json, const std::string& text) {
  const std::string path = WriteScene(name, json);
  SceneConfig scene;
  std::string error;
  EXPECT_FALSE(ReadSceneConfig(path, &scene, &error)) << json;
  EXPECT_TRUE(HasText(error, path)) << error;
  EXPECT_TRUE(HasText(error, text)) << error;
}

const char kMinimal[] =
    R"({"mesh": "m.msh", "symmetry": "reflection:0,0,0:1,0,0", "fix": "box:0,0,0,1,1,1"})";

TEST(ReadSceneConfig, ReadsEverySceneShippedInTheScenesFolder) {
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(SYMMAT_SCENES_DIR)) {
    if (entry.path().extension() != ".json") continue;
    ++count;
    SceneConfig scene;
    std::string error;
    ASSERT_TRUE(ReadSceneConfig(entry.path().string(), &scene, &error)) << error;
    EXPECT_EQ(scene.name, entry.path().stem().string());
    EXPECT_TRUE(std::filesystem::exists(scene.mesh_path)) << scene.mesh_path;
    std::unique_ptr<SymmetryGroup> group;
    EXPECT_TRUE(ParseSymmetry(scene.symmetry, &group, &error)) << entry.path() << ": " << error;
    std::vector<FixedRegion> regions;
    EXPECT_TRUE(ParseFixedRegions(scene.fix, &regions, &error)) << entry.path() << ": " << error;
    EXPECT_GT(scene.material.youngs_modulus, 0);
    EXPECT_FALSE(scene.loads.empty());
  }
  EXPECT_GE(count, 10);
}

TEST(ReadSceneConfig, ReadsEveryFieldOfAScene) {
  SceneConfig scene;
  std::string error;
  ASSERT_TRUE(ReadSceneConfig(std::string(SYMMAT_SCENES_DIR) + "/fan5_3k.json", &scene, &error))
      << error;
  EXPECT_EQ(scene.name, "fan5_3k");
  EXPECT_EQ(scene.mesh_path, std::string(SYMMAT_SCENES_DIR) + "/fan5_3k.msh");
  EXPECT_EQ(scene.material.youngs_modulus, 10000);
  EXPECT_EQ(scene.material.poisson_ratio, 0.3);
  EXPECT_EQ(scene.material.density, 1.0);
  EXPECT_EQ(scene.symmetry, "cyclic:0,0,0:0,0,1:5");
  EXPECT_EQ(scene.fix, "cylinder:0,0,0:0,0,1:0.35");
  EXPECT_EQ(scene.loads, (std::vector<std::string>{"down_ends", "spin", "outward"}));
  EXPECT_TRUE(scene.dynamics);
  EXPECT_FALSE(scene.train_on_loads);
  EXPECT_EQ(scene.constraints, ConstraintModel::kDirichlet);   // the default
  EXPECT_EQ(scene.load_integration, LoadIntegration::kNodal);  // the default
  const std::string path = WriteScene(
      "point_pairs.json",
      R"({"mesh": "m.msh", "symmetry": "reflection:0,0,0:1,0,0", "fix": "box:0,0,0,1,1,1",
                              "constraints": "point_pairs", "load_integration": "consistent"})");
  ASSERT_TRUE(ReadSceneConfig(path, &scene, &error)) << error;
  EXPECT_EQ(scene.constraints, ConstraintModel::kPointPairs);
  EXPECT_EQ(scene.load_integration, LoadIntegration::kConsistent);
}

TEST(ReadSceneConfig, ResolvesTheMeshAgainstTheSceneFolderAndKeepsAbsolutePaths) {
  SceneConfig scene;
  std::string error;
  const std::string path = WriteScene("relative.json", kMinimal);
  ASSERT_TRUE(ReadSceneConfig(path, &scene, &error)) << error;
  EXPECT_EQ(scene.mesh_path, std::filesystem::path(path).parent_path().string() + "/m.msh");
  // Defaults for what is not given.
  EXPECT_EQ(scene.material.youngs_modulus, MaterialParameters().youngs_modulus);
  EXPECT_TRUE(scene.loads.empty());
  const std::string absolute = WriteScene(
      "absolute.json",
      R"({"mesh": "/data/m.msh", "symmetry": "reflection:0,0,0:1,0,0", "fix": "box:0,0,0,1,1,1",
                          "train_on_loads": true, "loads": ["gravity"], "youngs_modulus": 2e5})");
  ASSERT_TRUE(ReadSceneConfig(absolute, &scene, &error)) << error;
  EXPECT_EQ(scene.mesh_path, "/data/m.msh");
  EXPECT_TRUE(scene.train_on_loads);
  EXPECT_EQ(scene.material.youngs_modulus, 2e5);
}

TEST(ReadSceneConfig, RejectsAMissingFileNamingIt) {
  const std::string path = ::testing::TempDir() + "no_such_scene_file.json";
  SceneConfig scene;
  std::string error;
  EXPECT_FALSE(ReadSceneConfig(path, &scene, &error));
  EXPECT_TRUE(HasText(error, path)) << error;
}

TEST(ReadSceneConfig, RejectsMalformedJson) {
  ExpectRejected("malformed.json", R"({"mesh": "m.msh", "symmetry": )", "not a JSON object");
  ExpectRejected("trailing_comma.json", R"({"mesh": "m.msh",})", "not a JSON object");
  ExpectRejected("array.json", R"(["mesh", "m.msh"])", "not a JSON object");
  ExpectRejected("empty.json", "", "not a JSON object");
}

TEST(ReadSceneConfig, RejectsAnUnknownKey) {
  ExpectRejected(
      "unknown.json",
      R"({"mesh": "m.msh", "symmetry": "reflection:0,0,0:1,0,0", "fix": "box:0,0,0,1,1,1",)"
      R"( "youngs_modulu": 3})",
      "unknown key \"youngs_modulu\"");
}

TEST(ReadSceneConfig, RejectsValuesOfTheWrongType) {
  const std::string base = R"("symmetry": "reflection:0,0,0:1,0,0", "fix": "box:0,0,0,1,1,1")";
  ExpectRejected("mesh_number.json", "{\"mesh\": 3, " + base + "}", "\"mesh\" must be a string");
  ExpectRejected("modulus_string.json",
                 "{\"mesh\": \"m.msh\", \"youngs_modulus\": \"big\", " + base + "}",
                 "\"youngs_modulus\" must be a number");
  ExpectRejected("nu_bool.json", "{\"mesh\": \"m.msh\", \"poisson_ratio\": true, " + base + "}",
                 "\"poisson_ratio\" must be a number");
  ExpectRejected("constraints_glue.json",
                 "{\"mesh\": \"m.msh\", \"constraints\": \"glue\", " + base + "}",
                 "\"constraints\" must be \"dirichlet\" or \"point_pairs\"");
  ExpectRejected("integration_exact.json",
                 "{\"mesh\": \"m.msh\", \"load_integration\": \"exact\", " + base + "}",
                 "\"load_integration\" must be \"consistent\" or \"nodal\"");
  ExpectRejected("loads_string.json", "{\"mesh\": \"m.msh\", \"loads\": \"gravity\", " + base + "}",
                 "\"loads\" must be an array");
  ExpectRejected("loads_number.json",
                 "{\"mesh\": \"m.msh\", \"loads\": [\"gravity\", 2], " + base + "}",
                 "\"loads\" must be an array");
  ExpectRejected("dynamics_string.json",
                 "{\"mesh\": \"m.msh\", \"dynamics\": \"yes\", " + base + "}",
                 "\"dynamics\" must be true or false");
  ExpectRejected("name_number.json", "{\"mesh\": \"m.msh\", \"name\": 1, " + base + "}",
                 "\"name\" must be a string");
  ExpectRejected("fix_array.json",
                 R"({"mesh": "m.msh", "symmetry": "reflection:0,0,0:1,0,0", "fix": ["box"]})",
                 "\"fix\" must be a string");
}

TEST(ReadSceneConfig, RejectsAMissingRequiredKey) {
  ExpectRejected("no_mesh.json",
                 R"({"symmetry": "reflection:0,0,0:1,0,0", "fix": "box:0,0,0,1,1,1"})",
                 "\"mesh\" must be given");
  ExpectRejected("no_symmetry.json", R"({"mesh": "m.msh", "fix": "box:0,0,0,1,1,1"})",
                 "\"symmetry\" must be given");
  ExpectRejected("no_fix.json", R"({"mesh": "m.msh", "symmetry": "reflection:0,0,0:1,0,0"})",
                 "\"fix\" must be given");
}

}  // namespace
}  // namespace symmat
