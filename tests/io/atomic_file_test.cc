#include "symmat/io/atomic_file.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <string>
#include <utility>
#include <vector>

#include "symmat/io/write_pvd.h"
#include "tests/io/io_test_util.h"

namespace symmat {
namespace {

TEST(WriteFileAtomically, CreatesAndReplacesFilesLeavingNoTemporary) {
  const testing::ScopedTempDir temp;
  const std::string& dir = temp.path();
  const std::string path = dir + "/out.json";
  std::string error;
  ASSERT_TRUE(WriteFileAtomically(path, "first", &error)) << error;
  EXPECT_EQ(testing::ReadStringFromFile(path), "first");
  ASSERT_TRUE(WriteFileAtomically(path, std::string(100000, 'x'), &error)) << error;
  EXPECT_EQ(testing::ReadStringFromFile(path), std::string(100000, 'x'));
  EXPECT_EQ(testing::ListDir(dir), std::vector<std::string>{"out.json"});
}

TEST(WriteFileAtomically, ReportsMissingDirectoryByPath) {
  const testing::ScopedTempDir temp;
  const std::string& dir = temp.path();
  std::string error;
  EXPECT_FALSE(WriteFileAtomically(dir + "/missing/out.csv", "x", &error));
  EXPECT_CONTAINS(error, dir + "/missing/out.csv");
  EXPECT_CONTAINS(error, "No such file or directory");
  EXPECT_TRUE(testing::ListDir(dir).empty());
}

TEST(WriteFileAtomically, RemovesTheTemporaryWhenTheRenameFails) {
  // The target is a non-empty directory, so the rename fails after the data was written.
  const testing::ScopedTempDir temp;
  const std::string& dir = temp.path();
  const std::string target = dir + "/taken";
  ASSERT_EQ(mkdir(target.c_str(), 0755), 0);
  testing::WriteStringToFile(target + "/inside", "keep");
  std::string error;
  EXPECT_FALSE(WriteFileAtomically(target, "new contents", &error));
  EXPECT_CONTAINS(error, target + ": rename failed");
  EXPECT_EQ(testing::ListDir(dir), std::vector<std::string>{"taken"});
  EXPECT_EQ(testing::ReadStringFromFile(target + "/inside"), "keep");
}

TEST(WritePvd, ListsTheFramesInOrder) {
  const testing::ScopedTempDir temp;
  const std::string path = temp.File("run.pvd");
  std::string error;
  ASSERT_TRUE(WritePvd(path, {{0.0, "frame_0.vtu"}, {0.25, "frame_1 & more.vtu"}}, &error))
      << error;
  const std::string text = testing::ReadStringFromFile(path);
  EXPECT_CONTAINS(text, "<VTKFile type=\"Collection\"");
  const size_t first =
      text.find("<DataSet timestep=\"0\" group=\"\" part=\"0\" file=\"frame_0.vtu\"/>");
  const size_t second =
      text.find("timestep=\"0.25\" group=\"\" part=\"0\" file=\"frame_1 &amp; more.vtu\"");
  ASSERT_NE(first, std::string::npos) << text;
  ASSERT_NE(second, std::string::npos) << text;
  EXPECT_LT(first, second);
}

TEST(WritePvd, RejectsNonFiniteTimesAndUnwritablePaths) {
  const testing::ScopedTempDir temp;
  const std::string& dir = temp.path();
  std::string error;
  EXPECT_FALSE(WritePvd(dir + "/run.pvd", {{1.0 / 0.0, "a.vtu"}}, &error));
  EXPECT_CONTAINS(error, dir + "/run.pvd: frame 0 has a non-finite time");
  EXPECT_FALSE(WritePvd(dir + "/missing/run.pvd", {{0.0, "a.vtu"}}, &error));
  EXPECT_CONTAINS(error, dir + "/missing/run.pvd");
  EXPECT_TRUE(testing::ListDir(dir).empty());
}

}  // namespace
}  // namespace symmat
