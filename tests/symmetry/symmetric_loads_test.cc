#include "symmat/symmetry/symmetric_loads.h"

#include <cmath>
#include <memory>

#include <gtest/gtest.h>

#include "symmat/fem/nodal_weights.h"
#include "symmat/mesh/boundary_surface.h"
#include "symmat/symmetry/builtin_groups.h"
#include "tests/symmetry/symmetric_meshes.h"

namespace symmat {
namespace {

::testing::AssertionResult HasText(const std::string& message, const std::string& text) {
  if (message.find(text) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "'" << message << "' does not contain '" << text << "'";
}

std::string LoadError(const std::string& name, const TetMesh& mesh, const SymmetryGroup& group) {
  SymmetricLoad load;
  std::string error;
  EXPECT_FALSE(MakeSymmetricLoad(name, mesh, group, &load, &error)) << name;
  return error;
}

TEST(MakeSymmetricLoad, RejectsAnUnknownName) {
  const TetMesh mesh = testing::MirroredHalfBox();
  const Reflection mirror({0, 0, 0}, {1, 0, 0});
  EXPECT_TRUE(HasText(LoadError("wind", mesh, mirror), "unknown load 'wind'"));
  EXPECT_TRUE(
      HasText(LoadError("wind", mesh, mirror), "random:SEED, surface:SEED, field:SEED, bump:SEED"));
  EXPECT_TRUE(HasText(LoadError("", mesh, mirror), "unknown load"));
  EXPECT_TRUE(HasText(LoadError("Gravity", mesh, mirror), "unknown load"));
}

TEST(MakeSymmetricLoad, RejectsASeededLoadWithoutAValidSeed) {
  const TetMesh mesh = testing::MirroredHalfBox();
  const Reflection mirror({0, 0, 0}, {1, 0, 0});
  for (const std::string& family : SeededLoadFamilies()) {
    for (const std::string seed : {"", "x", "-1", "1.5", "1234567890"}) {
      const std::string name = family + ":" + seed;
      EXPECT_TRUE(HasText(LoadError(name, mesh, mirror), "expected " + family + ":SEED")) << name;
    }
    SymmetricLoad load;
    std::string error;
    EXPECT_TRUE(MakeSymmetricLoad(family + ":7", mesh, mirror, &load, &error)) << error;
    EXPECT_TRUE(IsSeededLoadFamily(family));
  }
  for (const std::string other : {"band", "outward", "gravity", "", "random:"})
    EXPECT_FALSE(IsSeededLoadFamily(other)) << other;
}

TEST(MakeSymmetricLoad, RejectsSpinForAReflection) {
  const TetMesh mesh = testing::MirroredHalfBox();
  const std::string error = LoadError("spin", mesh, Reflection({0, 0, 0}, {1, 0, 0}));
  EXPECT_TRUE(HasText(error, "spin")) << error;
  // Two mirrors have an axis, but spin is antisymmetric under either mirror.
  const std::string error2 =
      LoadError("spin", testing::TwiceMirroredQuarterBox(), testing::TwoPerpendicularMirrors());
  EXPECT_TRUE(HasText(error2, "not symmetric")) << error2;
}

TEST(MakeSymmetricLoad, RejectsGravityAlongAMirrorNormal) {
  const TetMesh mesh = testing::MakeBoxMesh({-0.5, -0.5, -1}, {0.5, 0.5, 1}, 2, 2, 4);
  const std::string error = LoadError("gravity", mesh, Reflection({0, 0, 0}, {0, 0, 1}));
  EXPECT_TRUE(HasText(error, "'gravity' is not symmetric")) << error;
  // Nor about a rotation axis that is not vertical.
  EXPECT_TRUE(HasText(LoadError("gravity", mesh, CyclicRotation({0, 0, 0}, {1, 0, 0}, 3)),
                      "not symmetric"));
}

TEST(SymmetricLoadNames, ListsTheLoadsEachGroupAllows) {
  const TetMesh box = testing::MirroredHalfBox();
  EXPECT_EQ(SymmetricLoadNames(box, Reflection({0, 0, 0}, {1, 0, 0})),
            (std::vector<std::string>{"gravity", "down_ends", "outward"}));
  EXPECT_EQ(
      SymmetricLoadNames(testing::RotatedAnnularWedge(5), CyclicRotation({0, 0, 0}, {0, 0, 1}, 5)),
      (std::vector<std::string>{"gravity", "down_ends", "outward", "spin"}));
}

TEST(LoadSymmetryDefect, IsRoundingOnlyForEveryAcceptedLoad) {
  struct Case {
    TetMesh mesh;
    std::unique_ptr<SymmetryGroup> group;
  };
  std::vector<Case> cases;
  cases.push_back(
      {testing::MirroredHalfBox(),
       std::make_unique<Reflection>(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX())});
  cases.push_back(
      {testing::RotatedQuadrantBox(),
       std::make_unique<CyclicRotation>(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), 4)});
  cases.push_back(
      {testing::RotatedAnnularWedge(5),
       std::make_unique<CyclicRotation>(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), 5)});
  // An axis along x, whose fixed set is normal to both -z and -y (the axial direction is -x).
  {
    TetMesh turned = testing::RotatedQuadrantBox();
    for (Eigen::Index n = 0; n < turned.V.rows(); ++n) {
      const Eigen::RowVector3d x = turned.V.row(n);
      turned.V.row(n) << x[2], x[0], x[1];  // z -> x, x -> y, y -> z: a proper rotation
    }
    cases.push_back({turned, std::make_unique<CyclicRotation>(Eigen::Vector3d::Zero(),
                                                              Eigen::Vector3d::UnitX(), 4)});
  }
  cases.push_back(
      {testing::TwiceMirroredQuarterBox(), std::make_unique<testing::TwoPerpendicularMirrors>()});
  cases.push_back({testing::TwiceMirroredQuarterBox(),
                   std::make_unique<Dihedral>(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), 2,
                                              Eigen::Vector3d::UnitX())});
  cases.push_back(
      {testing::ReadSceneMesh("cuboid_1k.msh"),
       std::make_unique<Reflection>(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX())});
  cases.push_back(
      {testing::ReadSceneMesh("fan5_3k.msh"),
       std::make_unique<CyclicRotation>(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), 5)});
  // Off-origin geometry: a mirror plane x = 3 with an oblique normal on a shifted mesh.
  {
    TetMesh shifted = testing::MirroredHalfBox();
    shifted.V.rowwise() += Eigen::RowVector3d(3, 1, -2);
    cases.push_back({shifted, std::make_unique<Reflection>(Eigen::Vector3d(3, 1, -2),
                                                           Eigen::Vector3d::UnitX())});
  }
  for (const Case& c : cases) {
    std::vector<std::string> names = SymmetricLoadNames(c.mesh, *c.group);
    EXPECT_GE(names.size(), 2u) << c.group->Name();
    for (const char* random :
         {"random:0", "random:1", "random:42", "random:999999999", "field:3", "bump:4", "tip:5"}) {
      names.push_back(random);
    }
    const std::vector<std::string> bands = BandLoadNames(c.mesh, *c.group);
    EXPECT_GE(bands.size(), 6u) << c.group->Name();  // radial and axial always
    names.insert(names.end(), bands.begin(), bands.end());
    for (const std::string& name : names) {
      SymmetricLoad load;
      std::string error;
      ASSERT_TRUE(MakeSymmetricLoad(name, c.mesh, *c.group, &load, &error)) << error;
      EXPECT_EQ(load.name, name);
      EXPECT_LT(LoadSymmetryDefect(c.mesh, *c.group, load.density), 1e-12)
          << c.group->Name() << " " << name;
      // Not trivially zero.
      const Eigen::VectorXd f = DiscretizeLoad(c.mesh, load.density, NodalVolumes(c.mesh));
      EXPECT_TRUE(f.allFinite()) << c.group->Name() << " " << name;
      EXPECT_GT(f.norm(), 0) << name;
    }
  }
}

