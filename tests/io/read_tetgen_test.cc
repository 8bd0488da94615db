#include "symmat/io/read_tetgen.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "tests/io/io_test_util.h"

namespace symmat {
namespace {

using testing::Exact;
using testing::ReplaceOnce;

struct TetgenFiles {
  std::string node;
  std::string ele;
};

// A test-side TetGen writer with comments, one point attribute, boundary markers and one
// tetrahedron attribute, numbered from `base`.
TetgenFiles WriteTetgen(const TetMesh& mesh, int base) {
  TetgenFiles files;
  files.node = "# written by the test\n" + std::to_string(mesh.num_nodes()) + "  3  1  1\n";
  for (int i = 0; i < mesh.num_nodes(); ++i) {
    files.node += std::to_string(base + i) + "  " + Exact(mesh.V(i, 0)) + "  " +
                  Exact(mesh.V(i, 1)) + "  " + Exact(mesh.V(i, 2)) + "  0.5  " +
                  std::to_string(i % 2) + "\n";
  }
  files.node += "# end\n";
  files.ele = std::to_string(mesh.num_tets()) + "  4  1\n";
  for (int e = 0; e < mesh.num_tets(); ++e) {
    files.ele += std::to_string(base + e);
    for (int j = 0; j < 4; ++j) files.ele += "  " + std::to_string(base + mesh.T(e, j));
    files.ele += "  -1  # region\n";
  }
  return files;
}

// One tet numbered from 1; comments give line numbers.
const char kTinyNode[] =
    "4 3 0 0\n"   // 1
    "1 0 0 0\n"   // 2
    "2 1 0 0\n"   // 3
    "3 0 1 0\n"   // 4
    "4 0 0 1\n";  // 5
const char kTinyEle[] =
    "1 4 0\n"       // 1
    "1 1 2 3 4\n";  // 2

std::string ParseError(const std::string& node, const std::string& ele) {
  TetMesh mesh;
  std::string error;
  EXPECT_FALSE(ParseTetgen(node, "tiny.node", ele, "tiny.ele", &mesh, nullptr, &error));
  return error;
}

TEST(ReadTetgen, RoundTripsZeroAndOneBasedFiles) {
  const TetMesh mesh = testing::MakeJitteredBox();
  for (int base : {0, 1}) {
    const TetgenFiles files = WriteTetgen(mesh, base);
    TetMesh read;
    std::vector<std::string> notes;
    std::string error;
    ASSERT_TRUE(ParseTetgen(files.node, "box.node", files.ele, "box.ele", &read, &notes, &error))
        << error;
    testing::ExpectSameMesh(mesh, read);
    ASSERT_EQ(notes.size(), 1u);
    EXPECT_CONTAINS(notes[0], "numbering starts at " + std::to_string(base));
  }
}

TEST(ReadTetgen, ReadsByStemOrEitherFileName) {
  const testing::ScopedTempDir temp;
  const std::string& dir = temp.path();
  const TetMesh mesh = testing::MakeJitteredBox();
  const TetgenFiles files = WriteTetgen(mesh, 1);
  testing::WriteStringToFile(dir + "/box.node", files.node);
  testing::WriteStringToFile(dir + "/box.ele", files.ele);
  for (const std::string& path : {dir + "/box", dir + "/box.node", dir + "/box.ele"}) {
    TetMesh read;
    std::string error;
    ASSERT_TRUE(ReadTetgen(path, &read, nullptr, &error)) << error;
    testing::ExpectSameMesh(mesh, read);
  }
  TetMesh read;
  std::string error;
  EXPECT_FALSE(ReadTetgen(dir + "/missing", &read, nullptr, &error));
  EXPECT_CONTAINS(error, dir + "/missing.node: cannot open");
}

TEST(ReadTetgen, RejectsBadHeader) {
  EXPECT_CONTAINS(ParseError("four 3 0 0\n", kTinyEle),
                  "tiny.node:1: expected number of points, found 'four'");
  std::string node = kTinyNode;
  ReplaceOnce(&node, "4 3 0 0", "4 2 0 0");
  EXPECT_CONTAINS(ParseError(node, kTinyEle), "tiny.node:1: dimension 2 is not 3");
  EXPECT_CONTAINS(ParseError(kTinyNode, "1 10 0\n1 1 2 3 4 5 6 7 8 9 10\n"),
                  "tiny.ele:1: 10 nodes per tetrahedron; only linear (4-node) tetrahedra");
}

TEST(ReadTetgen, RejectsNonConsecutiveNumbering) {
  std::string node = kTinyNode;
  ReplaceOnce(&node, "3 0 1 0", "5 0 1 0");
  EXPECT_CONTAINS(ParseError(node, kTinyEle), "tiny.node:4: point number 5, expected 3");
  std::string first = kTinyNode;
  ReplaceOnce(&first, "1 0 0 0", "7 0 0 0");
  EXPECT_CONTAINS(ParseError(first, kTinyEle), "tiny.node:2: the first point is numbered 7");
}

TEST(ReadTetgen, RejectsTruncatedFiles) {
  // Point i is on line 3 + i; cut line 23 after its number and one coordinate.
  const TetgenFiles files = WriteTetgen(testing::MakeJitteredBox(), 0);
  size_t cut = 0;
  for (int line = 1; line < 23; ++line) cut = files.node.find('\n', cut) + 1;
  cut = files.node.find("  ", files.node.find("  ", cut) + 2);
  TetMesh mesh;
  std::string error;
  EXPECT_FALSE(ParseTetgen(files.node.substr(0, cut), "box.node", files.ele, "box.ele", &mesh,
                           nullptr, &error));
  EXPECT_CONTAINS(error, "box.node:23: unexpected end of file, expected a coordinate of point 20");
  // Counts that the rest of the file cannot hold are rejected before anything is allocated.
  std::string node = kTinyNode;
  node.resize(node.find("4 0 0 1") + 4);
  EXPECT_CONTAINS(ParseError(node, kTinyEle), "tiny.node:1: number of points 4 is out of range");
  EXPECT_CONTAINS(ParseError(kTinyNode, "1 4 0\n1 1 2 3"),
                  "tiny.ele:1: number of tetrahedra 1 is out of range");
  EXPECT_CONTAINS(ParseError(kTinyNode, "2 4 0\n1 1 2 3 4\n2 1 2 3 4\n3\n"),
                  "tiny.ele:4: unexpected '3' after the data");
}

TEST(ReadTetgen, RejectsWrongCounts) {
  std::string node = kTinyNode;
  ReplaceOnce(&node, "4 3 0 0", "3 3 0 0");
  EXPECT_CONTAINS(ParseError(node, kTinyEle), "tiny.node:5: unexpected '4' after the data");
}

TEST(ReadTetgen, RejectsNonNumericTokenAndNan) {
  std::string node = kTinyNode;
  ReplaceOnce(&node, "2 1 0 0", "2 1 O 0");
  EXPECT_CONTAINS(ParseError(node, kTinyEle),
                  "tiny.node:3: expected a coordinate of point 2, found 'O'");
  std::string nan = kTinyNode;
  ReplaceOnce(&nan, "2 1 0 0", "2 1 nan 0");
  EXPECT_CONTAINS(ParseError(nan, kTinyEle), "tiny.node:3: point 2 has a non-finite coordinate");
}

TEST(ReadTetgen, RejectsIndexOutOfRange) {
  EXPECT_CONTAINS(ParseError(kTinyNode, "1 4 0\n1 1 2 3 5\n"),
                  "tiny.ele:2: tetrahedron 1 references point 5, which is not in tiny.node");
  EXPECT_CONTAINS(ParseError(kTinyNode, "1 4 0\n1 0 2 3 4\n"), "references point 0");
}

TEST(ReadTetgen, SurvivesRandomCorruption) {
  const TetgenFiles files = WriteTetgen(testing::MakeJitteredBox(), 0);
  unsigned state = 99;
  auto next = [&state]() { return state = state * 1103515245u + 12345u; };
  for (int trial = 0; trial < 500; ++trial) {
    TetgenFiles bad = files;
    std::string& target = trial % 2 == 0 ? bad.node : bad.ele;
    for (int k = 0; k < 3; ++k)
      target[(next() >> 8) % target.size()] = static_cast<char>(next() >> 16);
    if (trial % 5 == 0) target.resize((next() >> 8) % target.size());
    TetMesh read;
    std::string error;
    if (!ParseTetgen(bad.node, "x.node", bad.ele, "x.ele", &read, nullptr, &error)) {
      EXPECT_CONTAINS(error, "x.");
    }
  }
}

}  // namespace
}  // namespace symmat
