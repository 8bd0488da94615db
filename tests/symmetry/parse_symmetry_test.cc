#include "symmat/symmetry/parse_symmetry.h"

#include <gtest/gtest.h>
#include <Eigen/LU>

#include <cstdlib>

#include "symmat/symmetry/builtin_groups.h"

namespace symmat {
namespace {

::testing::AssertionResult HasText(const std::string& message, const std::string& text) {
  if (message.find(text) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "'" << message << "' does not contain '" << text << "'";
}

std::unique_ptr<SymmetryGroup> Parse(const std::string& spec) {
  std::unique_ptr<SymmetryGroup> group;
  std::string error;
  EXPECT_TRUE(ParseSymmetry(spec, &group, &error)) << spec << ": " << error;
  return group;
}

// Expects the spec to be rejected with a message that quotes it and contains `text`.
void ExpectRejected(const std::string& spec, const std::string& text) {
  std::unique_ptr<SymmetryGroup> group;
  std::string error;
  EXPECT_FALSE(ParseSymmetry(spec, &group, &error)) << spec;
  EXPECT_TRUE(HasText(error, "'" + spec + "'")) << error;
  EXPECT_TRUE(HasText(error, text)) << error;
}

TEST(ParseSymmetry, ReadsAReflectionWithANormalThatNeedNotBeUnitLength) {
  const auto group = Parse("reflection:1,2,3:0,0,-4");
  ASSERT_TRUE(group);
  const std::vector<Isometry> elements = group->NonIdentityElements();
  ASSERT_EQ(elements.size(), 1u);
  EXPECT_LT((elements[0].T - Eigen::Vector3d(1, 1, -1).asDiagonal().toDenseMatrix()).norm(), 1e-15);
  // The plane z = 3 is fixed.
  EXPECT_LT((elements[0].Apply({7, -2, 3}) - Eigen::Vector3d(7, -2, 3)).norm(), 1e-14);
  EXPECT_LT((elements[0].Apply({0, 0, 4}) - Eigen::Vector3d(0, 0, 2)).norm(), 1e-14);
}

TEST(ParseSymmetry, ReadsACyclicGroupOfEachOrder) {
  for (int n = 2; n <= 7; ++n) {
    const auto group = Parse("cyclic:0,0,1:0,0,3:" + std::to_string(n));
    ASSERT_TRUE(group);
    const std::vector<Isometry> elements = group->NonIdentityElements();
    ASSERT_EQ(elements.size(), static_cast<size_t>(n - 1));
    // The first element turns e_x by 2 pi / n about z.
    EXPECT_LT((elements[0].T * Eigen::Vector3d::UnitX() -
               Eigen::Vector3d(std::cos(2 * M_PI / n), std::sin(2 * M_PI / n), 0))
                  .norm(),
              1e-14);
    EXPECT_LT((elements[0].Apply({0, 0, 5}) - Eigen::Vector3d(0, 0, 5)).norm(), 1e-14);
  }
}

TEST(ParseSymmetry, ReadsADihedralGroupWithItsMirrors) {
  const auto group = Parse("dihedral:0,0,0:0,0,1:3:0,1,0");
  ASSERT_TRUE(group);
  const std::vector<Isometry> elements = group->NonIdentityElements();
  ASSERT_EQ(elements.size(), 5u);
  int reflections = 0;
  for (const Isometry& g : elements) reflections += g.T.determinant() < 0;
  EXPECT_EQ(reflections, 3);
  std::string error;
  EXPECT_TRUE(ValidateSymmetryGroup(*group, 1.0, &error)) << error;
}

TEST(ParseSymmetry, RejectsAWrongNumberOfFields) {
  ExpectRejected("reflection:0,0,0", "expected reflection:px,py,pz:nx,ny,nz");
  ExpectRejected("reflection:0,0,0:1,0,0:2", "expected reflection");
  ExpectRejected("cyclic:0,0,0:0,0,1", "expected cyclic:px,py,pz:ax,ay,az:n");
  ExpectRejected("cyclic:0,0,0:0,0,1:4:1,0,0", "expected cyclic");
  ExpectRejected("dihedral:0,0,0:0,0,1:4", "expected dihedral:px,py,pz:ax,ay,az:n:mx,my,mz");
  ExpectRejected("reflection:0,0:1,0,0", "point must be three numbers");
  ExpectRejected("reflection:0,0,0:1,0,0,0", "normal must be three numbers");
}

TEST(ParseSymmetry, RejectsNonNumericAndNonFiniteValues) {
  ExpectRejected("reflection:0,a,0:1,0,0", "point must be three numbers");
  ExpectRejected("reflection:0,0,0:1,0,x", "normal must be three numbers");
  ExpectRejected("reflection:0,0,0:1,,0", "normal must be three numbers");
  ExpectRejected("reflection:0,0,0:inf,0,0", "normal must be three numbers");
  ExpectRejected("reflection:nan,0,0:1,0,0", "point must be three numbers");
  ExpectRejected("reflection:0,0,0:1e400,0,0", "normal must be three numbers");
  ExpectRejected("cyclic:0,0,0:0,0,z:4", "axis must be three numbers");
  ExpectRejected("dihedral:0,0,0:0,0,1:4:1,0,q", "mirror normal must be three numbers");
}

TEST(ParseSymmetry, RejectsAZeroNormalOrAxis) {
  ExpectRejected("reflection:0,0,0:0,0,0", "normal must be non-zero");
  ExpectRejected("cyclic:0,0,0:0,0,0:4", "axis must be non-zero");
  ExpectRejected("dihedral:0,0,0:0,0,0:4:1,0,0", "axis must be non-zero");
  ExpectRejected("dihedral:0,0,0:0,0,1:4:0,0,0", "mirror normal must be non-zero");
}

TEST(ParseSymmetry, RejectsAnOrderBelowTwo) {
  ExpectRejected("cyclic:0,0,0:0,0,1:1", "at least 2");
  ExpectRejected("cyclic:0,0,0:0,0,1:0", "at least 2");
  ExpectRejected("cyclic:0,0,0:0,0,1:-3", "at least 2");
  ExpectRejected("dihedral:0,0,0:0,0,1:1:1,0,0", "at least 2");
}

TEST(ParseSymmetry, RejectsAnOrderThatIsNotAnInteger) {
  ExpectRejected("cyclic:0,0,0:0,0,1:2.5", "order n must be an integer");
  ExpectRejected("cyclic:0,0,0:0,0,1:four", "order n must be an integer");
  ExpectRejected("cyclic:0,0,0:0,0,1:", "order n must be an integer");
  ExpectRejected("dihedral:0,0,0:0,0,1:3.1:1,0,0", "order n must be an integer");
}

TEST(ParseSymmetry, RejectsAMirrorNormalNotPerpendicularToTheAxis) {
  ExpectRejected("dihedral:0,0,0:0,0,1:4:1,0,1", "perpendicular");
  ExpectRejected("dihedral:0,0,0:0,0,1:4:0,0,1", "perpendicular");
}

TEST(ParseSymmetry, RejectsAnUnknownKind) {
  ExpectRejected("mirror:0,0,0:1,0,0", "unknown kind 'mirror'");
  ExpectRejected("", "unknown kind");
}

// A normal of 1e200 is finite and non-zero, so the spec is valid (or, at worst, rejected with a
// message); the group it makes must be a true mirror. Its squared norm overflows, which a naive
// normalization turns into a zero vector. Run in a child process, so that a CHECK failure in the
// library fails this test instead of aborting the whole binary.
TEST(ParseSymmetry, AHugeButFiniteNormalStillGivesAProperMirror) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(
      {
        std::unique_ptr<SymmetryGroup> group;
        std::string error;
        if (!ParseSymmetry("reflection:0,0,0:1e200,0,0", &group, &error))
          std::exit(error.empty() ? 3 : 0);
        const std::vector<Isometry> elements = group->NonIdentityElements();
        const bool mirror =
            elements.size() == 1 &&
            (elements[0].Apply({1, 0, 0}) - Eigen::Vector3d(-1, 0, 0)).norm() < 1e-12;
        std::exit(mirror ? 0 : 4);
      },
      ::testing::ExitedWithCode(0), "");
}

}  // namespace
}  // namespace symmat