TEST(LoadSymmetryDefect, DetectsAnAsymmetricDensity) {
  const TetMesh mesh = testing::MirroredHalfBox();
  const Reflection mirror({0, 0, 0}, {1, 0, 0});
  // A uniform push along the mirror normal is antisymmetric: defect 2.
  EXPECT_NEAR(LoadSymmetryDefect(mesh, mirror,
                                 [](const Eigen::Vector3d&) { return Eigen::Vector3d(1, 0, 0); }),
              2.0, 1e-12);
  EXPECT_GT(
      LoadSymmetryDefect(mesh, mirror,
                         [](const Eigen::Vector3d& x) { return Eigen::Vector3d(0, 0, x.x()); }),
      0.5);
}

TEST(MakeSymmetricLoad, GivesTheSameRandomLoadForTheSameSeedAndADifferentOneForAnother) {
  const TetMesh mesh = testing::ReadSceneMesh("cuboid_1k.msh");
  const Reflection mirror({0, 0, 0}, {1, 0, 0});
  const Eigen::VectorXd volumes = NodalVolumes(mesh);
  auto forces = [&](const std::string& name) {
    SymmetricLoad load;
    std::string error;
    EXPECT_TRUE(MakeSymmetricLoad(name, mesh, mirror, &load, &error)) << error;
    return DiscretizeLoad(mesh, load.density, volumes);
  };
  const Eigen::VectorXd a = forces("random:7"), b = forces("random:7"), c = forces("random:8");
  EXPECT_EQ(a, b);
  EXPECT_GT((a - c).norm(), 0.1 * a.norm());
  EXPECT_GT((forces("random:0") - a).norm(), 0.1 * a.norm());
}

