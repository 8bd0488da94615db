#include "symmat/symmetry/fundamental_domain.h"

#include <memory>
#include <optional>
#include <random>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "symmat/symmetry/builtin_groups.h"
#include "tests/symmetry/symmetric_meshes.h"

namespace symmat {
namespace {

using testing::AllElements;

std::vector<std::unique_ptr<SymmetryGroup>> SomeGroups() {
  const Eigen::Vector3d p(0.1, -0.2, 0.3);
  std::vector<std::unique_ptr<SymmetryGroup>> groups;
  groups.push_back(std::make_unique<Reflection>(p, Eigen::Vector3d(1, 0.5, 0)));
  for (int n = 2; n <= 7; ++n) {
    groups.push_back(std::make_unique<CyclicRotation>(p, Eigen::Vector3d(0.3, 0, 1), n));
  }
  for (int n = 2; n <= 5; ++n) {
    groups.push_back(
        std::make_unique<Dihedral>(p, Eigen::Vector3d(0, 0, 1), n, Eigen::Vector3d(1, 0, 0)));
  }
  groups.push_back(std::make_unique<testing::TwoPerpendicularMirrors>());
  return groups;
}

// sum over g in G of [g(x) in the domain] / multiplicity(g(x)): 1 when the domains tile space
// and shared points split their weight.
double OrbitCoverage(const FundamentalDomain& domain, const SymmetryGroup& group,
                     const Eigen::Vector3d& x) {
  double coverage = 0;
  for (const Isometry& g : AllElements(group)) {
    const int m = domain.Multiplicity(g.Apply(x));
    if (m > 0) coverage += 1.0 / m;
  }
  return coverage;
}

TEST(FundamentalDomain, HoldsExactlyOneMemberOfEveryGenericOrbit) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-2, 2);
  for (const auto& group : SomeGroups()) {
    const Eigen::Vector3d centre = GroupCentre(*group, Eigen::Vector3d::Zero());
    const FundamentalDomain domain(*group, centre, 4.0);
    EXPECT_EQ(domain.Multiplicity(domain.seed()), 1) << group->Name();
    for (int trial = 0; trial < 200; ++trial) {
      const Eigen::Vector3d x(u(rng), u(rng), u(rng));
      int members = 0;
      for (const Isometry& g : AllElements(*group)) {
        const int m = domain.Multiplicity(g.Apply(x));
        if (m > 0) {
          ++members;
          EXPECT_EQ(m, 1) << group->Name();
        }
      }
      EXPECT_EQ(members, 1) << group->Name() << " x = " << x.transpose();
    }
  }
}

// The built-in groups put Omega_1 where METHOD.md section 3 says (builtin_groups.h).
TEST(FundamentalDomain, LiesWhereMethodSaysForTheBuiltInGroups) {
  const Eigen::Vector3d p(0.1, -0.2, 0.3);
  // A mirror: the side its normal points to.
  const Eigen::Vector3d normal = Eigen::Vector3d(-1, 0.5, 0).normalized();
  const Reflection mirror(p, normal);
  const FundamentalDomain half(mirror, GroupCentre(mirror, Eigen::Vector3d::Zero()), 4.0);
  EXPECT_TRUE(half.Contains(p + 0.1 * normal + Eigen::Vector3d(0, 0, 1)));
  EXPECT_FALSE(half.Contains(p - 0.1 * normal + Eigen::Vector3d(0, 0, 1)));

  // Point at angle theta (degrees) about `axis` through p from `reference`, at radius 1.
  auto at = [&p](const Eigen::Vector3d& axis, const Eigen::Vector3d& reference, double theta) {
    return Eigen::Vector3d(p + 0.2 * axis +
                           Eigen::AngleAxisd(theta * M_PI / 180, axis) * reference);
  };
  // C_4 about z: theta = atan2(y, x) in [0, 90] degrees.
  const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
  EXPECT_TRUE(AngleReference(z).isApprox(Eigen::Vector3d::UnitX()));
  const CyclicRotation c4(p, z, 4);
  const FundamentalDomain quarter(c4, GroupCentre(c4, Eigen::Vector3d::Zero()), 4.0);
  for (double theta : {2.0, 45.0, 88.0})
    EXPECT_TRUE(quarter.Contains(at(z, Eigen::Vector3d::UnitX(), theta)));
  for (double theta : {-2.0, 92.0, 200.0})
    EXPECT_FALSE(quarter.Contains(at(z, Eigen::Vector3d::UnitX(), theta)));
  // C_5 about a tilted axis: [0, 72] degrees from the projection of e_x.
  const Eigen::Vector3d tilted = Eigen::Vector3d(0.3, 0, 1).normalized();
  const Eigen::Vector3d reference = AngleReference(tilted);
  EXPECT_NEAR(reference.dot(tilted), 0, 1e-15);
  EXPECT_GT(reference.x(), 0.9);
  const CyclicRotation c5(p, tilted, 5);
  const FundamentalDomain fifth(c5, GroupCentre(c5, Eigen::Vector3d::Zero()), 4.0);
  for (double theta : {2.0, 70.0}) EXPECT_TRUE(fifth.Contains(at(tilted, reference, theta)));
  for (double theta : {-2.0, 74.0}) EXPECT_FALSE(fifth.Contains(at(tilted, reference, theta)));
  // C_40: a sector of 9 degrees, still where METHOD.md puts it.
  const CyclicRotation c40(p, z, 40);
  const FundamentalDomain thin(c40, GroupCentre(c40, Eigen::Vector3d::Zero()), 4.0);
  for (double theta : {0.5, 4.5, 8.5})
    EXPECT_TRUE(thin.Contains(at(z, Eigen::Vector3d::UnitX(), theta)));
  for (double theta : {-0.5, 9.5})
    EXPECT_FALSE(thin.Contains(at(z, Eigen::Vector3d::UnitX(), theta)));
  // D_3 about z with the mirror of normal e_x: [0, 60] degrees from a x m = e_y.
  const Dihedral d3(p, z, 3, Eigen::Vector3d::UnitX());
  const FundamentalDomain sixth(d3, GroupCentre(d3, Eigen::Vector3d::Zero()), 4.0);
  for (double theta : {2.0, 58.0})
    EXPECT_TRUE(sixth.Contains(at(z, Eigen::Vector3d::UnitY(), theta)));
  for (double theta : {-2.0, 62.0})
    EXPECT_FALSE(sixth.Contains(at(z, Eigen::Vector3d::UnitY(), theta)));
}

