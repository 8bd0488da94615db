// Numerical hard cases (issue 7, part 1): meshes, materials and scenes at the edge of what the
// method handles. Each test runs the pipeline a user runs (setup, static solves, a few optimizer
// iterations) and asserts something checkable: finite results, s within its bounds, an
// objective that went down, a symmetric answer where the mesh is symmetric by construction, or
// the same answer after a change of units. Kept small: every test is well under a second or two.
#include <cmath>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Eigenvalues>

#include "symmat/fem/dof_map.h"
#include "symmat/fem/element_stiffness.h"
#include "symmat/fem/fixed_regions.h"
#include "symmat/fem/tet_geometry.h"
#include "symmat/mesh/validate_mesh.h"
#include "symmat/scene/evaluate_loads.h"
#include "symmat/scene/scene_config.h"
#include "symmat/scene/static_setup.h"
#include "symmat/solver/optimize_stiffness.h"
#include "symmat/symmetry/asymmetry_metrics.h"
#include "symmat/symmetry/parse_symmetry.h"
#include "symmat/symmetry/symmetric_loads.h"
#include "tests/symmetry/symmetric_meshes.h"

namespace symmat {
namespace {

using testing::ScenePath;

std::vector<FixedRegion> Regions(const std::string& spec) {
  std::vector<FixedRegion> regions;
  std::string error;
  EXPECT_TRUE(ParseFixedRegions(spec, &regions, &error)) << error;
  return regions;
}

// A scene held together: mesh, group and setup (the setup keeps references to both).
struct Scene {
  TetMesh mesh;
  std::unique_ptr<SymmetryGroup> group;
  std::unique_ptr<StaticSetup> setup;
  std::vector<std::string> warnings;
  std::string error;