TEST(MakeSymmetricLoad, GivesARandomFieldThatVariesOnItsCorrelationLength) {
  const TetMesh mesh = testing::ReadSceneMesh("cuboid_1k.msh");
  const Reflection mirror({0, 0, 0}, {1, 0, 0});
  SymmetricLoad a, b, c;
  std::string error;
  ASSERT_TRUE(MakeSymmetricLoad("field:7", mesh, mirror, &a, &error)) << error;
  ASSERT_TRUE(MakeSymmetricLoad("field:7", mesh, mirror, &b, &error)) << error;
  ASSERT_TRUE(MakeSymmetricLoad("field:8", mesh, mirror, &c, &error)) << error;
  const Eigen::VectorXd volumes = NodalVolumes(mesh);
  const Eigen::VectorXd fa = DiscretizeLoad(mesh, a.density, volumes);
  EXPECT_EQ(fa, DiscretizeLoad(mesh, b.density, volumes));
  EXPECT_GT((fa - DiscretizeLoad(mesh, c.density, volumes)).norm(), 0.1 * fa.norm());
  // Over the seeds, the density at a point has unit variance per component (a_j ~ N(0, I),
  // sqrt(2 / J) cos: mean square 1; the mirror average at x = 0 keeps its y and z components),
  // and the mean squared difference between two points at distance d is that of the
  // squared-exponential covariance, 2 (1 - exp(-d^2 / (2 l^2))), l = 0.5 half diagonals:
  // 0.0100 at d = 0.05, 0.787 at d = 0.5.
  const Eigen::Vector3d x(0.0, 0.1, 0.05);
  const double half_diagonal =
      0.5 * (mesh.V.colwise().maxCoeff() - mesh.V.colwise().minCoeff()).norm();
  const Eigen::Vector3d near = x + Eigen::Vector3d(0, 0.05, 0) * half_diagonal;
  const Eigen::Vector3d far = x + Eigen::Vector3d(0, 0, 0.5) * half_diagonal;
  double mean_square = 0, near_difference = 0, far_difference = 0;
  const int kSeeds = 400;
  for (int seed = 0; seed < kSeeds; ++seed) {
    SymmetricLoad load;
    ASSERT_TRUE(MakeSymmetricLoad("field:" + std::to_string(seed), mesh, mirror, &load, &error));
    const double at_x = load.density(x).y();
    mean_square += at_x * at_x / kSeeds;
    near_difference += std::pow(load.density(near).y() - at_x, 2) / kSeeds;
    far_difference += std::pow(load.density(far).y() - at_x, 2) / kSeeds;
  }
  EXPECT_NEAR(mean_square, 1.0, 0.25);
  EXPECT_NEAR(near_difference, 0.0100, 0.005);
  EXPECT_NEAR(far_difference, 0.787, 0.2);
  EXPECT_FALSE(MakeSymmetricLoad("field:x", mesh, mirror, &a, &error));
  EXPECT_TRUE(HasText(error, "expected field:SEED")) << error;
}

