// The static response of symmetric loads: symmetric (to rounding) on meshes symmetric by
// construction, clearly asymmetric on an asymmetric gmsh mesh. This is the measurement the whole
// method is about (METHOD.md section 8).
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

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

void ExpectSymmetricResponse(const TetMesh& mesh, const SymmetryGroup& group,
                             const std::string& fix, size_t expected_named_loads) {
  std::string error;
  const auto setup =
      StaticSetup::Create(mesh, group, Regions(fix), MaterialParameters(), nullptr, &error);
  ASSERT_TRUE(setup) << error;
  EXPECT_LT(setup->boundary_symmetry_defect(), 1e-12);
  EXPECT_EQ(SymmetricLoadNames(mesh, group).size(), expected_named_loads) << group.Name();
  const std::vector<std::string> names = AllLoadNames(*setup);
  std::vector<LoadEvaluation> evaluations;
  ASSERT_TRUE(EvaluateLoads(*setup, Eigen::VectorXd::Ones(mesh.num_tets()), Loads(*setup, names),
                            &evaluations, &error))
      << error;
  for (size_t j = 0; j < names.size(); ++j) {
    EXPECT_GT(evaluations[j].boundary.max_displacement, 0) << names[j];
    EXPECT_LT(evaluations[j].boundary.l2_rel, 1e-10) << group.Name() << " " << names[j];
    EXPECT_LT(evaluations[j].volume.l2_rel, 1e-10) << group.Name() << " " << names[j];
    EXPECT_LT(evaluations[j].all_boundary.l2_rel, 1e-10) << group.Name() << " " << names[j];
    EXPECT_LT(evaluations[j].boundary.mean_rel, 1e-10) << group.Name() << " " << names[j];
    EXPECT_LT(evaluations[j].deviation.maxCoeff(),
              1e-10 * evaluations[j].boundary.max_displacement);
  }
}

TEST(StaticResponse, IsSymmetricForEverySymmetricLoadOnAMirroredMesh) {
  const TetMesh mesh = testing::MirroredHalfBox();
  ExpectSymmetricResponse(mesh, Reflection({0, 0, 0}, {1, 0, 0}), "slab:0,0,0:1,0,0:0.3", 3);
}

TEST(StaticResponse, IsSymmetricForEverySymmetricLoadOnAFourFoldRotatedMesh) {
  const TetMesh mesh = testing::RotatedQuadrantBox();
  ExpectSymmetricResponse(mesh, CyclicRotation({0, 0, 0}, {0, 0, 1}, 4), "cylinder:0,0,0:0,0,1:0.4",
                          4);
}

TEST(StaticResponse, IsSymmetricForEverySymmetricLoadOnAFiveFoldRotatedMesh) {
  const TetMesh mesh = testing::RotatedAnnularWedge(5);
  ExpectSymmetricResponse(mesh, CyclicRotation({0, 0, 0}, {0, 0, 1}, 5), "cylinder:0,0,0:0,0,1:0.5",
                          4);
}

TEST(StaticResponse, IsSymmetricForEverySymmetricLoadUnderTwoPerpendicularMirrors) {
  const TetMesh mesh = testing::TwiceMirroredQuarterBox();
  ExpectSymmetricResponse(mesh, testing::TwoPerpendicularMirrors(), "sphere:0,0,0:0.4", 3);
}

TEST(StaticResponse, StaysSymmetricWithSymmetricStiffnessScalesAndNotWithAsymmetricOnes) {
  const TetMesh mesh = testing::MirroredHalfBox();
  const Reflection mirror({0, 0, 0}, {1, 0, 0});
  std::string error;
  const auto setup = StaticSetup::Create(mesh, mirror, Regions("slab:0,0,0:1,0,0:0.3"),
                                         MaterialParameters(), nullptr, &error);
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
  const auto setup = StaticSetup::Create(mesh, mirror, Regions("slab:0,0,0:1,0,0:0.3"),
                                         MaterialParameters(), nullptr, &error);
  ASSERT_TRUE(setup) << error;
  const std::vector<std::string> names = AllLoadNames(*setup);
  EXPECT_EQ(names.size(), 5u);
  std::vector<LoadEvaluation> evaluations;
  ASSERT_TRUE(EvaluateLoads(*setup, Eigen::VectorXd::Ones(mesh.num_tets()), Loads(*setup, names),
                            &evaluations, &error))
      << error;
  for (size_t j = 0; j < names.size(); ++j) {
    EXPECT_GT(evaluations[j].boundary.l2_rel, 1e-4) << names[j];
    EXPECT_GT(evaluations[j].volume.l2_rel, 1e-4) << names[j];
    EXPECT_GT(evaluations[j].all_boundary.l2_rel, 1e-4) << names[j];
    EXPECT_LT(evaluations[j].boundary.l2_rel, 0.5) << names[j];
  }
}

// The response to a load is a property of the part, not of where it sits. Moving the mesh, the
// group's axis and the fixed cylinder by one rigid motion x -> R x + t moves the displacements
// with it (u -> R u) and leaves every node's deviation and the measures on every boundary node
// unchanged. The measures on Omega_1 stay the same under a translation; a rotation also turns the
// part against the seed direction of the fundamental domain (fundamental_domain.h), so Omega_1
// then covers another part of the mesh and they change (by 5-14% here). The loads are built from
// distances to the axis only (random: and bump: use the coordinates' bounding box, which a
// rotation changes).
struct MovedScene {
  TetMesh mesh;
  CyclicRotation group;
  std::unique_ptr<StaticSetup> setup;
};

