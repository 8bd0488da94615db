// The asymmetry operator S of METHOD.md section 3 (paper eqs. 7 and 20-22).
//
// For every sample node x_i of the fundamental domain and every non-identity group element g_k,
// one 3-row block of S measures T_k z(x_i) - z(g_k(x_i)), where z(g_k(x_i)) is interpolated in
// the tet that contains the image (or on the nearest boundary triangle when the image falls
// outside the mesh). Blocks of all elements are stacked, so A(z) = |W^{1/2} S z|^2 sums the
// energies of the elements and Ker(S) is the intersection of their kernels.
//
// Samples on a mirror plane or a rotation axis: when g_k(x_i) = x_i (within 1e-8 of the mesh
// size) the block uses the node itself, (T_k - I) z(x_i), an exact row that says "the normal
// component (mirror) or the off-axis components (rotation) vanish", as they do for a symmetric
// field. Such samples are shared by several domains and get 1/multiplicity of their weight
// (FundamentalDomain::Multiplicity), so the weights of all domains add up to the whole measure.
#ifndef SYMMAT_SYMMETRY_ASYMMETRY_OPERATOR_H_
#define SYMMAT_SYMMETRY_ASYMMETRY_OPERATOR_H_

#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "symmat/mesh/tet_mesh.h"
#include "symmat/symmetry/point_locator.h"
#include "symmat/symmetry/symmetry_group.h"

namespace symmat {

enum class SampleSet {
  kBoundaryNodes,  // the paper: boundary nodes of Omega_1, weights = dual boundary areas
  kAllNodes,       // every node of Omega_1, weights = nodal volumes
};

struct AsymmetryOperatorOptions {
  SampleSet samples = SampleSet::kAllNodes;
  // False: sample every node of the mesh, not only Omega_1 (per-node deviation for output).
  bool restrict_to_domain = true;
};

struct AsymmetryOperator {
  // (3 * #blocks) by (3 * #V); block b covers rows 3b..3b+2.
  Eigen::SparseMatrix<double> S;
  // Per row, the weight w_i of the block's sample (W of A(z) = |W^{1/2} S z|^2).
  Eigen::VectorXd row_weights;
  // Per block: the sample node and the group element index k (0-based into NonIdentityElements).
  std::vector<int> block_node;
  std::vector<int> block_element;
  // Per sample node (each listed once): its node index and weight.
  std::vector<int> sample_nodes;
  Eigen::VectorXd sample_weights;
  int num_group_elements = 0;
  int num_fixed_point_blocks = 0;   // blocks of samples fixed by their element
  int num_outside_images = 0;       // images that fell outside the mesh
  double max_outside_distance = 0;  // the farthest of those from the mesh

  int num_blocks() const { return static_cast<int>(block_node.size()); }
};

// boundary_triangles: the mesh's boundary faces (for sample weights and for images outside).
AsymmetryOperator BuildAsymmetryOperator(const TetMesh& mesh,
                                         const Eigen::MatrixX3i& boundary_triangles,
                                         const PointLocator& locator, const SymmetryGroup& group,
                                         const AsymmetryOperatorOptions& options = {});

}  // namespace symmat

#endif  // SYMMAT_SYMMETRY_ASYMMETRY_OPERATOR_H_
