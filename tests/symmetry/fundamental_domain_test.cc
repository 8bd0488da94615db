#include "symmat/symmetry/fundamental_domain.h"

#include <memory>
#include <random>

#include <gtest/gtest.h>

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
    groups.push_back(std::make_unique<Dihedral>(p, Eigen::Vector3d(0, 0, 1), n, Eigen::Vector3d(1, 0, 0)));
  }
  groups.push_back(std::make_unique<testing::TwoPerpendicularMirrors>());
  return groups;
}

// sum over g in G of [g(x) in the domain] / multiplicity(g(x)): 1 when the domains tile space
// and shared points split their weight.
double OrbitCoverage(const FundamentalDomain& domain, const SymmetryGroup& group, const Eigen::Vector3d& x) {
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
    const FundamentalDomain dihedral_domain(dihedral, GroupCentre(dihedral, Eigen::Vector3d::Zero()), 4.0);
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
