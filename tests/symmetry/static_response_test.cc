// The static response of symmetric loads: symmetric (to rounding) on meshes symmetric by
// construction, clearly asymmetric on an asymmetric gmsh mesh. This is the measurement the whole
// method is about (METHOD.md section 8).
#include <memory>

#include <gtest/gtest.h>

#include "symmat/fem/fixed_regions.h"
#include "symmat/scene/evaluate_loads.h"
#include "symmat/scene/static_setup.h"
#include "symmat/symmetry/builtin_groups.h"
#include "symmat/symmetry/symmetric_loads.h"
#include "tests/symmetry/symmetric_meshes.h"

namespace symmat {
namespace {

std::vector<FixedRegion> Regions(const std::string& spec) {
  std::vector<FixedRegion> regions;
  std::string error;
  EXPECT_TRUE(ParseFixedRegions(spec, &regions, &error)) << error;
  return regions;
}

// Nodal forces of the named loads, one per column.
Eigen::MatrixXd Loads(const StaticSetup& setup, const std::vector<std::string>& names) {
  Eigen::MatrixXd loads(3 * setup.mesh().num_nodes(), names.size());
  for (size_t j = 0; j < names.size(); ++j) {
    SymmetricLoad load;
    std::string error;
    EXPECT_TRUE(MakeSymmetricLoad(names[j], setup.mesh(), setup.group(), &load, &error)) << error;
    loads.col(j) = DiscretizeLoad(setup.mesh(), load.density, setup.nodal_volumes());
  }
  return loads;
}

std::vector<std::string> AllLoadNames(const StaticSetup& setup) {
  std::vector<std::string> names = SymmetricLoadNames(setup.mesh(), setup.group());
  names.push_back("random:1");
  names.push_back("random:2");
  return names;
}

void ExpectSymmetricResponse(const TetMesh& mesh, const SymmetryGroup& group, const std::string& fix,
                             size_t expected_named_loads) {
  std::string error;
  const auto setup = StaticSetup::Create(mesh, group, Regions(fix), MaterialParameters(), nullptr, &error);
  ASSERT_TRUE(setup) << error;
  EXPECT_LT(setup->boundary_symmetry_defect(), 1e-12);
  EXPECT_EQ(SymmetricLoadNames(mesh, group).size(), expected_named_loads) << group.Name();
  const std::vector<std::string> names = AllLoadNames(*setup);
  std::vector<LoadEvaluation> evaluations;
  ASSERT_TRUE(EvaluateLoads(*setup, Eigen::VectorXd::Ones(mesh.num_tets()), Loads(*setup, names),
                            &evaluations, &error)) << error;
  for (size_t j = 0; j < names.size(); ++j) {
    EXPECT_GT(evaluations[j].boundary.max_displacement, 0) << names[j];
    EXPECT_LT(evaluations[j].boundary.l2_rel, 1e-10) << group.Name() << " " << names[j];
    EXPECT_LT(evaluations[j].volume.l2_rel, 1e-10) << group.Name() << " " << names[j];
    EXPECT_LT(evaluations[j].boundary.mean_rel, 1e-10) << group.Name() << " " << names[j];
    EXPECT_LT(evaluations[j].deviation.maxCoeff(), 1e-10 * evaluations[j].boundary.max_displacement);
  }
}

TEST(StaticResponse, IsSymmetricForEverySymmetricLoadOnAMirroredMesh) {
  const TetMesh mesh = testing::MirroredHalfBox();
  ExpectSymmetricResponse(mesh, Reflection({0, 0, 0}, {1, 0, 0}), "slab:0,0,0:1,0,0:0.3", 3);
}

TEST(StaticResponse, IsSymmetricForEverySymmetricLoadOnAFourFoldRotatedMesh) {
  const TetMesh mesh = testing::RotatedQuadrantBox();
  ExpectSymmetricResponse(mesh, CyclicRotation({0, 0, 0}, {0, 0, 1}, 4), "cylinder:0,0,0:0,0,1:0.4", 4);
}

TEST(StaticResponse, IsSymmetricForEverySymmetricLoadOnAFiveFoldRotatedMesh) {
  const TetMesh mesh = testing::RotatedAnnularWedge(5);
  ExpectSymmetricResponse(mesh, CyclicRotation({0, 0, 0}, {0, 0, 1}, 5), "cylinder:0,0,0:0,0,1:0.5", 4);
}

TEST(StaticResponse, IsSymmetricForEverySymmetricLoadUnderTwoPerpendicularMirrors) {
  const TetMesh mesh = testing::TwiceMirroredQuarterBox();
  ExpectSymmetricResponse(mesh, testing::TwoPerpendicularMirrors(), "sphere:0,0,0:0.4", 3);
}

TEST(StaticResponse, StaysSymmetricWithSymmetricStiffnessScalesAndNotWithAsymmetricOnes) {
  const TetMesh mesh = testing::MirroredHalfBox();
  const Reflection mirror({0, 0, 0}, {1, 0, 0});
  std::string error;
  const auto setup = StaticSetup::Create(mesh, mirror, Regions("slab:0,0,0:1,0,0:0.3"), MaterialParameters(),
                                         nullptr, &error);
  ASSERT_TRUE(setup) << error;
  // ReplicateMesh lists the half's tets, then their mirror images in the same order.
  const int half = mesh.num_tets() / 2;
  Eigen::VectorXd s(mesh.num_tets());
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.05, 1.0);
  for (int e = 0; e < half; ++e) s[e] = s[e + half] = u(rng);
  const Eigen::MatrixXd loads = Loads(*setup, {"down_ends", "random:5"});
  std::vector<LoadEvaluation> evaluations;
  ASSERT_TRUE(EvaluateLoads(*setup, s, loads, &evaluations, &error)) << error;
  for (const LoadEvaluation& e : evaluations) EXPECT_LT(e.boundary.l2_rel, 1e-10);
  for (int e = 0; e < half; ++e) s[e] = u(rng);
  ASSERT_TRUE(EvaluateLoads(*setup, s, loads, &evaluations, &error)) << error;
  for (const LoadEvaluation& e : evaluations) EXPECT_GT(e.boundary.l2_rel, 1e-3);
}

TEST(StaticResponse, IsClearlyAsymmetricOnTheAsymmetricGmshCuboid) {
  const TetMesh mesh = testing::ReadSceneMesh("cuboid_1k.msh");
  const Reflection mirror({0, 0, 0}, {1, 0, 0});
  std::string error;
  const auto setup = StaticSetup::Create(mesh, mirror, Regions("slab:0,0,0:1,0,0:0.3"), MaterialParameters(),
                                         nullptr, &error);
  ASSERT_TRUE(setup) << error;
  const std::vector<std::string> names = AllLoadNames(*setup);
  EXPECT_EQ(names.size(), 5u);
  std::vector<LoadEvaluation> evaluations;
  ASSERT_TRUE(EvaluateLoads(*setup, Eigen::VectorXd::Ones(mesh.num_tets()), Loads(*setup, names),
                            &evaluations, &error)) << error;
  for (size_t j = 0; j < names.size(); ++j) {
    EXPECT_GT(evaluations[j].boundary.l2_rel, 1e-4) << names[j];
    EXPECT_GT(evaluations[j].volume.l2_rel, 1e-4) << names[j];
    EXPECT_LT(evaluations[j].boundary.l2_rel, 0.5) << names[j];
  }
}

TEST(StaticResponse, KeepsTheFixedNodesAtRest) {
  const TetMesh mesh = testing::ReadSceneMesh("cuboid_1k.msh");
  const Reflection mirror({0, 0, 0}, {1, 0, 0});
  std::string error;
  const auto setup = StaticSetup::Create(mesh, mirror, Regions("slab:0,0,0:1,0,0:0.3"), MaterialParameters(),
                                         nullptr, &error);
  ASSERT_TRUE(setup) << error;
  EXPECT_GT(setup->num_fixed_nodes(), 0);
  Eigen::MatrixXd u;
  ASSERT_TRUE(setup->Solve(Eigen::VectorXd::Ones(mesh.num_tets()), Loads(*setup, {"gravity"}), &u, &error));
  for (int n = 0; n < mesh.num_nodes(); ++n) {
    if (setup->node_is_fixed()[n]) EXPECT_EQ(u.col(0).segment<3>(3 * n).norm(), 0.0);
  }
  EXPECT_GT(u.col(0).norm(), 0.0);
}

}  // namespace
}  // namespace symmat
