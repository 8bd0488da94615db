#include "symmat/symmetry/asymmetry_operator.h"

#include <memory>

#include <gtest/gtest.h>

#include "symmat/fem/nodal_weights.h"
#include "symmat/mesh/boundary_surface.h"
#include "symmat/symmetry/builtin_groups.h"
#include "symmat/symmetry/fundamental_domain.h"
#include "tests/symmetry/symmetric_meshes.h"

namespace symmat {
namespace {

using testing::SymmetricNodalField;

// A mesh and the operators of both sample sets.
struct Fixture {
  TetMesh mesh;
  std::unique_ptr<SymmetryGroup> group;
  BoundarySurface boundary;
  std::unique_ptr<PointLocator> locator;

  Fixture(TetMesh m, std::unique_ptr<SymmetryGroup> g) : mesh(std::move(m)), group(std::move(g)) {
    boundary = ExtractBoundarySurface(mesh);
    locator = std::make_unique<PointLocator>(mesh, boundary.F);
  }
  AsymmetryOperator Build(SampleSet samples, bool restrict_to_domain = true) const {
    AsymmetryOperatorOptions options;
    options.samples = samples;
    options.restrict_to_domain = restrict_to_domain;
    return BuildAsymmetryOperator(mesh, boundary.F, *locator, *group, options);
  }
};

std::vector<std::unique_ptr<Fixture>> SymmetricByConstruction() {
  std::vector<std::unique_ptr<Fixture>> fixtures;
  fixtures.push_back(std::make_unique<Fixture>(
      testing::MirroredHalfBox(),
      std::make_unique<Reflection>(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX())));
  fixtures.push_back(std::make_unique<Fixture>(
      testing::RotatedQuadrantBox(),
      std::make_unique<CyclicRotation>(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), 4)));
  fixtures.push_back(std::make_unique<Fixture>(
      testing::RotatedAnnularWedge(5),
      std::make_unique<CyclicRotation>(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), 5)));
  fixtures.push_back(std::make_unique<Fixture>(
      testing::TwiceMirroredQuarterBox(), std::make_unique<testing::TwoPerpendicularMirrors>()));
  fixtures.push_back(std::make_unique<Fixture>(
      testing::TwiceMirroredQuarterBox(),
      std::make_unique<Dihedral>(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), 2,
                                 Eigen::Vector3d::UnitX())));
  return fixtures;
}

TEST(SymmetricTestMeshes, AreConformingAndMappedOntoThemselvesByTheirGroup) {
  for (const auto& f : SymmetricByConstruction()) {
    for (int t = 0; t < f->mesh.num_tets(); ++t) ASSERT_GT(testing::SignedTetVolume(f->mesh, t), 0);
    // Every node's image is a node.
    for (const Isometry& g : f->group->NonIdentityElements()) {
      for (int n = 0; n < f->mesh.num_nodes(); ++n) {
        const Eigen::Vector3d y = g.Apply(f->mesh.V.row(n).transpose());
        const double d = (f->mesh.V.rowwise() - y.transpose()).rowwise().norm().minCoeff();
        ASSERT_LT(d, 1e-12) << f->group->Name() << " node " << n;
      }
    }
    // Symmetric nodal measures.
    const Eigen::VectorXd area = BoundaryNodeAreas(f->mesh, f->boundary.F);
    const Eigen::VectorXd volume = NodalVolumes(f->mesh);
    for (const Isometry& g : f->group->NonIdentityElements()) {
      for (int n = 0; n < f->mesh.num_nodes(); ++n) {
        const Eigen::Vector3d y = g.Apply(f->mesh.V.row(n).transpose());
        int image = 0;
        (f->mesh.V.rowwise() - y.transpose()).rowwise().norm().minCoeff(&image);
        EXPECT_NEAR(area[image], area[n], 1e-12);
        EXPECT_NEAR(volume[image], volume[n], 1e-12);
      }
    }
  }
  // Conforming seams: as many boundary faces as a structured box (or annulus) of the same
  // cell counts, so no face of a seam is left unmatched.
  const auto fixtures = SymmetricByConstruction();
  EXPECT_EQ(fixtures[0]->boundary.F.rows(), 2 * 2 * (8 * 2 + 8 * 2 + 2 * 2));
  EXPECT_EQ(fixtures[1]->boundary.F.rows(), 2 * 2 * (6 * 6 + 6 * 2 + 6 * 2));
  EXPECT_EQ(fixtures[2]->boundary.F.rows(), 2 * 2 * (15 * 2 + 15 * 4));
  EXPECT_EQ(fixtures[3]->boundary.F.rows(), 2 * 2 * (8 * 4 + 8 * 2 + 4 * 2));
}

TEST(AsymmetryOperator, VanishesOnSymmetricFieldsOfMeshesSymmetricByConstruction) {
  for (const auto& f : SymmetricByConstruction()) {
    for (SampleSet samples : {SampleSet::kBoundaryNodes, SampleSet::kAllNodes}) {
      const AsymmetryOperator op = f->Build(samples);
      ASSERT_GT(op.num_blocks(), 0);
      EXPECT_EQ(op.num_outside_images, 0) << f->group->Name();
      for (unsigned seed = 1; seed <= 3; ++seed) {
        const Eigen::VectorXd z = SymmetricNodalField(f->mesh, *f->group, seed);
        EXPECT_LT((op.S * z).norm() / z.norm(), 1e-10) << f->group->Name();
      }
    }
  }
}

