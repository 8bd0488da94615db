#include "symmat/io/read_mesh.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "symmat/io/write_vtu.h"
#include "tests/io/io_test_util.h"

namespace symmat {
namespace {

const char kMedit[] =
    "MeshVersionFormatted 1\nDimension 3\nVertices\n5\n"
    "0 0 0 0\n1 0 0 0\n0 1 0 0\n0 0 1 0\n5 5 5 0\n"
    "Tetrahedra\n1\n1 2 4 3 0\nEnd\n";

std::string JoinNotes(const std::vector<std::string>& notes) {
  std::string all;
  for (const std::string& note : notes) all += note + "\n";
  return all;
}

TEST(ReadMesh, DispatchesByExtensionAndValidates) {
  const testing::ScopedTempDir temp;
  const std::string& dir = temp.path();
  // An inverted tet and an unreferenced node: reoriented and warned about.
  testing::WriteStringToFile(dir + "/tet.MESH", kMedit);
  TetMesh mesh;
  std::vector<std::string> notes;
  std::string error;
  ASSERT_TRUE(ReadMesh(dir + "/tet.MESH", &mesh, &notes, &error)) << error;
  EXPECT_GT(testing::SignedTetVolume(mesh, 0), 0);
  const std::string all = JoinNotes(notes);
  EXPECT_CONTAINS(all, dir + "/tet.MESH: reoriented 1 inverted elements (first: element 0)");
  EXPECT_CONTAINS(all, "1 nodes are not used by any element (first: node 4)");

  testing::WriteStringToFile(dir + "/tet.node", "4 3 0 0\n0 0 0 0\n1 1 0 0\n2 0 1 0\n3 0 0 1\n");
  testing::WriteStringToFile(dir + "/tet.ele", "1 4 0\n0 0 1 2 3\n");
  ASSERT_TRUE(ReadMesh(dir + "/tet.ele", &mesh, nullptr, &error)) << error;
  EXPECT_EQ(mesh.num_tets(), 1);

  const TetMesh box = testing::MakeJitteredBox();
  ASSERT_TRUE(WriteVtu(dir + "/box.vtu", box, {}, {}, VtuEncoding::kBase64, &error)) << error;
  ASSERT_TRUE(ReadMesh(dir + "/box.vtu", &mesh, nullptr, &error)) << error;
  testing::ExpectSameMesh(box, mesh);

  notes.clear();
  ASSERT_TRUE(ReadMesh(std::string(SYMMAT_TEST_DATA_DIR) + "/io/box_msh41_binary.msh", &mesh,
                       &notes, &error))
      << error;
  EXPECT_CONTAINS(JoinNotes(notes), "elements of type 2 (triangle)");
}

TEST(ReadMesh, ReadsTheSceneMeshTetgenWrote) {
  // scenes/dumbbell_tetgen_4k: a gmsh surface filled by TetGen 1.5 (1-based, as TetGen writes).
  TetMesh mesh;
  std::vector<std::string> notes;
  std::string error;
  ASSERT_TRUE(
      ReadMesh(std::string(SYMMAT_SCENES_DIR) + "/dumbbell_tetgen_4k.node", &mesh, &notes, &error))
      << error;
  EXPECT_EQ(mesh.num_nodes(), 1348);
  EXPECT_EQ(mesh.num_tets(), 4313);
  for (int t = 0; t < mesh.num_tets(); ++t) ASSERT_GT(testing::SignedTetVolume(mesh, t), 0) << t;
  // TetGen's tets are positively oriented and it uses every point: the one note is the numbering.
  EXPECT_EQ(JoinNotes(notes), std::string(SYMMAT_SCENES_DIR) +
                                  "/dumbbell_tetgen_4k.node: point numbering starts at 1\n");
}

TEST(ReadMesh, RejectsUnknownExtensionsAndInvalidMeshes) {
  const testing::ScopedTempDir temp;
  const std::string& dir = temp.path();
  TetMesh mesh;
  std::string error;
  EXPECT_FALSE(ReadMesh(dir + "/mesh.stl", &mesh, nullptr, &error));
  EXPECT_CONTAINS(error, "mesh.stl: unknown mesh format '.stl'");
  // A flat tet: the reader accepts it, validation does not.
  testing::WriteStringToFile(dir + "/flat.mesh",
                             "MeshVersionFormatted 1\nDimension 3\nVertices\n4\n"
                             "0 0 0 0\n1 0 0 0\n0 1 0 0\n1 1 0 0\nTetrahedra\n1\n1 2 3 4 0\n");
  EXPECT_FALSE(ReadMesh(dir + "/flat.mesh", &mesh, nullptr, &error));
  EXPECT_CONTAINS(error, dir + "/flat.mesh: element 0 is degenerate (zero volume)");
}

}  // namespace
}  // namespace symmat