// A user group can say where its domain lies; without DomainDirection it gets a generic one.
TEST(FundamentalDomain, FollowsTheDirectionAUserGroupGives) {
  struct TowardsMinusXMinusY : testing::TwoPerpendicularMirrors {
    std::optional<Eigen::Vector3d> DomainDirection() const override {
      return Eigen::Vector3d(-1, -1, 0);
    }
  };
  const TowardsMinusXMinusY group;
  const FundamentalDomain quarter(group, Eigen::Vector3d::Zero(), 4.0);
  EXPECT_TRUE(quarter.Contains(Eigen::Vector3d(-0.5, -0.2, 0.3)));
  EXPECT_FALSE(quarter.Contains(Eigen::Vector3d(0.5, -0.2, 0.3)));
  EXPECT_FALSE(quarter.Contains(Eigen::Vector3d(-0.5, 0.2, 0.3)));
}

TEST(FundamentalDomain, GivesPointsOnAMirrorPlaneMultiplicityTwo) {
  const Eigen::Vector3d p(0.1, -0.2, 0.3), normal = Eigen::Vector3d(1, 0.5, 0).normalized();
  const Reflection mirror(p, normal);
  const FundamentalDomain domain(mirror, GroupCentre(mirror, Eigen::Vector3d::Zero()), 4.0);
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> u(-2, 2);
  for (int trial = 0; trial < 100; ++trial) {
    Eigen::Vector3d x(u(rng), u(rng), u(rng));
    x -= normal * normal.dot(x - p);  // onto the plane
    EXPECT_EQ(domain.Multiplicity(x), 2) << x.transpose();
    EXPECT_DOUBLE_EQ(OrbitCoverage(domain, mirror, x), 1.0);
    // Just off the plane, one side is in and the other out.
    EXPECT_NE(domain.Contains(x + 1e-3 * normal), domain.Contains(x - 1e-3 * normal));
  }
}

TEST(FundamentalDomain, GivesPointsOnARotationAxisMultiplicityN) {
  const Eigen::Vector3d p(0.1, -0.2, 0.3), axis = Eigen::Vector3d(0.3, 0, 1).normalized();
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> u(-2, 2);
  for (int n = 2; n <= 7; ++n) {
    const CyclicRotation group(p, axis, n);
    const Dihedral dihedral(p, axis, n, axis.cross(Eigen::Vector3d::UnitY()));
    const FundamentalDomain domain(group, GroupCentre(group, Eigen::Vector3d::Zero()), 4.0);
    const FundamentalDomain dihedral_domain(dihedral,
                                            GroupCentre(dihedral, Eigen::Vector3d::Zero()), 4.0);
    for (int trial = 0; trial < 20; ++trial) {
      const Eigen::Vector3d x = p + u(rng) * axis;
      EXPECT_EQ(domain.Multiplicity(x), n) << "C" << n;
      EXPECT_EQ(dihedral_domain.Multiplicity(x), 2 * n) << "D" << n;
      EXPECT_NEAR(OrbitCoverage(domain, group, x), 1.0, 1e-12);
      EXPECT_NEAR(OrbitCoverage(dihedral_domain, dihedral, x), 1.0, 1e-12);
    }
  }
}

TEST(FundamentalDomain, SplitsTheWeightOfPointsOnADihedralMirrorOverTheirOrbit) {
  for (int n = 2; n <= 5; ++n) {
    const Dihedral group({0, 0, 0}, {0, 0, 1}, n, {1, 0, 0});
    const FundamentalDomain domain(group, Eigen::Vector3d::Zero(), 4.0);
    std::mt19937 rng(14 + n);
    std::uniform_real_distribution<double> u(0.1, 1.5);
    for (int trial = 0; trial < 20; ++trial) {
      const Eigen::Vector3d x(0, u(rng), u(rng) - 0.8);  // on the mirror x = 0, off the axis
      EXPECT_NEAR(OrbitCoverage(domain, group, x), 1.0, 1e-12) << "D" << n;
    }
  }
}

TEST(FundamentalDomain, IsAWedgeOfAngleTwoPiOverNForACyclicGroup) {
  for (int n = 2; n <= 7; ++n) {
    const CyclicRotation group({0, 0, 0}, {0, 0, 1}, n);
    const FundamentalDomain domain(group, Eigen::Vector3d::Zero(), 4.0);
    int inside = 0;
    const int samples = 7 * 360;
    for (int k = 0; k < samples; ++k) {
      const double angle = 2 * M_PI * (k + 0.5) / samples;
      inside += domain.Contains({std::cos(angle), std::sin(angle), 0.37});
    }
    EXPECT_NEAR(static_cast<double>(inside) / samples, 1.0 / n, 2.0 / samples) << "C" << n;
  }
}

}  // namespace
}  // namespace symmat
