#include "symmat/fem/fixed_regions.h"

#include <gtest/gtest.h>

#include "tests/support/test_meshes.h"

namespace symmat {
namespace {

::testing::AssertionResult HasText(const std::string& message, const std::string& text) {
  if (message.find(text) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "'" << message << "' does not contain '" << text << "'";
}

FixedRegion ParseOne(const std::string& spec) {
  std::vector<FixedRegion> regions;
  std::string error;
  EXPECT_TRUE(ParseFixedRegions(spec, &regions, &error)) << error;
  EXPECT_EQ(regions.size(), 1u);
  return regions.empty() ? FixedRegion() : regions[0];
}

std::string ParseError(const std::string& spec) {
  std::vector<FixedRegion> regions;
  std::string error;
  EXPECT_FALSE(ParseFixedRegions(spec, &regions, &error)) << spec;
  EXPECT_TRUE(regions.empty());
  return error;
}

TEST(FixedRegions, ABoxContainsItsClosedInterior) {
  const FixedRegion box = ParseOne("box:0,0,0,1,2,3");
  EXPECT_EQ(box.kind, FixedRegion::Kind::kBox);
  EXPECT_EQ(box.spec, "box:0,0,0,1,2,3");
  EXPECT_TRUE(box.Contains({0.5, 1, 1}));
  EXPECT_TRUE(box.Contains({0, 0, 0}));
  EXPECT_TRUE(box.Contains({1, 2, 3}));
  EXPECT_FALSE(box.Contains({1.01, 1, 1}));
  EXPECT_FALSE(box.Contains({0.5, -0.01, 1}));
}

TEST(FixedRegions, ACylinderContainsThePointsNearItsInfiniteAxis) {
  const FixedRegion cylinder = ParseOne("cylinder:1,1,0:0,0,2:0.5");
  EXPECT_EQ(cylinder.kind, FixedRegion::Kind::kCylinder);
  EXPECT_EQ(cylinder.b, Eigen::Vector3d(0, 0, 1));  // normalized
  EXPECT_TRUE(cylinder.Contains({1, 1, 100}));
  EXPECT_TRUE(cylinder.Contains({1.5, 1, -3}));
  EXPECT_FALSE(cylinder.Contains({1.6, 1, 0}));
}

TEST(FixedRegions, ASphereContainsThePointsNearItsCentre) {
  const FixedRegion sphere = ParseOne(" sphere: 1, 2, 3 : 2 ");
  EXPECT_EQ(sphere.kind, FixedRegion::Kind::kSphere);
  EXPECT_EQ(sphere.r, 2.0);
  EXPECT_TRUE(sphere.Contains({3, 2, 3}));
  EXPECT_FALSE(sphere.Contains({3, 2.1, 3}));
}

TEST(FixedRegions, ASlabContainsThePointsNearItsPlane) {
  const FixedRegion slab = ParseOne("slab:0,0,0:3,0,0:0.15");
  EXPECT_EQ(slab.kind, FixedRegion::Kind::kSlab);
  EXPECT_TRUE(slab.Contains({0.15, 7, -7}));
  EXPECT_TRUE(slab.Contains({-0.15, 0, 0}));
  EXPECT_FALSE(slab.Contains({0.16, 0, 0}));
  const FixedRegion plane = ParseOne("slab:0.3,0,0:1,0,0:0");
  EXPECT_TRUE(plane.Contains({0.1 + 0.2, 5, 5}));  // 0.30000000000000004 is on the plane
}

TEST(FixedRegions, ContainmentIsInvariantUnderScalingOfLengths) {
  const FixedRegion small = ParseOne("slab:0.3,0,0:1,0,0:0.1");
  const FixedRegion large = ParseOne("slab:300,0,0:1,0,0:100");
  for (double x : {0.2, 0.4, 0.1 + 0.1, 0.19999, 0.40001}) {
    EXPECT_EQ(small.Contains({x, 1, 1}), large.Contains({1000 * x, 1000, 1000})) << x;
  }
}

TEST(FixedRegions, SeveralRegionsAreSeparatedBySemicolons) {
  std::vector<FixedRegion> regions;
  std::string error;
  ASSERT_TRUE(
      ParseFixedRegions("box:0,0,0,1,1,1;sphere:0,0,0:1; slab:0,0,0:0,1,0:0.5", &regions, &error))
      << error;
  ASSERT_EQ(regions.size(), 3u);
  EXPECT_EQ(regions[1].kind, FixedRegion::Kind::kSphere);
  EXPECT_EQ(regions[2].spec, "slab:0,0,0:0,1,0:0.5");
}

TEST(FixedRegions, ToStringRoundTripsThroughTheParser) {
  const std::string spec =
      "box:-1,0,0.1,1,2,3;cylinder:0,0,0:1,0,0:0.3;sphere:1,2,3:4;"
      "slab:0,0,0:0,0,1:0.15";
  std::vector<FixedRegion> regions, again;
  std::string error;
  ASSERT_TRUE(ParseFixedRegions(spec, &regions, &error)) << error;
  EXPECT_EQ(FixedRegionsToString(regions), spec);
  ASSERT_TRUE(ParseFixedRegions(FixedRegionsToString(regions), &again, &error)) << error;
  EXPECT_EQ(FixedRegionsToString(again), spec);
}

TEST(FixedRegions, ParseErrorsNameTheRegionAndTheExpectedForm) {
  EXPECT_TRUE(HasText(ParseError(""), "empty"));
  EXPECT_TRUE(HasText(ParseError("  "), "empty"));
  EXPECT_TRUE(HasText(ParseError("box:0,0,0,1,1,1;"), "empty region"));
  EXPECT_TRUE(HasText(ParseError("box:0,0,0,1,1,1;;sphere:0,0,0:1"), "empty region"));

  std::string error = ParseError("cube:0,0,0,1,1,1");
  EXPECT_TRUE(HasText(error, "'cube:0,0,0,1,1,1'"));
  EXPECT_TRUE(HasText(error, "unknown kind 'cube'"));
  EXPECT_TRUE(HasText(error, "box, cylinder, sphere, slab"));

  error = ParseError("box:0,0,0,1,1");
  EXPECT_TRUE(HasText(error, "'box:0,0,0,1,1'"));
  EXPECT_TRUE(HasText(error, "5 number(s), not 6"));
  EXPECT_TRUE(HasText(error, "box:xmin,ymin,zmin,xmax,ymax,zmax"));

  error = ParseError("box");
  EXPECT_TRUE(HasText(error, "0 ':'-separated group(s)"));

  error = ParseError("cylinder:0,0,0:1,0,0");
  EXPECT_TRUE(HasText(error, "2 ':'-separated group(s)"));
  EXPECT_TRUE(HasText(error, "cylinder:px,py,pz:ax,ay,az:r"));

  error = ParseError("sphere:0,0:1");
  EXPECT_TRUE(HasText(error, "group 1 has 2 number(s), not 3"));
  EXPECT_TRUE(HasText(error, "sphere:cx,cy,cz:r"));

  error = ParseError("slab:0,0,0:1,0,0:0.1,0.2");
  EXPECT_TRUE(HasText(error, "group 3 has 2 number(s), not 1"));
  EXPECT_TRUE(HasText(error, "slab:px,py,pz:nx,ny,nz:d"));

  error = ParseError("box:0,0,zero,1,1,1");
  EXPECT_TRUE(HasText(error, "'zero' is not a finite number"));
  EXPECT_TRUE(HasText(ParseError("box:0,0,,1,1,1"), "'' is not a finite number"));
  EXPECT_TRUE(HasText(ParseError("box:0,0,1e400,1,1,1"), "not a finite number"));
  EXPECT_TRUE(HasText(ParseError("box:0,0,nan,1,1,1"), "not a finite number"));
  EXPECT_TRUE(HasText(ParseError("box:0,0,1x,1,1,1"), "'1x' is not a finite number"));

  error = ParseError("cylinder:0,0,0:0,0,0:1");
  EXPECT_TRUE(HasText(error, "the axis is zero"));
  error = ParseError("slab:0,0,0:0,0,0:1");
  EXPECT_TRUE(HasText(error, "the normal is zero"));
  EXPECT_TRUE(HasText(ParseError("cylinder:0,0,0:1,0,0:-1"), "radius r is negative"));
  EXPECT_TRUE(HasText(ParseError("sphere:0,0,0:-1"), "radius r is negative"));
  EXPECT_TRUE(HasText(ParseError("slab:0,0,0:1,0,0:-0.1"), "distance d is negative"));

  error = ParseError("sphere:0,0,0:1;box:0,2,0,1,1,1");
  EXPECT_TRUE(HasText(error, "'box:0,2,0,1,1,1'"));
  EXPECT_TRUE(HasText(error, "ymin > ymax"));
}

TEST(FixedRegions, SelectFixedNodesMarksTheUnionOfTheRegions) {
  const TetMesh mesh = testing::MakeBoxMesh({0, 0, 0}, {4, 1, 1}, 4, 1, 1);
  std::vector<FixedRegion> regions;
  std::string error;
  ASSERT_TRUE(ParseFixedRegions("box:-1,-1,-1,0,2,2;slab:4,0,0:1,0,0:0", &regions, &error));
  std::vector<bool> fixed;
  ASSERT_TRUE(SelectFixedNodes(mesh, regions, &fixed, &error)) << error;
  ASSERT_EQ(static_cast<int>(fixed.size()), mesh.num_nodes());
  for (int n = 0; n < mesh.num_nodes(); ++n) {
    EXPECT_EQ(fixed[n], mesh.V(n, 0) == 0.0 || mesh.V(n, 0) == 4.0) << "node " << n;
  }
}

TEST(FixedRegions, SelectFixedNodesRejectsARegionWithoutNodesAndAnEmptySet) {
  const TetMesh mesh = testing::MakeBoxMesh({0, 0, 0}, {4, 1, 1}, 4, 1, 1);
  std::vector<FixedRegion> regions;
  std::vector<bool> fixed;
  std::string error;
  ASSERT_TRUE(ParseFixedRegions("box:-1,-1,-1,0,2,2;sphere:10,10,10:1", &regions, &error));
  EXPECT_FALSE(SelectFixedNodes(mesh, regions, &fixed, &error));
  EXPECT_TRUE(HasText(error, "'sphere:10,10,10:1' contains no mesh node"));
  EXPECT_FALSE(SelectFixedNodes(mesh, {}, &fixed, &error));
  EXPECT_TRUE(HasText(error, "K would be singular"));
}

}  // namespace
}  // namespace symmat