TEST(AsymmetryOperator, IsClearlyNonZeroOnFieldsWithoutASymmetricPart) {
  for (const auto& f : SymmetricByConstruction()) {
    for (SampleSet samples : {SampleSet::kBoundaryNodes, SampleSet::kAllNodes}) {
      const AsymmetryOperator op = f->Build(samples);
      for (unsigned seed = 1; seed <= 3; ++seed) {
        const Eigen::VectorXd z =
            SymmetricNodalField(f->mesh, *f->group, seed, /*symmetric_part=*/false);
        EXPECT_GT((op.S * z).norm() / z.norm(), 0.1) << f->group->Name();
      }
    }
  }
}

TEST(AsymmetryOperator, MeasuresASmallButNonZeroAsymmetryOfASmoothSymmetricFieldOnAGmshMesh) {
  const Fixture f(testing::ReadSceneMesh("cuboid_1k.msh"),
                  std::make_unique<Reflection>(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX()));
  for (SampleSet samples : {SampleSet::kBoundaryNodes, SampleSet::kAllNodes}) {
    const AsymmetryOperator op = f.Build(samples);
    for (unsigned seed = 1; seed <= 3; ++seed) {
      const Eigen::VectorXd z = SymmetricNodalField(f.mesh, *f.group, seed);
      const double ratio = (op.S * z).norm() / z.norm();
      EXPECT_GT(ratio, 1e-6);
      EXPECT_LT(ratio, 0.05);
      // Much smaller than for a field without a symmetric part.
      const Eigen::VectorXd a = SymmetricNodalField(f.mesh, *f.group, seed, false);
      EXPECT_LT(ratio, 0.1 * (op.S * a).norm() / a.norm());
    }
  }
}

TEST(AsymmetryOperator, StacksOneBlockPerSampleAndNonIdentityElement) {
  for (const auto& f : SymmetricByConstruction()) {
    const int m = static_cast<int>(f->group->NonIdentityElements().size());
    for (SampleSet samples : {SampleSet::kBoundaryNodes, SampleSet::kAllNodes}) {
      const AsymmetryOperator op = f->Build(samples);
      EXPECT_EQ(op.num_group_elements, m);
      EXPECT_EQ(op.num_blocks(), m * static_cast<int>(op.sample_nodes.size())) << f->group->Name();
      EXPECT_EQ(op.S.rows(), 3 * op.num_blocks());
      EXPECT_EQ(op.S.cols(), 3 * f->mesh.num_nodes());
      EXPECT_EQ(op.row_weights.size(), op.S.rows());
      // Every element appears once per sample.
      std::vector<int> per_element(m, 0);
      for (int b = 0; b < op.num_blocks(); ++b) ++per_element[op.block_element[b]];
      for (int k = 0; k < m; ++k)
        EXPECT_EQ(per_element[k], static_cast<int>(op.sample_nodes.size()));
    }
  }
}

TEST(AsymmetryOperator, SamplesEveryNodeOnceWhenNotRestrictedToTheDomain) {
  const auto fixtures = SymmetricByConstruction();
  const Fixture& f = *fixtures[2];  // C5
  const AsymmetryOperator op = f.Build(SampleSet::kAllNodes, /*restrict_to_domain=*/false);
  EXPECT_EQ(static_cast<int>(op.sample_nodes.size()), f.mesh.num_nodes());
  EXPECT_EQ(op.num_blocks(), 4 * f.mesh.num_nodes());
  const Eigen::VectorXd z = SymmetricNodalField(f.mesh, *f.group, 9);
  EXPECT_LT((op.S * z).norm() / z.norm(), 1e-10);
}

TEST(AsymmetryOperator, FixedPointBlocksOnTheMirrorPlaneMeasureExactlyTheNormalComponent) {
  const Fixture f(testing::MirroredHalfBox(),
                  std::make_unique<Reflection>(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX()));
  const AsymmetryOperator op = f.Build(SampleSet::kAllNodes);
  const Eigen::VectorXd volume = NodalVolumes(f.mesh);
  int on_plane = 0;
  for (int n = 0; n < f.mesh.num_nodes(); ++n) on_plane += std::abs(f.mesh.V(n, 0)) < 1e-12;
  ASSERT_GT(on_plane, 0);
  EXPECT_EQ(op.num_fixed_point_blocks, on_plane);
  int checked = 0;
  for (int b = 0; b < op.num_blocks(); ++b) {
    const int n = op.block_node[b];
    if (std::abs(f.mesh.V(n, 0)) >= 1e-12) continue;
    ++checked;
    // The block of a plane node touches only that node: rows (T - I) = diag(-2, 0, 0).
    const Eigen::MatrixXd block = Eigen::MatrixXd(op.S).middleRows(3 * b, 3);
    Eigen::MatrixXd expected = Eigen::MatrixXd::Zero(3, op.S.cols());
    expected(0, 3 * n) = -2.0;
    EXPECT_LT((block - expected).norm(), 1e-15) << "node " << n;
    // Half the node's volume: the other half belongs to the mirror domain.
    EXPECT_NEAR(op.row_weights[3 * b], 0.5 * volume[n], 1e-15);
  }
  EXPECT_EQ(checked, on_plane);
}