std::unique_ptr<MovedScene> MoveCross(const TetMesh& mesh, const Eigen::Matrix3d& R,
                                      const Eigen::Vector3d& t) {
  const Eigen::Vector3d axis = R.col(2);
  auto scene = std::make_unique<MovedScene>(MovedScene{mesh, CyclicRotation(t, axis, 4), nullptr});
  scene->mesh.V = (mesh.V * R.transpose()).rowwise() + t.transpose();
  auto csv = [](const Eigen::Vector3d& v) {
    return std::to_string(v.x()) + "," + std::to_string(v.y()) + "," + std::to_string(v.z());
  };
  std::string error;
  scene->setup = StaticSetup::Create(scene->mesh, scene->group,
                                     Regions("cylinder:" + csv(t) + ":" + csv(axis) + ":0.5"),
                                     MaterialParameters(), nullptr, &error);
  EXPECT_TRUE(scene->setup) << error;
  return scene;
}

std::vector<LoadEvaluation> EvaluateOn(const StaticSetup& setup, const Eigen::VectorXd& s,
                                       const std::vector<std::string>& names) {
  std::vector<LoadEvaluation> evaluations;
  std::string error;
  EXPECT_TRUE(EvaluateLoads(setup, s, Loads(setup, names), &evaluations, &error)) << error;
  return evaluations;
}

void ExpectSameMeasures(const AsymmetryMetrics& a, const AsymmetryMetrics& b,
                        const std::string& load) {
  EXPECT_NEAR(a.l2_rel, b.l2_rel, 1e-9 * b.l2_rel) << load;
  EXPECT_NEAR(a.mean_rel, b.mean_rel, 1e-9 * b.mean_rel) << load;
}

TEST(StaticResponse, MovesWithARigidMotionOfTheWholeScene) {
  const TetMesh mesh = testing::ReadSceneMesh("cross_2k.msh");
  const std::vector<std::string> names = {"spin", "outward", "band:0", "band:4", "band:8"};
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.05, 1.0);
  Eigen::VectorXd s(mesh.num_tets());
  for (int e = 0; e < mesh.num_tets(); ++e) s[e] = u(rng);
  const auto reference = MoveCross(mesh, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero());
  ASSERT_TRUE(reference->setup);
  const std::vector<LoadEvaluation> before = EvaluateOn(*reference->setup, s, names);

  const Eigen::Vector3d t(0.3, -1.1, 2.0);
  const auto translated = MoveCross(mesh, Eigen::Matrix3d::Identity(), t);
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).matrix();
  const auto moved = MoveCross(mesh, R, t);
  ASSERT_TRUE(translated->setup && moved->setup);
  EXPECT_EQ(moved->setup->num_fixed_nodes(), reference->setup->num_fixed_nodes());
  const std::vector<LoadEvaluation> after_translation = EvaluateOn(*translated->setup, s, names);
  const std::vector<LoadEvaluation> after_motion = EvaluateOn(*moved->setup, s, names);
  ASSERT_EQ(after_motion.size(), names.size());
  for (size_t j = 0; j < names.size(); ++j) {
    const double scale = before[j].boundary.max_displacement;
    EXPECT_GT(before[j].boundary.l2_rel, 1e-3) << names[j];
    ExpectSameMeasures(after_translation[j].boundary, before[j].boundary, names[j]);
    ExpectSameMeasures(after_translation[j].volume, before[j].volume, names[j]);
    ExpectSameMeasures(after_motion[j].all_boundary, before[j].all_boundary, names[j]);
    const Eigen::VectorXd& u_moved = after_motion[j].displacement;
    double worst = 0;
    for (int n = 0; n < mesh.num_nodes(); ++n) {
      worst = std::max(
          worst, (u_moved.segment<3>(3 * n) - R * before[j].displacement.segment<3>(3 * n)).norm());
    }
    EXPECT_LT(worst, 1e-9 * scale) << names[j];
    EXPECT_LT((after_motion[j].deviation - before[j].deviation).cwiseAbs().maxCoeff(), 1e-9 * scale)
        << names[j];
  }
}

TEST(StaticResponse, KeepsTheFixedNodesAtRest) {
  const TetMesh mesh = testing::ReadSceneMesh("cuboid_1k.msh");
  const Reflection mirror({0, 0, 0}, {1, 0, 0});
  std::string error;
  const auto setup = StaticSetup::Create(mesh, mirror, Regions("slab:0,0,0:1,0,0:0.3"),
                                         MaterialParameters(), nullptr, &error);
  ASSERT_TRUE(setup) << error;
  EXPECT_GT(setup->num_fixed_nodes(), 0);
  Eigen::MatrixXd u;
  ASSERT_TRUE(
      setup->Solve(Eigen::VectorXd::Ones(mesh.num_tets()), Loads(*setup, {"gravity"}), &u, &error));
  for (int n = 0; n < mesh.num_nodes(); ++n) {
    if (setup->node_is_fixed()[n]) EXPECT_EQ(u.col(0).segment<3>(3 * n).norm(), 0.0);
  }
  EXPECT_GT(u.col(0).norm(), 0.0);
}

}  // namespace
}  // namespace symmat