TEST(DiscretizeLoad, MultipliesTheDensityByTheNodalVolume) {
  const TetMesh mesh = testing::MirroredHalfBox();
  const Eigen::VectorXd volumes = NodalVolumes(mesh);
  const Eigen::VectorXd f = DiscretizeLoad(
      mesh, [](const Eigen::Vector3d& x) { return Eigen::Vector3d(x.x(), 2, 0); }, volumes);
  ASSERT_EQ(f.size(), 3 * mesh.num_nodes());
  for (int n = 0; n < mesh.num_nodes(); ++n) {
    EXPECT_DOUBLE_EQ(f[3 * n], mesh.V(n, 0) * volumes[n]);
    EXPECT_DOUBLE_EQ(f[3 * n + 1], 2 * volumes[n]);
    EXPECT_EQ(f[3 * n + 2], 0.0);
  }
  // A uniform density gives the total volume as the total force.
  const Eigen::VectorXd g = DiscretizeLoad(
      mesh, [](const Eigen::Vector3d&) { return Eigen::Vector3d(0, 0, -1); }, volumes);
  EXPECT_NEAR(g.sum(), -TetVolumes(mesh).sum(), 1e-12);
}

TEST(DiscretizeNamedLoads, GivesOneDiscretizedColumnPerNameAndNamesTheFirstBadOne) {
  const TetMesh mesh = testing::MirroredHalfBox();
  const Reflection mirror({0, 0, 0}, {1, 0, 0});
  const Eigen::VectorXd volumes = NodalVolumes(mesh);
  const Eigen::VectorXd areas = BoundaryNodeAreas(mesh, ExtractBoundarySurface(mesh).F);
  Eigen::MatrixXd loads;
  std::string error;
  ASSERT_TRUE(DiscretizeNamedLoads({"gravity", "random:3", "surface:3"}, mesh, mirror, volumes,
                                   areas, LoadIntegration::kNodal, &loads, &error))
      << error;
  ASSERT_EQ(loads.rows(), 3 * mesh.num_nodes());
  ASSERT_EQ(loads.cols(), 3);
  SymmetricLoad random3;
  ASSERT_TRUE(MakeSymmetricLoad("random:3", mesh, mirror, &random3, &error));
  EXPECT_EQ(loads.col(1), DiscretizeLoad(mesh, random3.density, volumes));
  EXPECT_EQ(loads.col(2), DiscretizeLoad(mesh, random3.density, areas));
  // Consistent: the body forces integrated, the traction as before.
  Eigen::MatrixXd consistent;
  ASSERT_TRUE(DiscretizeNamedLoads({"gravity", "random:3", "surface:3"}, mesh, mirror, volumes,
                                   areas, LoadIntegration::kConsistent, &consistent, &error))
      << error;
  EXPECT_EQ(consistent.col(1), IntegrateBodyForce(mesh, random3.density));
  EXPECT_EQ(consistent.col(2), loads.col(2));
  EXPECT_FALSE(DiscretizeNamedLoads({"gravity", "spin", "wind"}, mesh, mirror, volumes, areas,
                                    LoadIntegration::kNodal, &loads, &error));
  EXPECT_TRUE(HasText(error, "spin")) << error;
}

// The loads are discretized one per thread: each column must be what that name gives alone.
TEST(DiscretizeNamedLoads, GivesEachColumnAsThatLoadAloneWhateverThreadMadeIt) {
  const TetMesh mesh = testing::MirroredHalfBox();
  const Reflection mirror({0, 0, 0}, {1, 0, 0});
  const Eigen::VectorXd volumes = NodalVolumes(mesh);
  const Eigen::VectorXd areas = BoundaryNodeAreas(mesh, ExtractBoundarySurface(mesh).F);
  const std::vector<std::string> names = {"field:1",   "random:2", "surface:3", "bump:4",
                                          "tip:5",     "band:6",   "outward",   "field:7",
                                          "down_ends", "random:8", "field:9",   "gravity"};
  for (LoadIntegration integration : {LoadIntegration::kNodal, LoadIntegration::kConsistent}) {
    Eigen::MatrixXd together;
    std::string error;
    ASSERT_TRUE(
        DiscretizeNamedLoads(names, mesh, mirror, volumes, areas, integration, &together, &error))
        << error;
    ASSERT_EQ(together.cols(), static_cast<Eigen::Index>(names.size()));
    for (size_t j = 0; j < names.size(); ++j) {
      Eigen::MatrixXd alone;
      ASSERT_TRUE(DiscretizeNamedLoads({names[j]}, mesh, mirror, volumes, areas, integration,
                                       &alone, &error))
          << error;
      EXPECT_EQ(together.col(static_cast<Eigen::Index>(j)), alone.col(0)) << names[j];
      EXPECT_GT(alone.norm(), 0) << names[j];
    }
  }
}

