#include "symmat/scene/point_constraints.h"

#include <gtest/gtest.h>

#include "symmat/scene/static_setup.h"
#include "symmat/symmetry/symmetric_loads.h"
#include "tests/scene/cuboid_scene.h"

namespace symmat {
namespace {

// The cuboid held on its slab exactly (Dirichlet) and by the point-pair constraints.
struct PointPairCuboid {
  testing::CuboidScene dirichlet_scene, pairs_scene{ConstraintModel::kPointPairs};
  const TetMesh& mesh = dirichlet_scene.mesh;
  const Reflection& mirror = dirichlet_scene.mirror;
  const StaticSetup* dirichlet = dirichlet_scene.setup.get();
  const StaticSetup* pairs = pairs_scene.setup.get();
};

TEST(PointConstraints, AreTheRegionsNodesAndTheirImagesWithEveryNodeFree) {
  PointPairCuboid c;
  ASSERT_TRUE(c.dirichlet && c.pairs);
  EXPECT_EQ(c.pairs->constraints(), ConstraintModel::kPointPairs);
  EXPECT_EQ(c.pairs->num_fixed_nodes(), 0);
  EXPECT_EQ(c.pairs->dofs().num_free(), 3 * c.mesh.num_nodes());
  const std::vector<PointConstraint>& points = c.pairs->constraint_points();
  ASSERT_EQ(points.size(), 2u * c.dirichlet->num_fixed_nodes());
  // The set is symmetric: the mirror image of every point is a point of the set.
  for (const PointConstraint& p : points) {
    const Eigen::Vector3d image = c.mirror.NonIdentityElements()[0].Apply(p.position);
    double nearest = 1e300;
    for (const PointConstraint& q : points)
      nearest = std::min(nearest, (q.position - image).norm());
    EXPECT_LT(nearest, 1e-12);
    // Interpolation weights reproduce the position (inside the mesh: a partition of unity).
    Eigen::Vector3d x = Eigen::Vector3d::Zero();
    for (int a = 0; a < 4; ++a) x += p.weights[a] * c.mesh.V.row(p.nodes[a]).transpose();
    EXPECT_LT((x - p.position).norm(), 1e-9);
  }
}

TEST(PointConstraints, HoldTheirPointsStillUnderALoad) {
  PointPairCuboid c;
  ASSERT_TRUE(c.pairs);
  SymmetricLoad load;
  std::string error;
  ASSERT_TRUE(MakeSymmetricLoad("down_ends", c.mesh, c.mirror, &load, &error)) << error;
  const Eigen::VectorXd f = DiscretizeLoad(c.mesh, load.density, c.pairs->nodal_volumes());
  Eigen::MatrixXd u;
  ASSERT_TRUE(c.pairs->Solve(Eigen::VectorXd::Ones(c.mesh.num_tets()), f, &u, &error)) << error;
  const double largest = u.reshaped(3, c.mesh.num_nodes()).colwise().norm().maxCoeff();
  ASSERT_GT(largest, 0);
  const Eigen::Matrix3Xd at_points =
      ConstrainedDisplacements(c.pairs->constraint_points(), u.col(0));
  EXPECT_LT(at_points.colwise().norm().maxCoeff(), 1e-3 * largest);
  // And the same load moves the free ends as much as with exact Dirichlet (within a factor 2).
  Eigen::MatrixXd u_dirichlet;
  ASSERT_TRUE(c.dirichlet->Solve(Eigen::VectorXd::Ones(c.mesh.num_tets()), f, &u_dirichlet, &error))
      << error;
  const double largest_dirichlet =
      u_dirichlet.reshaped(3, c.mesh.num_nodes()).colwise().norm().maxCoeff();
  EXPECT_GT(largest, 0.5 * largest_dirichlet);
  EXPECT_LT(largest, 2.0 * largest_dirichlet);
}

TEST(PointConstraints, PenaltyEntriesAreTheSpringsOfEachPoint) {
  // One point inside a tet, weights w: kappa w_a w_b on every coordinate, lower triangle only.
  const DofMap dofs = MakeDofMap(4, std::vector<bool>(4, false));
  const PointConstraint p{
      Eigen::Vector3d::Zero(), {{0, 1, 2, 3}}, Eigen::Vector4d(0.1, 0.2, 0.3, 0.4)};
  const std::vector<Eigen::Triplet<double>> entries = PenaltyEntries({p}, dofs, 2.0);
  Eigen::SparseMatrix<double> K(12, 12);
  K.setFromTriplets(entries.begin(), entries.end());
  for (const Eigen::Triplet<double>& t : entries) EXPECT_GE(t.row(), t.col());
  const Eigen::SparseMatrix<double> symmetric = K.selfadjointView<Eigen::Lower>();
  const Eigen::MatrixXd full(symmetric);
  for (int a = 0; a < 4; ++a)
    for (int b = 0; b < 4; ++b)
      for (int c = 0; c < 3; ++c)
        for (int d = 0; d < 3; ++d) {
          const double expected = c == d ? 2.0 * p.weights[a] * p.weights[b] : 0.0;
          EXPECT_NEAR(full(3 * a + c, 3 * b + d), expected, 1e-15);
        }
}

}  // namespace
}  // namespace symmat
