#include "symmat/symmetry/symmetry_group.h"

#include <random>

#include <gtest/gtest.h>
#include <Eigen/Geometry>
#include <Eigen/QR>

#include "symmat/symmetry/builtin_groups.h"
#include "tests/symmetry/symmetric_meshes.h"

namespace symmat {
namespace {

using testing::ListedGroup;
using testing::TwoPerpendicularMirrors;

::testing::AssertionResult HasText(const std::string& message, const std::string& text) {
  if (message.find(text) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "'" << message << "' does not contain '" << text << "'";
}

Isometry RandomIsometry(std::mt19937* rng, bool reflect) {
  std::normal_distribution<double> normal;
  Eigen::Matrix3d A;
  for (int i = 0; i < 9; ++i) A(i) = normal(*rng);
  Eigen::Matrix3d Q = Eigen::HouseholderQR<Eigen::Matrix3d>(A).householderQ();
  if ((Q.determinant() < 0) != reflect) Q.col(0) *= -1;
  Isometry g;
  g.T = Q;
  g.t = Eigen::Vector3d(normal(*rng), normal(*rng), normal(*rng)) * 5;
  return g;
}

TEST(Isometry, ApplyInverseUndoesApplyForRotationsAndReflections) {
  std::mt19937 rng(7);
  std::normal_distribution<double> normal;
  for (int trial = 0; trial < 50; ++trial) {
    const Isometry g = RandomIsometry(&rng, trial % 2 == 1);
    for (int p = 0; p < 10; ++p) {
      const Eigen::Vector3d x(normal(rng), normal(rng), normal(rng));
      EXPECT_LT((g.ApplyInverse(g.Apply(x)) - x).norm(), 1e-13 * (1 + x.norm() + g.t.norm()));
      EXPECT_LT((g.Apply(g.ApplyInverse(x)) - x).norm(), 1e-13 * (1 + x.norm() + g.t.norm()));
      EXPECT_LT((g.Inverse().Apply(x) - g.ApplyInverse(x)).norm(),
                1e-13 * (1 + x.norm() + g.t.norm()));
    }
  }
}

TEST(Isometry, ComposeAppliesTheRightFactorFirst) {
  std::mt19937 rng(8);
  const Isometry a = RandomIsometry(&rng, false), b = RandomIsometry(&rng, true);
  const Eigen::Vector3d x(0.3, -1.2, 2.0);
  EXPECT_LT((a.Compose(b).Apply(x) - a.Apply(b.Apply(x))).norm(), 1e-12);
  EXPECT_GT((b.Compose(a).Apply(x) - a.Apply(b.Apply(x))).norm(), 1e-3);
}

TEST(ValidateSymmetryGroup, AcceptsEveryBuiltInGroup) {
  const Eigen::Vector3d p(0.3, -0.7, 1.1);
  std::string error;
  EXPECT_TRUE(ValidateSymmetryGroup(Reflection(p, {1, 2, -0.5}), 3.0, &error)) << error;
  for (int n = 2; n <= 7; ++n) {
    EXPECT_TRUE(ValidateSymmetryGroup(CyclicRotation(p, {0.2, -0.1, 1}, n), 3.0, &error))
        << "C" << n << ": " << error;
    EXPECT_TRUE(ValidateSymmetryGroup(Dihedral(p, {0, 0, 2}, n, {1, 1, 0}), 3.0, &error))
        << "D" << n << ": " << error;
  }
}

TEST(ValidateSymmetryGroup, AcceptsAUserDefinedGroupOfTwoPerpendicularMirrors) {
  const TwoPerpendicularMirrors group;
  EXPECT_EQ(group.NonIdentityElements().size(), 3u);
  std::string error;
  EXPECT_TRUE(ValidateSymmetryGroup(group, 2.0, &error)) << error;
}

TEST(ValidateSymmetryGroup, RejectsANonOrthogonalElement) {
  Isometry g = MirrorIsometry({0, 0, 0}, {1, 0, 0});
  g.T *= 1.01;
  std::string error;
  EXPECT_FALSE(ValidateSymmetryGroup(ListedGroup({g}), 1.0, &error));
  EXPECT_TRUE(HasText(error, "not an isometry")) << error;
}

TEST(ValidateSymmetryGroup, RejectsAnElementListedTwice) {
  const Isometry g = MirrorIsometry({0, 0, 0}, {1, 0, 0});
  std::string error;
  EXPECT_FALSE(ValidateSymmetryGroup(ListedGroup({g, g}), 1.0, &error));
  EXPECT_TRUE(HasText(error, "are the same")) << error;
}

TEST(ValidateSymmetryGroup, RejectsASetThatIsNotClosedUnderComposition) {
  // A quarter turn alone: its square, the half turn, is missing.
  std::string error;
  EXPECT_FALSE(ValidateSymmetryGroup(
      ListedGroup({RotationIsometry({0, 0, 0}, {0, 0, 1}, M_PI / 2)}), 1.0, &error));
  EXPECT_TRUE(HasText(error, "not closed")) << error;
  // Two mirrors without their product.
  error.clear();
  EXPECT_FALSE(ValidateSymmetryGroup(
      ListedGroup({MirrorIsometry({0, 0, 0}, {1, 0, 0}), MirrorIsometry({0, 0, 0}, {0, 1, 0})}),
      1.0, &error));
  EXPECT_TRUE(HasText(error, "not closed")) << error;
}

TEST(ValidateSymmetryGroup, RejectsTheIdentityAndAnEmptyList) {
  std::string error;
  EXPECT_FALSE(ValidateSymmetryGroup(ListedGroup({Isometry()}), 1.0, &error));
  EXPECT_TRUE(HasText(error, "is the identity")) << error;
  error.clear();
  EXPECT_FALSE(ValidateSymmetryGroup(ListedGroup({}), 1.0, &error));
  EXPECT_TRUE(HasText(error, "no non-identity element")) << error;
}

TEST(ValidateSymmetryGroup, ComparesTranslationsRelativeToTheLengthScale) {
  // Two mirrors about parallel planes 1e-3 apart generate a translation: not a finite group,
  // and not closed when the length scale is small enough to tell them apart.
  std::string error;
  const ListedGroup parallel(
      {MirrorIsometry({0, 0, 0}, {1, 0, 0}), MirrorIsometry({1e-3, 0, 0}, {1, 0, 0})});
  EXPECT_FALSE(ValidateSymmetryGroup(parallel, 1.0, &error));
  EXPECT_TRUE(HasText(error, "not closed")) << error;
}

TEST(GroupCentre, IsFixedByEveryElementOfEachGroup) {
  const Eigen::Vector3d p(0.3, -0.7, 1.1), reference(5, 4, -3);
  std::vector<std::unique_ptr<SymmetryGroup>> groups;
  groups.push_back(std::make_unique<Reflection>(p, Eigen::Vector3d(1, 2, -0.5)));
  groups.push_back(std::make_unique<CyclicRotation>(p, Eigen::Vector3d(0.2, -0.1, 1), 5));
  groups.push_back(
      std::make_unique<Dihedral>(p, Eigen::Vector3d(0, 0, 1), 3, Eigen::Vector3d(1, 0, 0)));
  groups.push_back(std::make_unique<TwoPerpendicularMirrors>());
  for (const auto& group : groups) {
    const Eigen::Vector3d c = GroupCentre(*group, reference);
    for (const Isometry& g : group->NonIdentityElements()) {
      EXPECT_LT((g.Apply(c) - c).norm(), 1e-12) << group->Name();
    }
  }
  // For a mirror the centre is the reference's foot on the plane.
  const Reflection mirror({1, 0, 0}, {1, 0, 0});
  EXPECT_LT((GroupCentre(mirror, reference) - Eigen::Vector3d(1, 4, -3)).norm(), 1e-12);
}

}  // namespace
}  // namespace symmat