TEST(IntegrateBodyForce, IsExactForALinearDensity) {
  // Box [-1, 1] x [-0.5, 0.5]^2 and b(x) = (1 + 2x - y, 3z, 0.5): the nodal forces sum to the
  // integral of b, and sum x_n f_n to the integral of x b (sum_n x_n N_n = x for linear tets).
  const TetMesh mesh = testing::MakeBoxMesh({-1, -0.5, -0.5}, {1, 0.5, 0.5}, 5, 3, 2);
  const LoadDensity b = [](const Eigen::Vector3d& x) {
    return Eigen::Vector3d(1 + 2 * x.x() - x.y(), 3 * x.z(), 0.5);
  };
  const Eigen::VectorXd f = IntegrateBodyForce(mesh, b);
  Eigen::Vector3d total = Eigen::Vector3d::Zero();
  double x_moment = 0;  // integral of x b_x
  for (int n = 0; n < mesh.num_nodes(); ++n) {
    total += f.segment<3>(3 * n);
    x_moment += mesh.V(n, 0) * f[3 * n];
  }
  EXPECT_NEAR(total.x(), 2.0, 1e-12);  // volume 2, the odd terms vanish
  EXPECT_NEAR(total.y(), 0.0, 1e-12);
  EXPECT_NEAR(total.z(), 1.0, 1e-12);
  EXPECT_NEAR(x_moment, 4.0 / 3.0, 1e-12);  // 2 times the integral of x^2 over [-1, 1]
}

TEST(IntegrateBodyForce, GivesAnEndLoadOnAGradedMeshASymmetricResultant) {
  // plate_d2_5k's down_ends rises over the outer quarter of the radius, a few of its graded
  // elements: lumped, the half x > 0 gets 2% less force than the half x < 0.
  const TetMesh mesh = testing::ReadSceneMesh("plate_d2_5k.msh");
  const Dihedral group(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), 2,
                       Eigen::Vector3d::UnitY());
  SymmetricLoad load;
  std::string error;
  ASSERT_TRUE(MakeSymmetricLoad("down_ends", mesh, group, &load, &error)) << error;
  auto half_ratio = [&](const Eigen::VectorXd& f) {
    double positive = 0, negative = 0;
    for (int n = 0; n < mesh.num_nodes(); ++n)
      (mesh.V(n, 0) > 0 ? positive : negative) += f[3 * n + 2];
    return positive / negative;
  };
  const Eigen::VectorXd lumped = DiscretizeLoad(mesh, load.density, NodalVolumes(mesh));
  const Eigen::VectorXd consistent = IntegrateBodyForce(mesh, load.density);
  EXPECT_GT(std::abs(half_ratio(lumped) - 1), 0.01);
  EXPECT_LT(std::abs(half_ratio(consistent) - 1), 0.002);
  EXPECT_NEAR(consistent.sum(), lumped.sum(), 0.05 * std::abs(lumped.sum()));
}

