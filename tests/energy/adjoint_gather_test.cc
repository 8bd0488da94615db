#include "symmat/energy/adjoint_gather.h"

#include <algorithm>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "symmat/fem/dof_map.h"
#include "symmat/fem/stiffness_assembler.h"
#include "tests/support/test_meshes.h"

namespace symmat {
namespace {

// The node-pair form must give sum_i lambda_{i,e}^T K_e u_{i,e} exactly as the 12x12 element
// matrix does, on a jittered box (tets of every shape) with fixed nodes, each tet's corners
// shuffled so that both orientations and every order of a pair's nodes occur.
TEST(AdjointGather, EqualsTheElementMatrixFormWithFixedNodes) {
  TetMesh mesh =
      testing::MakeBoxMesh(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(2, 1, 0.5), 4, 3, 2);
  testing::JitterNodes(&mesh, 0.1, 3);
  std::mt19937 rng(7);
  for (int e = 0; e < mesh.num_tets(); ++e) {
    Eigen::RowVector4i corners = mesh.T.row(e);
    std::shuffle(corners.data(), corners.data() + 4, rng);
    mesh.T.row(e) = corners;
  }
  std::vector<bool> fixed(mesh.num_nodes(), false);
  for (int n = 0; n < mesh.num_nodes(); ++n) fixed[n] = mesh.V(n, 0) < 0.3;
  const DofMap dofs = MakeDofMap(mesh.num_nodes(), fixed);
  const StiffnessAssembler assembler(mesh, dofs, 210.0, 0.3);
  AdjointGather gather(mesh, assembler);
  const int N = 5;
  const Eigen::MatrixXd U = Eigen::MatrixXd::Random(dofs.num_free(), N);
  const Eigen::MatrixXd L = Eigen::MatrixXd::Random(dofs.num_free(), N);
  Eigen::VectorXd g;
  gather.Gather(U.transpose(), L.transpose(), &g);
  ASSERT_EQ(g.size(), mesh.num_tets());
  const Eigen::MatrixXd U_full = ExpandRows(dofs, U), L_full = ExpandRows(dofs, L);
  int elements_with_fixed_nodes = 0;
  for (int e = 0; e < mesh.num_tets(); ++e) {
    Eigen::Matrix<double, 12, Eigen::Dynamic> Ue(12, N), Le(12, N);
    bool touches_fixed = false;
    for (int a = 0; a < 4; ++a) {
      Ue.middleRows<3>(3 * a) = U_full.middleRows<3>(3 * mesh.T(e, a));
      Le.middleRows<3>(3 * a) = L_full.middleRows<3>(3 * mesh.T(e, a));
      touches_fixed |= fixed[mesh.T(e, a)];
    }
    elements_with_fixed_nodes += touches_fixed;
    const double expected = (Le.transpose() * assembler.element_stiffness(e) * Ue).trace();
    EXPECT_NEAR(g[e], expected,
                1e-11 * assembler.element_stiffness(e).norm() * Ue.norm() * Le.norm())
        << "tet " << e;
  }
  EXPECT_GT(elements_with_fixed_nodes, 0);
}

// One tet has 4 nodes and 6 edges: 10 pairs; fixing a node leaves 3 nodes and 3 edges.
TEST(AdjointGather, FormsOneQPerFreeNodeAndFreeEdge) {
  TetMesh tet;
  tet.V = Eigen::MatrixX3d(4, 3);
  tet.V << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1;
  tet.T = Eigen::MatrixX4i(1, 4);
  tet.T << 2, 0, 3, 1;
  const DofMap all_free = MakeDofMap(4, std::vector<bool>(4, false));
  EXPECT_EQ(AdjointGather(tet, StiffnessAssembler(tet, all_free, 1.0, 0.3)).num_node_pairs(), 10);
  const DofMap one_fixed = MakeDofMap(4, {false, false, true, false});
  EXPECT_EQ(AdjointGather(tet, StiffnessAssembler(tet, one_fixed, 1.0, 0.3)).num_node_pairs(), 6);
}

}  // namespace
}  // namespace symmat
