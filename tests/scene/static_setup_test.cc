#include "symmat/scene/static_setup.h"

#include <gtest/gtest.h>

#include "symmat/fem/fixed_regions.h"
#include "symmat/symmetry/builtin_groups.h"
#include "tests/support/test_meshes.h"
#include "tests/symmetry/symmetric_meshes.h"

namespace symmat {
namespace {

::testing::AssertionResult HasText(const std::string& message, const std::string& text) {
  if (message.find(text) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "'" << message << "' does not contain '" << text << "'";
}

std::vector<FixedRegion> Regions(const std::string& spec) {
  std::vector<FixedRegion> regions;
  std::string error;
  EXPECT_TRUE(ParseFixedRegions(spec, &regions, &error)) << error;
  return regions;
}

class StaticSetupTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { mesh_ = new TetMesh(testing::ReadSceneMesh("cuboid_1k.msh")); }
  static void TearDownTestSuite() { delete mesh_; }

  std::string CreateError(const SymmetryGroup& group, const std::string& fix,
                          const MaterialParameters& material = MaterialParameters()) {
    std::string error;
    EXPECT_FALSE(StaticSetup::Create(*mesh_, group, Regions(fix), material, nullptr, &error))
        << fix;
    EXPECT_FALSE(error.empty());
    return error;
  }
  static TetMesh* mesh_;
  const Reflection mirror_{Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX()};
};

TetMesh* StaticSetupTest::mesh_ = nullptr;

TEST_F(StaticSetupTest, BuildsTheCuboidSceneWithItsOperators) {
  std::string error;
  std::vector<std::string> warnings;
  const auto setup = StaticSetup::Create(*mesh_, mirror_, Regions("slab:0,0,0:1,0,0:0.3"),
                                         MaterialParameters(), &warnings, &error);
  ASSERT_TRUE(setup) << error;
  EXPECT_GT(setup->num_fixed_nodes(), 0);
  EXPECT_EQ(setup->dofs().num_free(), 3 * (mesh_->num_nodes() - setup->num_fixed_nodes()));
  EXPECT_GT(setup->boundary_operator().num_blocks(), 0);
  EXPECT_GT(setup->volume_operator().num_blocks(), setup->boundary_operator().num_blocks());
  EXPECT_EQ(setup->node_operator().num_blocks(), mesh_->num_nodes());
  EXPECT_LT(setup->boundary_symmetry_defect(), 0.005);  // a gmsh box: the boundary is invariant
  EXPECT_NEAR(setup->tet_volumes().sum(), 4.0, 1e-9);
  EXPECT_NEAR(setup->nodal_volumes().sum(), 4.0, 1e-9);
  EXPECT_EQ(setup->FreeDofVolumes().size(), setup->dofs().num_free());
}

TEST_F(StaticSetupTest, LeavesNodesThatBelongToNoTetOutOfTheSolve) {
  TetMesh mesh = *mesh_;
  mesh.V.conservativeResize(mesh.num_nodes() + 1, Eigen::NoChange);
  mesh.V.row(mesh.num_nodes() - 1) << 1.0, 0.0, 0.0;  // inside the cuboid, in no tet
  std::string error;
  std::vector<std::string> warnings;
  const auto setup = StaticSetup::Create(mesh, mirror_, Regions("slab:0,0,0:1,0,0:0.3"),
                                         MaterialParameters(), &warnings, &error);
  ASSERT_TRUE(setup) << error;
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_TRUE(HasText(warnings[0], "1 nodes belong to no tet"));
  EXPECT_EQ(setup->dofs().num_free(), 3 * (mesh.num_nodes() - 1 - setup->num_fixed_nodes()));
  Eigen::MatrixXd u;
  ASSERT_TRUE(setup->Solve(Eigen::VectorXd::Ones(mesh.num_tets()),
                           Eigen::MatrixXd::Constant(3 * mesh.num_nodes(), 1, 1e-3), &u, &error))
      << error;
  EXPECT_TRUE(u.allFinite());
  EXPECT_EQ(u.bottomRows(3).norm(), 0.0);
}

TEST_F(StaticSetupTest, WarnsWhenTheMeshResolvesSymmetricPlacesVeryDifferently) {
  std::string error;
  std::vector<std::string> warnings;
  // Elements five times smaller for x > 0 than for x < 0.
  const TetMesh mesh = testing::TwoStructuredHalves(2, 10);
  const auto setup = StaticSetup::Create(mesh, mirror_, Regions("slab:0,0,0:1,0,0:0.3"),
                                         MaterialParameters(), &warnings, &error);
  ASSERT_TRUE(setup) << error;
  EXPECT_NEAR(setup->mesh_size_contrast().percentile95, 5.0, 1e-9);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_TRUE(HasText(warnings[0], "element sizes differ by up to 5.0x"));
  // A contrast of 3 is below StaticSetup::kLargeMeshSizeContrast: no warning.
  warnings.clear();
  const TetMesh milder = testing::TwoStructuredHalves(2, 6);
  ASSERT_TRUE(StaticSetup::Create(milder, mirror_, Regions("slab:0,0,0:1,0,0:0.3"),
                                  MaterialParameters(), &warnings, &error))
      << error;
  EXPECT_TRUE(warnings.empty());
}

TEST_F(StaticSetupTest, RejectsAFixRegionThatCatchesNoNode) {
  const std::string error = CreateError(mirror_, "box:10,10,10,11,11,11");
  EXPECT_TRUE(HasText(error, "box:10,10,10,11,11,11")) << error;
}

TEST_F(StaticSetupTest, RejectsAFixRegionThatIsNotSymmetric) {
  // A box only on the x > 0 side of the mirror.
  const std::string error = CreateError(mirror_, "box:1.5,-1,-1,2.5,1,1");
  EXPECT_TRUE(HasText(error, "not symmetric")) << error;
  // A slab off the mirror plane.
  EXPECT_TRUE(HasText(CreateError(mirror_, "slab:0.5,0,0:1,0,0:0.3"), "not symmetric"));
  // Symmetric regions as a pair are fine.
  std::string ok_error;
  EXPECT_TRUE(StaticSetup::Create(*mesh_, mirror_,
                                  Regions("box:1.5,-1,-1,2.5,1,1;box:-2.5,-1,-1,-1.5,1,1"),
                                  MaterialParameters(), nullptr, &ok_error))
      << ok_error;
}

TEST_F(StaticSetupTest, RejectsAMeshFarFromSymmetricUnderTheGivenMirror) {
  // The cuboid is 4 long; a mirror at x = 0.8 (20% of the length) maps its ends 1.6 outside.
  const Reflection offset({0.8, 0, 0}, {1, 0, 0});
  const std::string error = CreateError(offset, "slab:0.8,0,0:1,0,0:0.2");
  EXPECT_TRUE(HasText(error, "far from symmetric")) << error;
  // A tilted mirror, too.
  const Reflection tilted({0, 0, 0}, {1, 0.3, 0});
  EXPECT_TRUE(HasText(CreateError(tilted, "sphere:0,0,0:0.3"), "far from symmetric"));
}

TEST_F(StaticSetupTest, WarnsAboutAMeshThatIsSlightlyAsymmetric) {
  // A mirror 0.02 off the middle: images of the ends lie 0.04 outside, about 0.9% of the
  // bounding-box diagonal (4.24), between the 0.5% warning and the 5% error.
  const double offset = 0.02;
  const Reflection mirror({offset, 0, 0}, {1, 0, 0});
  std::string error;
  std::vector<std::string> warnings;
  const auto setup = StaticSetup::Create(*mesh_, mirror, Regions("slab:0.02,0,0:1,0,0:0.3"),
                                         MaterialParameters(), &warnings, &error);
  ASSERT_TRUE(setup) << error;
  EXPECT_GT(setup->boundary_symmetry_defect(), 0.005);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_TRUE(HasText(warnings[0], "not quite symmetric")) << warnings[0];
}

TEST_F(StaticSetupTest, RejectsBadMaterials) {
  for (const auto& [E, nu, rho] :
       std::vector<std::tuple<double, double, double>>{{1e4, 0.5, 1},
                                                       {1e4, 0.6, 1},
                                                       {1e4, -1.0, 1},
                                                       {0, 0.3, 1},
                                                       {-1e4, 0.3, 1},
                                                       {1e4, 0.3, 0},
                                                       {std::nan(""), 0.3, 1}}) {
    MaterialParameters material;
    material.youngs_modulus = E;
    material.poisson_ratio = nu;
    material.density = rho;
    const std::string error = CreateError(mirror_, "slab:0,0,0:1,0,0:0.3", material);
    EXPECT_TRUE(HasText(error, "material")) << E << " " << nu << " " << rho << ": " << error;
  }
}

TEST_F(StaticSetupTest, RejectsAGroupThatIsNotAGroup) {
  const testing::ListedGroup quarter_turn({RotationIsometry({0, 0, 0}, {1, 0, 0}, M_PI / 2)});
  EXPECT_TRUE(HasText(CreateError(quarter_turn, "slab:0,0,0:1,0,0:0.3"), "not closed"));
}

TEST_F(StaticSetupTest, SolveReportsAWrongOrIndefiniteStiffness) {
  std::string error;
  const auto setup = StaticSetup::Create(*mesh_, mirror_, Regions("slab:0,0,0:1,0,0:0.3"),
                                         MaterialParameters(), nullptr, &error);
  ASSERT_TRUE(setup) << error;
  Eigen::MatrixXd u;
  const Eigen::MatrixXd loads = Eigen::MatrixXd::Ones(3 * mesh_->num_nodes(), 1);
  EXPECT_FALSE(setup->Solve(Eigen::VectorXd::Constant(mesh_->num_tets(), -1.0), loads, &u, &error));
  EXPECT_FALSE(error.empty());
}

}  // namespace
}  // namespace symmat