TEST(MakeSymmetricLoad, GivesASurfaceLoadAsATractionOnTheBoundaryOnly) {
  const TetMesh mesh = testing::MakeBoxMesh({-1, -0.5, -0.5}, {1, 0.5, 0.5}, 6, 3, 3);
  const Reflection mirror({0, 0, 0}, {1, 0, 0});
  SymmetricLoad surface, random;
  std::string error;
  ASSERT_TRUE(MakeSymmetricLoad("surface:5", mesh, mirror, &surface, &error)) << error;
  ASSERT_TRUE(MakeSymmetricLoad("random:5", mesh, mirror, &random, &error)) << error;
  EXPECT_EQ(surface.measure, LoadMeasure::kBoundaryArea);
  EXPECT_EQ(random.measure, LoadMeasure::kVolume);
  const BoundarySurface boundary = ExtractBoundarySurface(mesh);
  const Eigen::VectorXd areas = BoundaryNodeAreas(mesh, boundary.F);
  const Eigen::VectorXd f =
      DiscretizeLoad(mesh, surface, NodalVolumes(mesh), areas, LoadIntegration::kConsistent);
  std::vector<bool> on_boundary(mesh.num_nodes(), false);
  for (int n : boundary.nodes) on_boundary[n] = true;
  int loaded = 0;
  for (int n = 0; n < mesh.num_nodes(); ++n) {
    if (!on_boundary[n]) {
      EXPECT_EQ(f.segment<3>(3 * n).norm(), 0.0) << "interior node " << n;
      continue;
    }
    const Eigen::Vector3d t = surface.density(mesh.V.row(n).transpose());
    EXPECT_NEAR((f.segment<3>(3 * n) - t * areas[n]).norm(), 0.0, 1e-14) << n;
    loaded += f.segment<3>(3 * n).norm() > 0;
  }
  EXPECT_GT(loaded, 0);
  // The weights of a traction sum to the surface of the 2 x 1 x 1 box.
  EXPECT_NEAR(areas.sum(), 2 * (2 * 1 + 2 * 1 + 1 * 1), 1e-12);
  EXPECT_TRUE(HasText(LoadError("surface:x", mesh, mirror), "surface:SEED"));
}

TEST(MakeSymmetricLoad, PutsTheEndLoadsOnlyOnTheOuterQuarter) {
  const TetMesh mesh = testing::MirroredHalfBox();
  const Reflection mirror({0, 0, 0}, {1, 0, 0});
  for (const std::string name : {"down_ends", "outward"}) {
    SymmetricLoad load;
    std::string error;
    ASSERT_TRUE(MakeSymmetricLoad(name, mesh, mirror, &load, &error)) << error;
    EXPECT_EQ(load.density({0.5, 0, 0}).norm(), 0.0) << name;
    EXPECT_GT(load.density({0.95, 0, 0}).norm(), 0.5) << name;
  }
  SymmetricLoad outward;
  std::string error;
  ASSERT_TRUE(MakeSymmetricLoad("outward", mesh, mirror, &outward, &error));
  EXPECT_GT(outward.density({0.95, 0, 0}).x(), 0);
  EXPECT_LT(outward.density({-0.95, 0, 0}).x(), 0);
}

TEST(MakeSymmetricLoad, ReachesOverTheOuterPPercentOfTheDistanceForAnEndLoadWithP) {
  const TetMesh mesh = testing::MirroredHalfBox();  // x in [-1, 1]: distance from the plane |x|
  const Reflection mirror({0, 0, 0}, {1, 0, 0});
  auto load = [&](const std::string& name) {
    SymmetricLoad l;
    std::string error;
    EXPECT_TRUE(MakeSymmetricLoad(name, mesh, mirror, &l, &error)) << name << ": " << error;
    return l;
  };
  // The plain names are P = 25.
  const Eigen::VectorXd volumes = NodalVolumes(mesh);
  for (const std::string base : {"down_ends", "outward"}) {
    EXPECT_EQ(DiscretizeLoad(mesh, load(base).density, volumes),
              DiscretizeLoad(mesh, load(base + ":25").density, volumes))
        << base;
  }
  // outward:P is zero below 1 - P / 100 of the largest distance, full at it, pointing away from
  // the plane.
  const double d_max = mesh.V.col(0).cwiseAbs().maxCoeff();
  for (const int percent : {5, 10, 60, 100}) {
    const SymmetricLoad pull = load("outward:" + std::to_string(percent));
    const double start = (1 - percent / 100.0) * d_max;
    if (percent < 100) EXPECT_EQ(pull.density({start - 0.01, 0.2, 0}).norm(), 0.0) << percent;
    EXPECT_GT(pull.density({start + 0.5 * percent / 100.0 * d_max, 0.2, 0}).x(), 0.0) << percent;
    EXPECT_NEAR(pull.density({d_max, 0.2, 0}).x(), 1.0, 1e-12) << percent;
    EXPECT_NEAR(pull.density({-d_max, 0.2, 0}).x(), -1.0, 1e-12) << percent;
  }
  for (const std::string bad : {"outward:0", "outward:101", "outward:x", "outward:", "spin:2.5"}) {
    const std::string base = bad.substr(0, bad.find(':'));
    EXPECT_TRUE(HasText(LoadError(bad, mesh, mirror), "expected " + base + ":P with P in 1..100"))
        << bad;
  }
}