TEST(AsymmetryOperator, FixedPointBlocksOnARotationAxisMeasureTheOffAxisComponents) {
  const Fixture f(
      testing::RotatedQuadrantBox(),
      std::make_unique<CyclicRotation>(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), 4));
  const AsymmetryOperator op = f.Build(SampleSet::kAllNodes);
  const Eigen::VectorXd volume = NodalVolumes(f.mesh);
  int on_axis = 0;
  for (int n = 0; n < f.mesh.num_nodes(); ++n) on_axis += f.mesh.V.row(n).head<2>().norm() < 1e-12;
  ASSERT_GT(on_axis, 0);
  EXPECT_EQ(op.num_fixed_point_blocks, 3 * on_axis);  // every element fixes an axis node
  const Eigen::MatrixXd S = op.S;
  for (int b = 0; b < op.num_blocks(); ++b) {
    const int n = op.block_node[b];
    if (f.mesh.V.row(n).head<2>().norm() >= 1e-12) continue;
    Eigen::VectorXd z = Eigen::VectorXd::Zero(S.cols());
    z.segment<3>(3 * n) << 0, 0, 1;  // along the axis: no asymmetry
    EXPECT_LT((S.middleRows(3 * b, 3) * z).norm(), 1e-15);
    z.segment<3>(3 * n) << 1, 0, 0;
    EXPECT_GT((S.middleRows(3 * b, 3) * z).norm(), 1.0);
    EXPECT_NEAR(op.row_weights[3 * b], volume[n] / 4, 1e-15);
  }
}

TEST(AsymmetryOperator, SampleWeightsTimesTheGroupOrderAddUpToTheWholeMeasure) {
  for (const auto& f : SymmetricByConstruction()) {
    const double order = 1.0 + f->group->NonIdentityElements().size();
    const double volume = TetVolumes(f->mesh).sum();
    const double area = BoundaryNodeAreas(f->mesh, f->boundary.F).sum();
    EXPECT_NEAR(f->Build(SampleSet::kAllNodes).sample_weights.sum() * order, volume, 1e-12 * volume)
        << f->group->Name();
    EXPECT_NEAR(f->Build(SampleSet::kBoundaryNodes).sample_weights.sum() * order, area,
                1e-12 * area)
        << f->group->Name();
  }
  // On an asymmetric mesh, approximately.
  const Fixture f(testing::ReadSceneMesh("cuboid_1k.msh"),
                  std::make_unique<Reflection>(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX()));
  const double volume = TetVolumes(f.mesh).sum();
  const double area = BoundaryNodeAreas(f.mesh, f.boundary.F).sum();
  EXPECT_NEAR(f.Build(SampleSet::kAllNodes).sample_weights.sum() * 2, volume, 0.05 * volume);
  EXPECT_NEAR(f.Build(SampleSet::kBoundaryNodes).sample_weights.sum() * 2, area, 0.05 * area);
  EXPECT_NEAR(volume, 4.0, 1e-9);
  EXPECT_NEAR(area, 2 * (4 + 4 + 1), 1e-9);
}

TEST(AsymmetryOperator, SamplesOnlyNodesOfTheFundamentalDomain) {
  for (const auto& f : SymmetricByConstruction()) {
    const AsymmetryOperator op = f->Build(SampleSet::kAllNodes);
    const Eigen::Vector3d lo = f->mesh.V.colwise().minCoeff(), hi = f->mesh.V.colwise().maxCoeff();
    const FundamentalDomain domain(*f->group, GroupCentre(*f->group, 0.5 * (lo + hi)),
                                   (hi - lo).norm());
    int in_domain = 0;
    for (int n = 0; n < f->mesh.num_nodes(); ++n)
      in_domain += domain.Contains(f->mesh.V.row(n).transpose());
    EXPECT_EQ(static_cast<int>(op.sample_nodes.size()), in_domain);
    for (int n : op.sample_nodes) EXPECT_TRUE(domain.Contains(f->mesh.V.row(n).transpose()));
  }
}

TEST(AsymmetryOperator, InterpolatesImagesOutsideTheMeshOnTheNearestBoundaryPoint) {
  // A box that is not symmetric about x = 0: [-1, 1.2]. Images of nodes near x = 1.2 land
  // outside the mesh.
  const Fixture f(testing::MakeBoxMesh({-1, 0, 0}, {1.2, 0.5, 0.5}, 11, 2, 2),
                  std::make_unique<Reflection>(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX()));
  const AsymmetryOperator op = f.Build(SampleSet::kBoundaryNodes);
  EXPECT_GT(op.num_outside_images, 0);
  EXPECT_NEAR(op.max_outside_distance, 0.2, 1e-9);
}

}  // namespace
}  // namespace symmat