  Scene(TetMesh m, const std::string& symmetry, const std::string& fix,
        const MaterialParameters& material = MaterialParameters())
      : mesh(std::move(m)) {
    MeshValidationReport report;
    EXPECT_TRUE(ValidateMesh("test mesh", &mesh, &report, &error)) << error;
    EXPECT_TRUE(ParseSymmetry(symmetry, &group, &error)) << error;
    setup = StaticSetup::Create(mesh, *group, Regions(fix), material, &warnings, &error);
  }
};

// The scene file `name` in scenes/, with its material optionally changed.
std::unique_ptr<Scene> SceneFromFile(const std::string& name, double length = 1.0,
                                     double modulus = 1.0, double poisson_ratio = -1) {
  SceneConfig config;
  std::string error;
  EXPECT_TRUE(ReadSceneConfig(ScenePath(name), &config, &error)) << error;
  TetMesh mesh = testing::ReadSceneMesh(config.mesh_path.substr(config.mesh_path.rfind('/') + 1));
  MaterialParameters material = config.material;
  material.youngs_modulus *= modulus;
  if (poisson_ratio > -1) material.poisson_ratio = poisson_ratio;
  mesh.V *= length;
  return std::make_unique<Scene>(std::move(mesh), config.symmetry, config.fix, material);
}

// Nodal forces (3 #V by L) of the named symmetric loads.
Eigen::MatrixXd Loads(const Scene& scene, const std::vector<std::string>& names) {
  Eigen::MatrixXd loads(3 * scene.mesh.num_nodes(), names.size());
  for (size_t j = 0; j < names.size(); ++j) {
    SymmetricLoad load;
    std::string error;
    EXPECT_TRUE(MakeSymmetricLoad(names[j], scene.mesh, *scene.group, &load, &error)) << error;
    loads.col(j) = DiscretizeLoad(scene.mesh, load.density, scene.setup->nodal_volumes());
  }
  return loads;
}

// Boundary l2_rel of each load at s (and checks that the displacements are finite).
std::vector<double> L2Rel(const Scene& scene, const Eigen::VectorXd& s,
                          const Eigen::MatrixXd& loads) {
  std::vector<LoadEvaluation> evaluations;
  std::string error;
  EXPECT_TRUE(EvaluateLoads(*scene.setup, s, loads, &evaluations, &error)) << error;
  std::vector<double> l2;
  for (const LoadEvaluation& e : evaluations) {
    EXPECT_TRUE(e.displacement.allFinite());
    EXPECT_TRUE(std::isfinite(e.boundary.l2_rel) && std::isfinite(e.boundary.mean_rel));
    EXPECT_GT(e.boundary.max_displacement, 0);
    l2.push_back(e.boundary.l2_rel);
  }
  return l2;
}

StiffnessOptimizationOptions FewIterations(int iterations, int num_forces = 8) {
  StiffnessOptimizationOptions options;
  options.max_iterations = iterations;
  options.progress = false;
  options.training.num_forces = num_forces;
  options.num_probe_loads = 4;
  options.num_smooth_probe_loads = 2;
  return options;
}

// Runs the optimizer and checks what must hold for any scene: a usable result, every s finite
// and within the bounds, an objective that did not go up (and went down by `min_decrease`).
StiffnessOptimizationResult OptimizeAndCheck(const Scene& scene,
                                             const StiffnessOptimizationOptions& options,
                                             double min_decrease = 0.0) {
  StiffnessOptimizationResult result;
  std::string error;
  EXPECT_TRUE(OptimizeStiffness(*scene.setup, options, &result, &error)) << error;
  EXPECT_EQ(result.s.size(), scene.mesh.num_tets());
  if (result.s.size() != scene.mesh.num_tets()) return result;
  EXPECT_TRUE(result.s.allFinite());
  EXPECT_GE(result.s.minCoeff(), options.s_min);
  EXPECT_LE(result.s.maxCoeff(), options.s_max);
  EXPECT_TRUE(std::isfinite(result.summary.final_objective)) << result.summary.message;
  EXPECT_LE(result.summary.final_objective, (1 - min_decrease) * result.summary.initial_objective)
      << result.summary.message;
  EXPECT_TRUE(std::isfinite(result.final_asymmetry));
  return result;
}

// ---------------------------------------------------------------------------------------------
// Sliver and needle tets.

// Smallest and largest eigenvalue magnitudes of K_e, and how far its rigid motions are from the
// kernel, relative to |K_e|.
void ExpectProperElementStiffness(const Eigen::Matrix<double, 4, 3>& X, const char* what) {
  const Eigen::Matrix<double, 12, 12> K = ElementStiffness(X, 1e4, 0.3);
  ASSERT_TRUE(K.allFinite()) << what;
  EXPECT_LE((K - K.transpose()).norm(), 1e-12 * K.norm()) << what;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 12, 12>> eig(0.5 * (K + K.transpose()));
  const Eigen::VectorXd lambda = eig.eigenvalues();
  // Positive semi-definite with six zero eigenvalues (rigid motions), six clearly positive.
  EXPECT_GE(lambda[0], -1e-9 * lambda[11]) << what << ": " << lambda.transpose();
  EXPECT_LE(std::abs(lambda[5]), 1e-9 * lambda[11]) << what << ": " << lambda.transpose();
  EXPECT_GT(lambda[6], 0) << what << ": " << lambda.transpose();
  // A rigid rotation about the centroid gives no force.
  const Eigen::Vector3d c = X.colwise().mean().transpose();
  Eigen::Matrix<double, 12, 1> u;
  for (int a = 0; a < 4; ++a)
    u.segment<3>(3 * a) = Eigen::Vector3d(0.3, -0.2, 0.7).cross(X.row(a).transpose() - c);
  EXPECT_LE((K * u).norm(), 1e-9 * K.norm() * u.norm()) << what;
}

TEST(HardTets, SliverAndNeedleElementStiffnessesAreFiniteSymmetricWithSixRigidModes) {
  Eigen::Matrix<double, 4, 3> sliver, needle, cap;
  // Sliver: four well-separated corners of a unit square, two lifted by +-1e-4 (no short edge).
  sliver << 0, 0, 0, 1, 1, 0, 1, 0, 1e-4, 0, 1, 1e-4;
  // Needle: one edge 1000 times longer than the others.
  needle << 0, 0, 0, 1e-3, 0, 0, 0, 1e-3, 0, 0.3e-3, 0.3e-3, 1.0;
  // Cap: a corner almost on the opposite face.
  cap << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0.3, 0.3, 1e-5;
  for (auto [X, what] : {std::pair{sliver, "sliver"}, {needle, "needle"}, {cap, "cap"}}) {
    if (TetVolume(X) < 0) X.row(2).swap(X.row(3));
    ExpectProperElementStiffness(X, what);
  }
}

TetMesh MakeBoxMeshWithSquashedEnd(double thickness) {
  // The half [0,1] x [-0.25,0.25]^2: two elements along x (long, needle-like tets, aspect 8
  // after the squash), 4 x 4 across; the layer next to x = 1 squashed to `thickness`.
  TetMesh half = testing::MakeBoxMesh({0, -0.25, -0.25}, {1, 0.25, 0.25}, 2, 4, 4);
  for (int n = 0; n < half.num_nodes(); ++n) {
    if (std::abs(half.V(n, 0) - 0.5) < 1e-12) half.V(n, 0) = 1 - thickness;
  }
  return half;
}

// [-1,1] x [-0.25,0.25]^2, mirror-symmetric about x = 0 by construction, with the layer of
// elements next to each end squashed to `thickness` (pancake tets, aspect ~ 0.25 / thickness)
// and a needle-like stretched interior (nx = 2 along x, many across).
TetMesh SymmetricMeshWithThinLayers(double thickness) {
  TetMesh half = MakeBoxMeshWithSquashedEnd(thickness);
  return testing::ReplicateMesh(half, testing::MirrorMaps({0, 0, 0}, {1, 0, 0}));
}

TEST(HardTets, ThinTetsOnAMirroredMeshStillGiveASymmetricResponse) {
  // Thin end layers (1e-3 thick against 0.25 wide elements) and elements stretched along x.
  const Scene scene(SymmetricMeshWithThinLayers(1e-3), "reflection:0,0,0:1,0,0",
                    "slab:0,0,0:1,0,0:0.3");
  ASSERT_TRUE(scene.setup) << scene.error;
  const Eigen::MatrixXd loads = Loads(scene, {"gravity", "down_ends", "outward", "random:3"});
  // The mesh is symmetric, so every symmetric load must give a symmetric displacement: this
  // checks point location and interpolation of images on the thin tets.
  for (double l2 : L2Rel(scene, Eigen::VectorXd::Ones(scene.mesh.num_tets()), loads))
    EXPECT_LT(l2, 1e-8);
}

TEST(HardTets, OptimizationOnAnAsymmetricMeshWithThinTetsStaysFiniteAndWithinBounds) {
  // The Kuhn split is not mirror-symmetric; squashing the end layers adds pancake tets.
  TetMesh mesh = testing::MakeBoxMesh({-1, -0.25, -0.25}, {1, 0.25, 0.25}, 8, 2, 2);
  for (int n = 0; n < mesh.num_nodes(); ++n) {
    double& x = mesh.V(n, 0);
    if (std::abs(std::abs(x) - 0.75) < 1e-12) x = (x > 0 ? 1 : -1) * (1 - 1e-3);
  }
  const Scene scene(std::move(mesh), "reflection:0,0,0:1,0,0", "slab:0,0,0:1,0,0:0.3");
  ASSERT_TRUE(scene.setup) << scene.error;
  const Eigen::MatrixXd loads = Loads(scene, {"down_ends", "random:5"});
  const std::vector<double> before =
      L2Rel(scene, Eigen::VectorXd::Ones(scene.mesh.num_tets()), loads);
  EXPECT_GT(before[0], 1e-6);  // the mesh is asymmetric: there is something to fix
  const StiffnessOptimizationResult result = OptimizeAndCheck(scene, FewIterations(10), 0.05);
  L2Rel(scene, result.s, loads);
}

// ---------------------------------------------------------------------------------------------
// Materials and meshes that stress the conditioning.

TEST(HardMaterials, NearlyIncompressibleMaterialGivesFiniteResultsAndTheOptimizerStillHelps) {
  const auto scene = SceneFromFile("cuboid_1k.json", 1.0, 1.0, 0.49);
  ASSERT_TRUE(scene->setup) << scene->error;
  const Eigen::MatrixXd loads = Loads(*scene, {"down_ends", "outward"});
  const std::vector<double> before =
      L2Rel(*scene, Eigen::VectorXd::Ones(scene->mesh.num_tets()), loads);
  const StiffnessOptimizationResult result = OptimizeAndCheck(*scene, FewIterations(10), 0.1);
  const std::vector<double> after = L2Rel(*scene, result.s, loads);
  EXPECT_LT(after[0], before[0]);
}

TEST(HardMeshes, TenfoldSizeContrastAcrossTheMirrorIsMeasuredAndReduced) {
  // scenes/cuboid_graded10_4k: elements ten times larger on one side of the mirror plane.
  const auto scene = SceneFromFile("cuboid_graded10_4k.json");
  ASSERT_TRUE(scene->setup) << scene->error;
  const Eigen::MatrixXd loads = Loads(*scene, {"down_ends", "outward"});
  const std::vector<double> before =
      L2Rel(*scene, Eigen::VectorXd::Ones(scene->mesh.num_tets()), loads);
  for (double l2 : before) EXPECT_GT(l2, 1e-3);  // clearly asymmetric
  // The optimizer itself: on this mesh the safeguard keeps s = 1 (stiffness_safeguard_test.cc).
  StiffnessOptimizationOptions options = FewIterations(8);
  options.safeguard.num_validation_loads = 0;
  const StiffnessOptimizationResult result = OptimizeAndCheck(*scene, options, 0.1);
  const std::vector<double> after = L2Rel(*scene, result.s, loads);
  EXPECT_LT(after[0], before[0]);
}

TEST(HardScenes, FiveFoldRotationOfTheFanSceneOptimizesWithinBounds) {
  const auto scene = SceneFromFile("fan5_3k.json");
  ASSERT_TRUE(scene->setup) << scene->error;
  EXPECT_EQ(scene->group->NonIdentityElements().size(), 4u);
  const Eigen::MatrixXd loads = Loads(*scene, {"spin", "down_ends"});
  const std::vector<double> before =
      L2Rel(*scene, Eigen::VectorXd::Ones(scene->mesh.num_tets()), loads);
  for (double l2 : before) EXPECT_GT(l2, 1e-4);
  const StiffnessOptimizationResult result = OptimizeAndCheck(*scene, FewIterations(6), 0.05);
  L2Rel(*scene, result.s, loads);
}

TEST(HardBounds, TheOptimizerCanPutScalesOnBothBoundsAndNeverBeyond) {
  const auto scene = SceneFromFile("cuboid_1k.json");
  ASSERT_TRUE(scene->setup) << scene->error;
  // No regularizer and a narrow box: many elements want to go below s_min and stay at s_max.
  StiffnessOptimizationOptions options = FewIterations(15);
  options.weight_reg = 0;
  options.s_min = 0.8;
  const StiffnessOptimizationResult result = OptimizeAndCheck(*scene, options, 0.05);
  const int at_lower = (result.s.array() == options.s_min).count();
  const int at_upper = (result.s.array() == options.s_max).count();
  EXPECT_GT(at_lower, 0) << "no element reached s_min exactly; min s = " << result.s.minCoeff();
  EXPECT_GT(at_upper, 0) << "no element stayed at s_max exactly; max s = " << result.s.maxCoeff();
}

TEST(HardBounds, ADegenerateBoxWithSMinEqualToSMaxLeavesEveryScaleAtOne) {
  const auto scene = SceneFromFile("cuboid_1k.json");
  ASSERT_TRUE(scene->setup) << scene->error;
  StiffnessOptimizationOptions options = FewIterations(5);
  options.s_min = options.s_max = 1.0;
  StiffnessOptimizationResult result;
  std::string error;
  ASSERT_TRUE(OptimizeStiffness(*scene->setup, options, &result, &error)) << error;
  ASSERT_EQ(result.s.size(), scene->mesh.num_tets());
  EXPECT_TRUE((result.s.array() == 1.0).all());
  EXPECT_NEAR(result.summary.final_objective, result.summary.initial_objective, 1e-12);
}

// ---------------------------------------------------------------------------------------------
// Samples: images outside the mesh, samples on the plane or the axis.

TEST(HardSamples, ImagesOutsideTheMeshAreInterpolatedOnTheBoundaryAndTheRunStillWorks) {
  // Push the boundary nodes of the x > 0 half of a symmetric mesh outward a little: their
  // mirror images on the x < 0 side then fall outside the mesh.
  TetMesh mesh = testing::MirroredHalfBox(4, 2, 2, 0.0);
  for (int n = 0; n < mesh.num_nodes(); ++n) {
    if (mesh.V(n, 0) > 0.1 && std::abs(mesh.V(n, 1)) > 0.249) mesh.V(n, 1) *= 1.02;
  }
  const Scene scene(std::move(mesh), "reflection:0,0,0:1,0,0", "slab:0,0,0:1,0,0:0.3");
  ASSERT_TRUE(scene.setup) << scene.error;
  const AsymmetryOperator& op = scene.setup->volume_operator();
  EXPECT_GT(op.num_outside_images, 0);
  EXPECT_GT(op.max_outside_distance, 0);
  EXPECT_LT(op.max_outside_distance, 0.02);
  EXPECT_GT(scene.setup->boundary_symmetry_defect(), 0);
  // Every row of S sums to zero on a translation (T - I applied to a constant is not zero for
  // a mirror, but the interpolation weights of every image sum to one): S applied to the
  // translation along the plane (y) must vanish.
  Eigen::VectorXd ty = Eigen::VectorXd::Zero(3 * scene.mesh.num_nodes());
  for (int n = 0; n < scene.mesh.num_nodes(); ++n) ty[3 * n + 1] = 1;
  EXPECT_LT((op.S * ty).lpNorm<Eigen::Infinity>(), 1e-12);
  EXPECT_TRUE(op.row_weights.allFinite());
  EXPECT_GE(op.row_weights.minCoeff(), 0);
  const Eigen::MatrixXd loads = Loads(scene, {"gravity", "outward"});
  for (double l2 : L2Rel(scene, Eigen::VectorXd::Ones(scene.mesh.num_tets()), loads))
    EXPECT_GT(l2, 0);
  OptimizeAndCheck(scene, FewIterations(5));
}

TEST(HardSamples, SamplesWithinRoundingOfTheMirrorPlaneAreFixedPointBlocks) {
  // Nodes on the plane x = 0, then moved off it by 1e-13 (well below the 1e-8 tolerance): they
  // still count as fixed points, and a symmetric field still gives S z = 0 to rounding.
  TetMesh mesh = testing::MirroredHalfBox(4, 2, 2, 0.02);
  int on_plane = 0;
  for (int n = 0; n < mesh.num_nodes(); ++n) {
    if (mesh.V(n, 0) == 0) mesh.V(n, 0) = (on_plane++ % 2 ? 1e-13 : -1e-13);
  }
  ASSERT_GT(on_plane, 0);
  const Scene scene(std::move(mesh), "reflection:0,0,0:1,0,0", "slab:0,0,0:1,0,0:0.3");
  ASSERT_TRUE(scene.setup) << scene.error;
  const AsymmetryOperator& op = scene.setup->volume_operator();
  EXPECT_EQ(op.num_fixed_point_blocks, on_plane);
  const Eigen::VectorXd z = testing::SymmetricNodalField(scene.mesh, *scene.group, 11);
  EXPECT_LT((op.S * z).lpNorm<Eigen::Infinity>(), 1e-9 * z.lpNorm<Eigen::Infinity>());
  const Eigen::VectorXd a = testing::SymmetricNodalField(scene.mesh, *scene.group, 11, false);
  EXPECT_GT((op.S * a).lpNorm<Eigen::Infinity>(), 1e-3 * a.lpNorm<Eigen::Infinity>());
}

TEST(HardSamples, SamplesOnTheRotationAxisOfAFiveFoldMeshMeasureTheOffAxisComponent) {
  // RotatedAnnularWedge has a hole; the RotatedQuadrantBox has nodes on its 4-fold axis.
  const Scene scene(testing::RotatedQuadrantBox(3, 0.03), "cyclic:0,0,0:0,0,1:4",
                    "cylinder:0,0,0:0,0,1:0.4");
  ASSERT_TRUE(scene.setup) << scene.error;
  const AsymmetryOperator& op = scene.setup->volume_operator();
  EXPECT_GT(op.num_fixed_point_blocks, 0);
  // A symmetric load gives a symmetric answer, axis nodes included.
  const Eigen::MatrixXd loads = Loads(scene, {"spin", "gravity", "random:4"});
  for (double l2 : L2Rel(scene, Eigen::VectorXd::Ones(scene.mesh.num_tets()), loads))
    EXPECT_LT(l2, 1e-8);
}

// ---------------------------------------------------------------------------------------------
// A nearly singular K: few fixed nodes.

TEST(HardSupports, ThreeFixedNodesGiveAFiniteAnswerThatBalancesTheLoad) {
  // A sphere around the centre of MirroredHalfBox's plane x = 0 catches very few nodes; K is
  // then only just positive definite (the six rigid modes are held by a few nodes).
  const Scene scene(testing::MirroredHalfBox(4, 2, 2, 0.02), "reflection:0,0,0:1,0,0",
                    "sphere:0,0,0:0.26");
  ASSERT_TRUE(scene.setup) << scene.error;
  const int fixed = scene.setup->num_fixed_nodes();
  EXPECT_GE(fixed, 3);
  EXPECT_LE(fixed, 12);
  const Eigen::MatrixXd loads = Loads(scene, {"gravity", "down_ends", "random:9"});
  Eigen::MatrixXd U;
  std::string error;
  ASSERT_TRUE(scene.setup->Solve(Eigen::VectorXd::Ones(scene.mesh.num_tets()), loads, &U, &error))
      << error;
  ASSERT_TRUE(U.allFinite());
  // The residual of K u = f on the free dofs is at rounding level relative to the load.
  Eigen::SparseMatrix<double> K;
  scene.setup->assembler().Assemble(Eigen::VectorXd::Ones(scene.mesh.num_tets()), &K);
  const Eigen::MatrixXd u_free = RestrictRows(scene.setup->dofs(), U);
  const Eigen::MatrixXd f_free = RestrictRows(scene.setup->dofs(), loads);
  const Eigen::MatrixXd Ku = K.selfadjointView<Eigen::Lower>() * u_free;
  EXPECT_LT((Ku - f_free).norm(), 1e-8 * f_free.norm());
  OptimizeAndCheck(scene, FewIterations(5));
}

TEST(HardSupports, ANodeThatNoTetUsesStaysAtRestAndDoesNotMakeKSingular) {
  TetMesh mesh = testing::MirroredHalfBox(4, 2, 2, 0.02);
  mesh.V.conservativeResize(mesh.num_nodes() + 1, 3);
  mesh.V.row(mesh.num_nodes() - 1) << 0.5, 0.1, 0.05;  // inside the box, in no tet's node list
  const Scene scene(std::move(mesh), "reflection:0,0,0:1,0,0", "slab:0,0,0:1,0,0:0.3");
  ASSERT_TRUE(scene.setup) << scene.error;
  const Eigen::MatrixXd loads = Loads(scene, {"gravity", "random:1"});
  Eigen::MatrixXd U;
  std::string error;
  ASSERT_TRUE(scene.setup->Solve(Eigen::VectorXd::Ones(scene.mesh.num_tets()), loads, &U, &error))
      << error;
  EXPECT_TRUE(U.allFinite());
  EXPECT_EQ(U.row(3 * (scene.mesh.num_nodes() - 1)).norm(), 0.0);
  OptimizeAndCheck(scene, FewIterations(3));
}

TEST(HardSupports, FixingOnlyNodesOnALineIsRejectedAsASingularStiffness) {
  // Fixing the nodes on one line leaves the rotation about that line free: K is singular. It must
  // be reported when the setup is built, not show up as a huge or garbage displacement.
  const Scene scene(testing::MirroredHalfBox(4, 2, 2, 0.02), "reflection:0,0,0:1,0,0",
                    "cylinder:0,0,0:0,0,1:0.01");
  ASSERT_FALSE(scene.setup) << "fixed nodes on the z axis only were accepted";
  EXPECT_NE(scene.error.find("singular"), std::string::npos) << scene.error;
}

// ---------------------------------------------------------------------------------------------
// Units: lengths x 1e-3 and x 1e3, modulus x 1e6.

// The cuboid_1k scene with lengths x `length` and the modulus x `modulus` (the slab half-width
// 0.3 scaled with the lengths).
std::unique_ptr<Scene> ScaledCuboid(double length, double modulus) {
  TetMesh mesh = testing::ReadSceneMesh("cuboid_1k.msh");
  mesh.V *= length;
  MaterialParameters material;
  material.youngs_modulus = 1e4 * modulus;
  std::ostringstream fix;
  fix.precision(17);
  fix << "slab:0,0,0:1,0,0:" << 0.3 * length;
  return std::make_unique<Scene>(std::move(mesh), "reflection:0,0,0:1,0,0", fix.str(), material);
}

// Optimizes the scaled scenes and compares asymmetry, objective and s with the unscaled one.
void ExpectUnitInvariance(const std::vector<std::pair<double, double>>& length_and_modulus) {
  const StiffnessOptimizationOptions options = FewIterations(6);
  const auto base = ScaledCuboid(1, 1);
  ASSERT_TRUE(base->setup) << base->error;
  const std::vector<std::string> names = {"down_ends", "outward", "random:2"};
  const std::vector<double> l2_base =
      L2Rel(*base, Eigen::VectorXd::Ones(base->mesh.num_tets()), Loads(*base, names));
  StiffnessOptimizationResult reference;
  std::string error;
  ASSERT_TRUE(OptimizeStiffness(*base->setup, options, &reference, &error)) << error;
  for (const auto& [length, modulus] : length_and_modulus) {
    SCOPED_TRACE("lengths x" + std::to_string(length) + ", E x" + std::to_string(modulus));
    const auto scaled = ScaledCuboid(length, modulus);
    ASSERT_TRUE(scaled->setup) << scaled->error;
    EXPECT_EQ(scaled->setup->num_fixed_nodes(), base->setup->num_fixed_nodes());
    const std::vector<double> l2 =
        L2Rel(*scaled, Eigen::VectorXd::Ones(scaled->mesh.num_tets()), Loads(*scaled, names));
    for (size_t j = 0; j < names.size(); ++j)
      EXPECT_NEAR(l2[j], l2_base[j], 1e-8 * l2_base[j]) << names[j];
    StiffnessOptimizationResult result;
    ASSERT_TRUE(OptimizeStiffness(*scaled->setup, options, &result, &error)) << error;
    // The training eigenvalues scale like E / L^2 (K ~ E L, W_v ~ L^3).
    const double lambda_scale = modulus / (length * length);
    ASSERT_EQ(result.training.eigenvalues.size(), reference.training.eigenvalues.size());
    EXPECT_LT((result.training.eigenvalues / lambda_scale - reference.training.eigenvalues).norm(),
              1e-6 * reference.training.eigenvalues.norm());
    EXPECT_EQ(result.summary.iterations, reference.summary.iterations);
    EXPECT_NEAR(result.summary.final_objective, reference.summary.final_objective,
                1e-7 * reference.summary.final_objective);
    EXPECT_LT((result.s - reference.s).lpNorm<Eigen::Infinity>(), 1e-6);
  }
}

TEST(Units, AsymmetryAndOptimizedScalesDoNotDependOnTheUnitsOfLengthOrModulus) {
  // tests/solver covers lengths x 1e3 and E x 1e6 on their own; here millimetres, kilometres.
  ExpectUnitInvariance({{1e-3, 1.0}, {1e3, 1.0}, {1e3, 1e6}});
}

TEST(Units, SmallLengthsWithALargeModulusGiveTheSameTrainingForcesAndScales) {
  ExpectUnitInvariance({{1e-3, 1e6}});
}

}  // namespace
}  // namespace symmat