TEST(MakeSymmetricLoad, CentresTipLoadsInTheOuterQuarter) {
  const TetMesh mesh = testing::MirroredHalfBox();
  const Reflection mirror({0, 0, 0}, {1, 0, 0});
  const double d_max = mesh.V.col(0).cwiseAbs().maxCoeff();
  for (unsigned seed = 0; seed < 12; ++seed) {
    SymmetricLoad load;
    std::string error;
    ASSERT_TRUE(MakeSymmetricLoad("tip:" + std::to_string(seed), mesh, mirror, &load, &error))
        << error;
    // The largest nodal density sits at a node in the outer quarter (the bump's centre).
    int peak = 0;
    double largest = 0;
    for (int n = 0; n < mesh.num_nodes(); ++n) {
      const double b = load.density(mesh.V.row(n).transpose()).norm();
      if (b > largest) largest = b, peak = n;
    }
    EXPECT_GE(std::abs(mesh.V(peak, 0)), 0.75 * d_max - 1e-12) << seed;
  }
  SymmetricLoad load;
  std::string error;
  EXPECT_FALSE(MakeSymmetricLoad("tip:x", mesh, mirror, &load, &error));
  EXPECT_TRUE(HasText(error, "expected tip:SEED")) << error;
}

TEST(MakeSymmetricLoad, PutsEachBandAtItsDistanceInItsDirection) {
  const TetMesh mesh = testing::MirroredHalfBox();  // x in [-1, 1]: distance from the plane |x|
  const Reflection mirror({0, 0, 0}, {1, 0, 0});
  ASSERT_EQ(BandLoadNames(mesh, mirror).size(), 9u);
  const double d_max = mesh.V.col(0).cwiseAbs().maxCoeff();
  for (unsigned k = 0; k < 9; ++k) {
    SymmetricLoad load;
    std::string error;
    ASSERT_TRUE(MakeSymmetricLoad("band:" + std::to_string(k), mesh, mirror, &load, &error))
        << error;
    const double centre = d_max * (1.0 + 2.0 * (k / 3)) / 6.0;
    const Eigen::Vector3d at_centre = load.density({centre, 0, 0});
    EXPECT_NEAR(at_centre.norm(), 1.0, 1e-12) << k;
    EXPECT_NEAR(load.density({centre + d_max / 6.0, 0, 0}).norm(), std::exp(-0.5), 1e-12) << k;
    // radial: away from the plane; axial: -z (in the plane); tangential: in the plane across it.
    const Eigen::Vector3d expected = k % 3 == 0   ? Eigen::Vector3d::UnitX()
                                     : k % 3 == 1 ? Eigen::Vector3d(0, 0, -1)
                                                  : Eigen::Vector3d(0, 1, 0);
    EXPECT_NEAR(std::abs(at_centre.dot(expected)), 1.0, 1e-12) << k;
  }
  SymmetricLoad load;
  std::string error;
  EXPECT_FALSE(MakeSymmetricLoad("band:9", mesh, mirror, &load, &error));
  EXPECT_TRUE(HasText(error, "band:K with K in 0..8")) << error;
  // A dihedral group keeps no tangential field: its bands are the radial and axial ones.
  const Dihedral d2(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), 2, Eigen::Vector3d::UnitX());
  EXPECT_EQ(BandLoadNames(testing::TwiceMirroredQuarterBox(), d2),
            (std::vector<std::string>{"band:0", "band:1", "band:3", "band:4", "band:6", "band:7"}));
}

}  // namespace
}  // namespace symmat
