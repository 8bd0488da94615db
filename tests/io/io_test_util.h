// Helpers shared by the symmat/io tests: a jittered box mesh, temporary directories (ScopedTempDir),
// whole-file reads and writes, and exact mesh comparison.
#ifndef SYMMAT_TESTS_IO_IO_TEST_UTIL_H_
#define SYMMAT_TESTS_IO_IO_TEST_UTIL_H_

#include <dirent.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "symmat/mesh/tet_mesh.h"
#include "tests/support/scoped_temp_dir.h"
#include "tests/support/test_meshes.h"

namespace symmat {
namespace testing {

// A 3 x 2 x 2 box of 72 positively oriented tets with every coordinate perturbed, so that
// round trips are tested on doubles that are not short decimals.
inline TetMesh MakeJitteredBox() {
  TetMesh mesh =
      MakeBoxMesh(Eigen::Vector3d(-1.0, 0.0, 0.5), Eigen::Vector3d(2.0, 1.0, 1.5), 3, 2, 2);
  JitterNodes(&mesh, 0.05, 17);
  return mesh;
}

inline std::vector<std::string> ListDir(const std::string& dir) {
  std::vector<std::string> names;
  if (DIR* d = opendir(dir.c_str())) {
    while (dirent* entry = readdir(d)) {
      const std::string name = entry->d_name;
      if (name != "." && name != "..") names.push_back(name);
    }
    closedir(d);
  }
  return names;
}

inline void WriteStringToFile(const std::string& path, const std::string& contents) {
  std::ofstream out(path, std::ios::binary);
  out << contents;
  ASSERT_TRUE(out.good()) << path;
}

inline std::string ReadStringFromFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

inline bool FileExists(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (f != nullptr) std::fclose(f);
  return f != nullptr;
}

// Node positions bit for bit, and the same tets.
inline void ExpectSameMesh(const TetMesh& expected, const TetMesh& actual) {
  ASSERT_EQ(expected.num_nodes(), actual.num_nodes());
  ASSERT_EQ(expected.num_tets(), actual.num_tets());
  EXPECT_TRUE(expected.V == actual.V)
      << "max difference " << (expected.V - actual.V).cwiseAbs().maxCoeff();
  EXPECT_TRUE(expected.T == actual.T);
}

// Text that reads back as the same double.
inline std::string Exact(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.17g", x);
  return buffer;
}

// Replaces the first occurrence of `from` in *text by `to`; fails the test if there is none.
inline void ReplaceOnce(std::string* text, const std::string& from, const std::string& to) {
  const size_t at = text->find(from);
  ASSERT_NE(at, std::string::npos) << from;
  text->replace(at, from.size(), to);
}

// For EXPECT_CONTAINS: whether `text` contains `part`.
inline ::testing::AssertionResult AssertContains(const char* text_expr, const char* part_expr,
                                                 const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << text_expr << " is \"" << text << "\", which does not contain " << part_expr << " = \""
         << part << "\"";
}

}  // namespace testing
}  // namespace symmat

#define EXPECT_CONTAINS(text, part) \
  EXPECT_PRED_FORMAT2(::symmat::testing::AssertContains, text, part)

#endif  // SYMMAT_TESTS_IO_IO_TEST_UTIL_H_
