#include "symmat/io/read_gmsh.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "symmat/mesh/boundary_surface.h"
#include "symmat/mesh/validate_mesh.h"
#include "tests/io/io_test_util.h"

namespace symmat {
namespace {

using testing::Exact;
using testing::ReplaceOnce;

enum class Msh { k22Ascii, k22Binary, k41Ascii, k41Binary };

// Node i has tag 1000 - 7 i: decreasing, with gaps, so that only the file order gives indices.
uint64_t NodeTag(int i) { return 1000 - 7 * i; }

template <typename T>
void Put(std::string* out, T value, bool swap) {
  char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  if (swap) std::reverse(bytes, bytes + sizeof(T));
  out->append(bytes, sizeof(T));
}

// A test-side Gmsh writer: node 0 as a point (type 15), the boundary triangles (type 2), then
// the tets. Version 4.1 puts the first half of the nodes in a volume block and the rest in a
// parametric surface block (x y z u v).
std::string WriteMsh(const TetMesh& mesh, Msh variant, bool swap = false) {
  const BoundarySurface surface = ExtractBoundarySurface(mesh);
  const int num_nodes = mesh.num_nodes(), num_faces = static_cast<int>(surface.F.rows());
  const int num_tets = mesh.num_tets();
  const int num_elements = 1 + num_faces + num_tets;
  const bool binary = variant == Msh::k22Binary || variant == Msh::k41Binary;
  const bool v41 = variant == Msh::k41Ascii || variant == Msh::k41Binary;
  std::string out =
      std::string("$MeshFormat\n") + (v41 ? "4.1" : "2.2") + (binary ? " 1" : " 0") + " 8\n";
  if (binary) {
    Put<int32_t>(&out, 1, swap);
    out += "\n";
  }
  out += "$EndMeshFormat\n";
  if (v41) out += "$Entities\n0 0 1 1\n1 0 0 0 1 1 1 0 0\n1 0 0 0 1 1 1 0 1 1\n$EndEntities\n";
  out += "$Nodes\n";
  // Node tag j of element e of the given type.
  auto element_row = [&](int type, int e, int j) {
    if (type == 15) return NodeTag(0);
    if (type == 2) return NodeTag(surface.F(e, j));
    return NodeTag(mesh.T(e, j));
  };
  if (!v41) {
    out += std::to_string(num_nodes) + "\n";
    for (int i = 0; i < num_nodes; ++i) {
      if (binary) {
        Put<int32_t>(&out, static_cast<int32_t>(NodeTag(i)), swap);
        for (int d = 0; d < 3; ++d) Put<double>(&out, mesh.V(i, d), swap);
      } else {
        out += std::to_string(NodeTag(i)) + " " + Exact(mesh.V(i, 0)) + " " + Exact(mesh.V(i, 1)) +
               " " + Exact(mesh.V(i, 2)) + "\n";
      }
    }
    if (binary) out += "\n";
    out += "$EndNodes\n$Elements\n" + std::to_string(num_elements) + "\n";
    int id = 1;
    const int kinds[3][2] = {{15, 1}, {2, num_faces}, {4, num_tets}};
    const int sizes[3] = {1, 3, 4};
    for (int k = 0; k < 3; ++k) {
      if (binary) {
        Put<int32_t>(&out, kinds[k][0], swap);
        Put<int32_t>(&out, kinds[k][1], swap);
        Put<int32_t>(&out, 2, swap);
      }
      for (int e = 0; e < kinds[k][1]; ++e, ++id) {
        if (binary) {
          for (int32_t v : {id, 7, 1}) Put<int32_t>(&out, v, swap);
          for (int j = 0; j < sizes[k]; ++j) {
            Put<int32_t>(&out, static_cast<int32_t>(element_row(kinds[k][0], e, j)), swap);
          }
        } else {
          out += std::to_string(id) + " " + std::to_string(kinds[k][0]) + " 2 7 1";
          for (int j = 0; j < sizes[k]; ++j) {
            out += " " + std::to_string(element_row(kinds[k][0], e, j));
          }
          out += "\n";
        }
      }
    }
    if (binary) out += "\n";
    out += "$EndElements\n";
    return out;
  }
  // Version 4.1.
  const int half = num_nodes / 2;
  const int block_begin[2] = {0, half}, block_end[2] = {half, num_nodes};
  if (binary) {
    for (uint64_t v : {uint64_t{2}, uint64_t(num_nodes), NodeTag(num_nodes - 1), NodeTag(0)}) {
      Put<uint64_t>(&out, v, swap);
    }
  } else {
    out += "2 " + std::to_string(num_nodes) + " " + std::to_string(NodeTag(num_nodes - 1)) + " " +
           std::to_string(NodeTag(0)) + "\n";
  }
  for (int b = 0; b < 2; ++b) {
    const int dim = b == 0 ? 3 : 2, parametric = b;
    const int count = block_end[b] - block_begin[b];
    if (binary) {
      Put<int32_t>(&out, dim, swap);
      Put<int32_t>(&out, 1, swap);
      Put<int32_t>(&out, parametric, swap);
      Put<uint64_t>(&out, count, swap);
      for (int i = block_begin[b]; i < block_end[b]; ++i) Put<uint64_t>(&out, NodeTag(i), swap);
      for (int i = block_begin[b]; i < block_end[b]; ++i) {
        for (int d = 0; d < 3; ++d) Put<double>(&out, mesh.V(i, d), swap);
        for (int p = 0; p < parametric * dim; ++p) Put<double>(&out, 0.25, swap);
      }
    } else {
      out += std::to_string(dim) + " 1 " + std::to_string(parametric) + " " +
             std::to_string(count) + "\n";
      for (int i = block_begin[b]; i < block_end[b]; ++i) out += std::to_string(NodeTag(i)) + "\n";
      for (int i = block_begin[b]; i < block_end[b]; ++i) {
        out += Exact(mesh.V(i, 0)) + " " + Exact(mesh.V(i, 1)) + " " + Exact(mesh.V(i, 2));
        for (int p = 0; p < parametric * dim; ++p) out += " 0.25";
        out += "\n";
      }
    }
  }
  if (binary) out += "\n";
  out += "$EndNodes\n$Elements\n";
  const int kinds[3][3] = {{0, 15, 1}, {2, 2, num_faces}, {3, 4, num_tets}};
  const int sizes[3] = {1, 3, 4};
  if (binary) {
    for (uint64_t v : {uint64_t{3}, uint64_t(num_elements), uint64_t{1}, uint64_t(num_elements)}) {
      Put<uint64_t>(&out, v, swap);
    }
  } else {
    out += "3 " + std::to_string(num_elements) + " 1 " + std::to_string(num_elements) + "\n";
  }
  uint64_t id = 1;
  for (int k = 0; k < 3; ++k) {
    if (binary) {
      Put<int32_t>(&out, kinds[k][0], swap);
      Put<int32_t>(&out, 1, swap);
      Put<int32_t>(&out, kinds[k][1], swap);
      Put<uint64_t>(&out, kinds[k][2], swap);
    } else {
      out += std::to_string(kinds[k][0]) + " 1 " + std::to_string(kinds[k][1]) + " " +
             std::to_string(kinds[k][2]) + "\n";
    }
    for (int e = 0; e < kinds[k][2]; ++e, ++id) {
      if (binary) {
        Put<uint64_t>(&out, id, swap);
        for (int j = 0; j < sizes[k]; ++j)
          Put<uint64_t>(&out, element_row(kinds[k][1], e, j), swap);
      } else {
        out += std::to_string(id);
        for (int j = 0; j < sizes[k]; ++j)
          out += " " + std::to_string(element_row(kinds[k][1], e, j));
        out += "\n";
      }
    }
  }
  if (binary) out += "\n";
  out += "$EndElements\n";
  return out;
}

// A one-tet MSH 2.2 file; the comments give the line numbers the tests rely on.
const char kTinyMsh[] =
    "$MeshFormat\n"        // 1
    "2.2 0 8\n"            // 2
    "$EndMeshFormat\n"     // 3
    "$Nodes\n"             // 4
    "4\n"                  // 5
    "1 0 0 0\n"            // 6
    "2 1 0 0\n"            // 7
    "3 0 1 0\n"            // 8
    "4 0 0 1\n"            // 9
    "$EndNodes\n"          // 10
    "$Elements\n"          // 11
    "2\n"                  // 12
    "1 2 2 0 1 1 2 3\n"    // 13
    "2 4 2 0 1 1 2 3 4\n"  // 14
    "$EndElements\n";      // 15

std::string ParseError(const std::string& bytes) {
  TetMesh mesh;
  std::vector<std::string> notes;
  std::string error;
  EXPECT_FALSE(ParseGmshMsh(bytes, "tiny.msh", &mesh, &notes, &error));
  return error;
}

class ReadGmshRoundTrip : public ::testing::TestWithParam<std::pair<Msh, bool>> {};

TEST_P(ReadGmshRoundTrip, ReadsBackExactlyWhatWasWrittenAndNotesSkippedTypes) {
  const TetMesh mesh = testing::MakeJitteredBox();
  const std::string bytes = WriteMsh(mesh, GetParam().first, GetParam().second);
  TetMesh read;
  std::vector<std::string> notes;
  std::string error;
  ASSERT_TRUE(ParseGmshMsh(bytes, "box.msh", &read, &notes, &error)) << error;
  testing::ExpectSameMesh(mesh, read);
  const int num_faces = static_cast<int>(ExtractBoundarySurface(mesh).F.rows());
  ASSERT_EQ(notes.size(), 2u);
  EXPECT_CONTAINS(notes[0],
                  "skipped " + std::to_string(num_faces) + " elements of type 2 (triangle)");
  EXPECT_CONTAINS(notes[1], "skipped 1 elements of type 15 (point)");
}

INSTANTIATE_TEST_SUITE_P(
    AllVariants, ReadGmshRoundTrip,
    ::testing::Values(std::make_pair(Msh::k22Ascii, false), std::make_pair(Msh::k22Binary, false),
                      std::make_pair(Msh::k22Binary, true), std::make_pair(Msh::k41Ascii, false),
                      std::make_pair(Msh::k41Binary, false), std::make_pair(Msh::k41Binary, true)));

TEST(ReadGmsh, ReadsRealGmshFilesWithTetsOnly) {
  std::vector<TetMesh> meshes;
  for (const char* name : {"box_msh22_ascii.msh", "box_msh22_binary.msh", "box_msh41_ascii.msh",
                           "box_msh41_binary.msh"}) {
    SCOPED_TRACE(name);
    const std::string path = std::string(SYMMAT_TEST_DATA_DIR) + "/io/" + name;
    TetMesh mesh;
    std::vector<std::string> notes;
    std::string error;
    ASSERT_TRUE(ReadGmshMsh(path, &mesh, &notes, &error)) << error;
    EXPECT_GT(mesh.num_tets(), 100);
    std::string all_notes;
    for (const std::string& note : notes) all_notes += note + "\n";
    EXPECT_CONTAINS(all_notes, "of type 1 (line)");
    EXPECT_CONTAINS(all_notes, "of type 2 (triangle)");
    EXPECT_CONTAINS(all_notes, "of type 15 (point)");
    EXPECT_EQ(all_notes.find("type 4 "), std::string::npos);
    MeshValidationReport report;
    ASSERT_TRUE(ValidateMesh(path, &mesh, &report, &error)) << error;
    double volume = 0;
    for (int t = 0; t < mesh.num_tets(); ++t) volume += testing::SignedTetVolume(mesh, t);
    EXPECT_NEAR(volume, 0.5, 1e-12);
    meshes.push_back(mesh);
  }
  // ASCII and binary of the same version hold the same mesh (Gmsh writes ASCII with 16 digits).
  for (int i : {0, 2}) {
    EXPECT_TRUE(meshes[i].T == meshes[i + 1].T);
    EXPECT_LE((meshes[i].V - meshes[i + 1].V).cwiseAbs().maxCoeff(), 1e-15);
  }
}

TEST(ReadGmsh, ReadsTheTinyFile) {
  TetMesh mesh;
  std::vector<std::string> notes;
  std::string error;
  ASSERT_TRUE(ParseGmshMsh(kTinyMsh, "tiny.msh", &mesh, &notes, &error)) << error;
  EXPECT_EQ(mesh.num_nodes(), 4);
  EXPECT_EQ(mesh.num_tets(), 1);
  EXPECT_EQ(mesh.T.row(0), Eigen::RowVector4i(0, 1, 2, 3));
}

TEST(ReadGmsh, RejectsBadHeader) {
  EXPECT_CONTAINS(ParseError("solid ascii\n"), "tiny.msh:1: not a Gmsh file");
  std::string bytes = kTinyMsh;
  ReplaceOnce(&bytes, "2.2 0 8", "2.2 0 4");
  EXPECT_CONTAINS(ParseError(bytes), "tiny.msh:2: data size 4");
}

TEST(ReadGmsh, RejectsUnknownVersion) {
  std::string bytes = kTinyMsh;
  ReplaceOnce(&bytes, "2.2 0 8", "3.0 0 8");
  EXPECT_CONTAINS(ParseError(bytes), "tiny.msh:2: unsupported MSH version '3.0'");
}

TEST(ReadGmsh, RejectsTruncatedNodesSection) {
  // Node i is on line 6 + i; cut line 26 after its tag and two coordinates.
  const std::string bytes = WriteMsh(testing::MakeJitteredBox(), Msh::k22Ascii);
  size_t cut = 0;
  for (int line = 1; line < 26; ++line) cut = bytes.find('\n', cut) + 1;
  for (int token = 0; token < 3; ++token) cut = bytes.find(' ', cut) + 1;
  EXPECT_CONTAINS(ParseError(bytes.substr(0, cut)),
                  "tiny.msh:26: unexpected end of file, expected a node coordinate");
}

TEST(ReadGmsh, RejectsWrongCounts) {
  std::string bytes = kTinyMsh;
  ReplaceOnce(&bytes, "$Nodes\n4\n", "$Nodes\n5\n");
  EXPECT_CONTAINS(ParseError(bytes), "tiny.msh:10: expected node tag, found '$EndNodes'");
  std::string v41 = WriteMsh(testing::MakeJitteredBox(), Msh::k41Ascii);
  ReplaceOnce(&v41, "$Nodes\n2 36 ", "$Nodes\n2 37 ");
  TetMesh mesh;
  std::string error;
  EXPECT_FALSE(ParseGmshMsh(v41, "v41.msh", &mesh, nullptr, &error));
  EXPECT_CONTAINS(error, "the node blocks hold 36 nodes, the $Nodes header says 37");
}

TEST(ReadGmsh, RejectsNonNumericToken) {
  std::string bytes = kTinyMsh;
  ReplaceOnce(&bytes, "2 1 0 0", "2 1 zero 0");
  EXPECT_CONTAINS(ParseError(bytes), "tiny.msh:7: expected a node coordinate, found 'zero'");
}

TEST(ReadGmsh, RejectsNonFiniteCoordinate) {
  std::string bytes = kTinyMsh;
  ReplaceOnce(&bytes, "3 0 1 0", "3 0 nan 0");
  EXPECT_CONTAINS(ParseError(bytes), "tiny.msh:8: node tag 3 has a non-finite coordinate");
}

TEST(ReadGmsh, RejectsNodeTagOutOfRange) {
  std::string bytes = kTinyMsh;
  ReplaceOnce(&bytes, "2 4 2 0 1 1 2 3 4", "2 4 2 0 1 1 2 3 9");
  EXPECT_CONTAINS(ParseError(bytes),
                  "tiny.msh:14: element 2 references node tag 9, which is not in $Nodes");
}

TEST(ReadGmsh, RejectsDuplicateNodeTag) {
  std::string bytes = kTinyMsh;
  ReplaceOnce(&bytes, "3 0 1 0", "2 0 1 0");
  EXPECT_CONTAINS(ParseError(bytes), "tiny.msh:8: node tag 2 appears twice");
}

TEST(ReadGmsh, RejectsMissingSections) {
  const std::string no_elements(kTinyMsh, std::strstr(kTinyMsh, "$Elements"));
  EXPECT_CONTAINS(ParseError(no_elements), "missing $Elements section");
  EXPECT_CONTAINS(ParseError("$MeshFormat\n2.2 0 8\n$EndMeshFormat\n"), "missing $Nodes section");
  std::string unclosed = kTinyMsh;
  ReplaceOnce(&unclosed, "$Elements", "$PhysicalNames");
  EXPECT_CONTAINS(ParseError(unclosed), "not closed by $EndPhysicalNames");
}

TEST(ReadGmsh, RejectsFileWithoutTetrahedra) {
  std::string bytes = kTinyMsh;
  ReplaceOnce(&bytes, "2 4 2 0 1 1 2 3 4", "2 2 2 0 1 2 3 4");
  EXPECT_CONTAINS(ParseError(bytes), "no linear tetrahedra");
}

TEST(ReadGmsh, RejectsCountsLargerThanTheFile) {
  std::string bytes = kTinyMsh;
  ReplaceOnce(&bytes, "$Nodes\n4\n", "$Nodes\n2000000000\n");
  EXPECT_CONTAINS(ParseError(bytes), "tiny.msh:5: number of nodes 2000000000 is more than");
}

TEST(ReadGmsh, RejectsTruncatedBinaryWithByteOffset) {
  const std::string bytes = WriteMsh(testing::MakeJitteredBox(), Msh::k22Binary);
  const size_t nodes = bytes.find("$Nodes\n36\n") + std::strlen("$Nodes\n36\n");
  EXPECT_CONTAINS(ParseError(bytes.substr(0, nodes + 100)),
                  "tiny.msh: byte offset " + std::to_string(nodes) +
                      ": number of nodes 36 is more than the rest of the file holds");
  const std::string v41 = WriteMsh(testing::MakeJitteredBox(), Msh::k41Binary);
  EXPECT_CONTAINS(ParseError(v41.substr(0, v41.size() - 50)), "byte offset");
}

TEST(ReadGmsh, RejectsGarbageBinary) {
  std::string bytes = WriteMsh(testing::MakeJitteredBox(), Msh::k22Binary);
  const size_t marker = bytes.find("2.2 1 8\n") + 8;
  std::string bad_marker = bytes;
  bad_marker[marker] = 7;
  EXPECT_CONTAINS(ParseError(bad_marker), "byte offset " + std::to_string(marker) +
                                              ": the byte-order marker is not the integer 1");
  // The first element block header: type 15 becomes 99.
  const size_t elements = bytes.find("$Elements\n") + std::strlen("$Elements\n");
  const size_t block = bytes.find('\n', elements) + 1;
  bytes[block] = 99;
  EXPECT_CONTAINS(ParseError(bytes),
                  "byte offset " + std::to_string(block) + ": unknown element type 99");
}

TEST(ReadGmsh, ReportsMissingFileByPath) {
  TetMesh mesh;
  std::string error;
  EXPECT_FALSE(ReadGmshMsh("/nonexistent/dir/a.msh", &mesh, nullptr, &error));
  EXPECT_CONTAINS(error, "/nonexistent/dir/a.msh: cannot open");
}

TEST(ReadGmsh, SurvivesRandomCorruption) {
  const TetMesh mesh = testing::MakeJitteredBox();
  unsigned state = 12345;
  auto next = [&state]() { return state = state * 1103515245u + 12345u; };
  for (Msh variant : {Msh::k22Ascii, Msh::k22Binary, Msh::k41Ascii, Msh::k41Binary}) {
    const std::string original = WriteMsh(mesh, variant);
    for (int trial = 0; trial < 300; ++trial) {
      std::string bytes = original;
      for (int k = 0; k < 4; ++k)
        bytes[(next() >> 8) % bytes.size()] = static_cast<char>(next() >> 16);
      if (trial % 3 == 0) bytes.resize((next() >> 8) % bytes.size());
      TetMesh read;
      std::string error;
      if (!ParseGmshMsh(bytes, "x.msh", &read, nullptr, &error)) {
        EXPECT_CONTAINS(error, "x.msh");
      }
    }
  }
}

}  // namespace
}  // namespace symmat
