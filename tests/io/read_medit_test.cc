#include "symmat/io/read_medit.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "symmat/mesh/boundary_surface.h"
#include "tests/io/io_test_util.h"

namespace symmat {
namespace {

using testing::Exact;
using testing::ReplaceOnce;

// A test-side Medit writer: the boundary triangles and one edge besides the vertices and tets,
// with sections in an unusual order (Tetrahedra before Vertices) and a comment.
std::string WriteMedit(const TetMesh& mesh) {
  const BoundarySurface surface = ExtractBoundarySurface(mesh);
  std::string out = "MeshVersionFormatted 2\n\nDimension\n3\n# tets first\nTetrahedra\n" +
                    std::to_string(mesh.num_tets()) + "\n";
  for (int e = 0; e < mesh.num_tets(); ++e) {
    for (int j = 0; j < 4; ++j) out += std::to_string(mesh.T(e, j) + 1) + " ";
    out += "0\n";
  }
  out += "Triangles\n" + std::to_string(surface.F.rows()) + "\n";
  for (Eigen::Index f = 0; f < surface.F.rows(); ++f) {
    out += std::to_string(surface.F(f, 0) + 1) + " " + std::to_string(surface.F(f, 1) + 1) + " " +
           std::to_string(surface.F(f, 2) + 1) + " 3\n";
  }
  out += "Edges\n1\n1 2 0\nVertices\n" + std::to_string(mesh.num_nodes()) + "\n";
  for (int i = 0; i < mesh.num_nodes(); ++i) {
    out += Exact(mesh.V(i, 0)) + " " + Exact(mesh.V(i, 1)) + " " + Exact(mesh.V(i, 2)) + " 0\n";
  }
  return out + "End\n";
}

const char kTinyMesh[] =
    "MeshVersionFormatted 1\n"  // 1
    "Dimension 3\n"             // 2
    "Vertices\n"                // 3
    "4\n"                       // 4
    "0 0 0 0\n"                 // 5
    "1 0 0 0\n"                 // 6
    "0 1 0 0\n"                 // 7
    "0 0 1 0\n"                 // 8
    "Tetrahedra\n"              // 9
    "1\n"                       // 10
    "1 2 3 4 7\n"               // 11
    "End\n";                    // 12

std::string ParseError(const std::string& bytes) {
  TetMesh mesh;
  std::string error;
  EXPECT_FALSE(ParseMedit(bytes, "tiny.mesh", &mesh, nullptr, &error));
  return error;
}

TEST(ReadMedit, RoundTripsAndNotesSkippedSections) {
  const TetMesh mesh = testing::MakeJitteredBox();
  TetMesh read;
  std::vector<std::string> notes;
  std::string error;
  ASSERT_TRUE(ParseMedit(WriteMedit(mesh), "box.mesh", &read, &notes, &error)) << error;
  testing::ExpectSameMesh(mesh, read);
  ASSERT_EQ(notes.size(), 2u);
  EXPECT_CONTAINS(
      notes[0],
      "box.mesh: skipped " + std::to_string(ExtractBoundarySurface(mesh).F.rows()) + " Triangles");
  EXPECT_CONTAINS(notes[1], "skipped 1 Edges");
}

TEST(ReadMedit, ReadsFromAPath) {
  const testing::ScopedTempDir temp;
  const std::string path = temp.File("box.mesh");
  const TetMesh mesh = testing::MakeJitteredBox();
  testing::WriteStringToFile(path, WriteMedit(mesh));
  TetMesh read;
  std::string error;
  ASSERT_TRUE(ReadMedit(path, &read, nullptr, &error)) << error;
  testing::ExpectSameMesh(mesh, read);
}

TEST(ReadMedit, RejectsBadHeader) {
  EXPECT_CONTAINS(ParseError("Vertices 4\n"), "tiny.mesh:1: not a Medit file");
  std::string bytes = kTinyMesh;
  ReplaceOnce(&bytes, "Dimension 3", "Dimension 2");
  EXPECT_CONTAINS(ParseError(bytes), "tiny.mesh:2: dimension 2 is not 3");
  bytes = kTinyMesh;
  ReplaceOnce(&bytes, "MeshVersionFormatted 1", "MeshVersionFormatted 9");
  EXPECT_CONTAINS(ParseError(bytes), "tiny.mesh:1: unsupported MeshVersionFormatted 9");
}

TEST(ReadMedit, RejectsUnknownSection) {
  std::string bytes = kTinyMesh;
  ReplaceOnce(&bytes, "Tetrahedra\n", "Tetraeder\n");
  EXPECT_CONTAINS(ParseError(bytes), "tiny.mesh:9: unknown section 'Tetraeder'");
}

TEST(ReadMedit, RejectsMissingSection) {
  std::string bytes(kTinyMesh);
  bytes.resize(bytes.find("Tetrahedra"));
  EXPECT_CONTAINS(ParseError(bytes), "missing section Tetrahedra");
  EXPECT_CONTAINS(
      ParseError("MeshVersionFormatted 1\nDimension 3\nTetrahedra\n1\n1 2 3 4 0\nEnd\n"),
      "missing section Vertices");
}

TEST(ReadMedit, RejectsTruncatedFileAndWrongCounts) {
  std::string bytes(kTinyMesh);
  bytes.resize(bytes.find("1 2 3 4 7") + 6);
  EXPECT_CONTAINS(ParseError(bytes), "tiny.mesh:10: number of Tetrahedra 1 is out of range");
  bytes = kTinyMesh;
  ReplaceOnce(&bytes, "Vertices\n4\n", "Vertices\n5\n");
  EXPECT_CONTAINS(ParseError(bytes),
                  "tiny.mesh:9: expected a coordinate of vertex 5, found 'Tetrahedra'");
}

TEST(ReadMedit, RejectsNonNumericTokenAndNan) {
  std::string bytes = kTinyMesh;
  ReplaceOnce(&bytes, "1 0 0 0", "1 0 x 0");
  EXPECT_CONTAINS(ParseError(bytes), "tiny.mesh:6: expected a coordinate of vertex 2, found 'x'");
  bytes = kTinyMesh;
  ReplaceOnce(&bytes, "1 0 0 0", "1 0 inf 0");
  EXPECT_CONTAINS(ParseError(bytes), "tiny.mesh:6: vertex 2 has a non-finite coordinate");
}

TEST(ReadMedit, RejectsIndexOutOfRange) {
  std::string bytes = kTinyMesh;
  ReplaceOnce(&bytes, "1 2 3 4 7", "1 2 3 5 7");
  EXPECT_CONTAINS(ParseError(bytes),
                  "tiny.mesh:11: tetrahedron 1 references vertex 5, but there are 4 vertices");
}

TEST(ReadMedit, SurvivesRandomCorruption) {
  const std::string original = WriteMedit(testing::MakeJitteredBox());
  unsigned state = 7;
  auto next = [&state]() { return state = state * 1103515245u + 12345u; };
  for (int trial = 0; trial < 500; ++trial) {
    std::string bytes = original;
    for (int k = 0; k < 3; ++k)
      bytes[(next() >> 8) % bytes.size()] = static_cast<char>(next() >> 16);
    if (trial % 5 == 0) bytes.resize((next() >> 8) % bytes.size());
    TetMesh read;
    std::string error;
    if (!ParseMedit(bytes, "x.mesh", &read, nullptr, &error)) EXPECT_CONTAINS(error, "x.mesh");
  }
}

}  // namespace
}  // namespace symmat
