// A system test of the whole static pipeline (assembly, Dirichlet regions, nodal areas, CHOLMOD)
// against beam theory.
#include <gtest/gtest.h>

#include "symmat/fem/dof_map.h"
#include "symmat/fem/fixed_regions.h"
#include "symmat/fem/nodal_weights.h"
#include "symmat/fem/sparse_cholesky.h"
#include "symmat/fem/stiffness_assembler.h"
#include "symmat/mesh/boundary_surface.h"
#include "tests/support/test_meshes.h"

namespace symmat {
namespace {

// Box [0, L] x [0, b] x [0, h], L / h = 10, clamped at x = 0, a total downward load P on the
// x = L face spread by nodal area (a uniform traction). Euler-Bernoulli: delta = P L^3 / (3 E I),
// I = b h^3 / 12; Timoshenko adds P L / (kappa G A), kappa = 5/6, G = E / 2 for nu = 0 (0.6% here).
// nu = 0 so that the clamp causes no Poisson stiffening. The deflection is the area-weighted
// mean vertical displacement of the loaded face.
TEST(Cantilever, TipDeflectionMatchesTimoshenkoBeamTheoryWithinFivePercent) {
  const double L = 10.0, b = 1.0, h = 1.0, E = 1e4, nu = 0.0, P = 1.0;
  const TetMesh mesh = testing::MakeBoxMesh({0, 0, 0}, {L, b, h}, 100, 10, 10);

  std::vector<FixedRegion> clamp, tip;
  std::vector<bool> fixed, on_tip;
  std::string error;
  ASSERT_TRUE(ParseFixedRegions("box:-1,-1,-1,0,2,2", &clamp, &error)) << error;
  ASSERT_TRUE(SelectFixedNodes(mesh, clamp, &fixed, &error)) << error;
  ASSERT_TRUE(ParseFixedRegions("slab:10,0,0:1,0,0:0", &tip, &error)) << error;
  ASSERT_TRUE(SelectFixedNodes(mesh, tip, &on_tip, &error)) << error;

  // Nodal areas of the tip face only.
  const Eigen::MatrixX3i boundary = ExtractBoundarySurface(mesh).F;
  std::vector<Eigen::Vector3i> tip_triangles;
  for (int f = 0; f < boundary.rows(); ++f) {
    if (on_tip[boundary(f, 0)] && on_tip[boundary(f, 1)] && on_tip[boundary(f, 2)]) {
      tip_triangles.push_back(boundary.row(f));
    }
  }
  Eigen::MatrixX3i T_tip(tip_triangles.size(), 3);
  for (size_t f = 0; f < tip_triangles.size(); ++f) T_tip.row(f) = tip_triangles[f];
  const Eigen::VectorXd area = BoundaryNodeAreas(mesh, T_tip);
  ASSERT_NEAR(area.sum(), b * h, 1e-12);

  Eigen::VectorXd f = Eigen::VectorXd::Zero(3 * mesh.num_nodes());
  for (int n = 0; n < mesh.num_nodes(); ++n) f[3 * n + 2] = -P * area[n] / (b * h);

  const DofMap dofs = MakeDofMap(mesh.num_nodes(), fixed);
  const StiffnessAssembler assembler(mesh, dofs, E, nu);
  Eigen::SparseMatrix<double> K;
  assembler.Assemble(Eigen::VectorXd::Ones(mesh.num_tets()), &K);
  SparseCholesky cholesky;
  ASSERT_TRUE(cholesky.Analyze(K, &error)) << error;
  ASSERT_TRUE(cholesky.Factorize(K, &error)) << error;
  Eigen::MatrixXd u_free;
  ASSERT_TRUE(cholesky.Solve(Restrict(dofs, f), &u_free, &error)) << error;
  const Eigen::VectorXd u = Expand(dofs, u_free);

  double deflection = 0.0;
  for (int n = 0; n < mesh.num_nodes(); ++n) deflection -= area[n] * u[3 * n + 2] / (b * h);
  const double I = b * h * h * h / 12.0;
  const double euler_bernoulli = P * L * L * L / (3.0 * E * I);
  const double timoshenko = euler_bernoulli + P * L / (5.0 / 6.0 * E / 2.0 * b * h);
  RecordProperty("deflection_over_timoshenko", std::to_string(deflection / timoshenko));
  EXPECT_NEAR(deflection / timoshenko, 1.0, 0.05)
      << "deflection " << deflection << ", Euler-Bernoulli " << euler_bernoulli << ", Timoshenko "
      << timoshenko;
}

}  // namespace
}  // namespace symmat
