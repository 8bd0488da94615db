// Symmetric point constraints, the paper's model of a fixed set (METHOD.md section 4).
//
// On an asymmetric mesh the nodes inside a symmetric region form an asymmetric set, and exact
// Dirichlet conditions on them are a source of asymmetry of their own. The paper instead fixes
// points together with their images: here every node in the region and each of its images
// g(x_n) under the group, interpolated in the tet that contains it (or on the nearest boundary
// triangle), so the set of constrained points is symmetric by construction. Each point p is held
// by a stiff penalty spring (the paper's springs D^T D / |D| are far too soft):
//
//   E_p(u) = kappa / 2 |sum_a w_a u_a|^2,   kappa = penalty_factor * mean diagonal of K(1),
//
// which adds kappa w_a w_b I_3 between the nodes a, b of p's tet: entries K already has.
#ifndef SYMMAT_SCENE_POINT_CONSTRAINTS_H_
#define SYMMAT_SCENE_POINT_CONSTRAINTS_H_

#include <array>
#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "symmat/fem/dof_map.h"
#include "symmat/mesh/tet_mesh.h"
#include "symmat/symmetry/point_locator.h"
#include "symmat/symmetry/symmetry_group.h"

namespace symmat {

struct PointConstraint {
  Eigen::Vector3d position;
  std::array<int, 4> nodes;  // interpolation nodes (a node itself: weight 1 on nodes[0])
  Eigen::Vector4d weights;
};

// Every node with selected[n] and its images under the group's non-identity elements.
std::vector<PointConstraint> SymmetricPointConstraints(const TetMesh& mesh,
                                                       const SymmetryGroup& group,
                                                       const std::vector<bool>& selected,
                                                       const PointLocator& locator);

// The penalty springs kappa w_a w_b on the free dofs, lower triangle (row >= col), for
// StiffnessAssembler::SetConstantTerm().
std::vector<Eigen::Triplet<double>> PenaltyEntries(const std::vector<PointConstraint>& points,
                                                   const DofMap& dofs, double kappa);

// The interpolated displacement u(p) of each point (3 by #points) for full nodal u (3 #V).
Eigen::Matrix3Xd ConstrainedDisplacements(const std::vector<PointConstraint>& points,
                                          const Eigen::VectorXd& u);

}  // namespace symmat

#endif  // SYMMAT_SCENE_POINT_CONSTRAINTS_H_
