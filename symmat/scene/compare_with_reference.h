// How an answer on a mesh compares with a reference answer of the same scene on another mesh of
// the same part (a finer one, or an exactly symmetric one: a mirrored half or rotated sector).
//
//   I u_ref          the reference displacement interpolated at the nodes of the mesh (linear in
//                    the reference tet that contains a node, on the nearest reference boundary
//                    triangle for a node outside the reference mesh)
//   floor            the asymmetry of I u_ref measured on the mesh exactly as an answer is
//                    measured (METHOD.md section 8): what the measurement reports for the right,
//                    symmetric answer, from the linear interpolation at the images g_k(x_i)
//                    (METHOD.md section 3) alone. An answer far below it is symmetric at the
//                    samples but no longer the right answer.
//   relative_error   |u - I u_ref| / |I u_ref|, nodal vectors weighted by the nodal volumes
//   best_scale       the c that minimizes |c u - I u_ref|, and relative_error_scaled that minimum
//                    over |I u_ref|: how much of the error one factor on E (u ~ 1/E) would remove
#ifndef SYMMAT_SCENE_COMPARE_WITH_REFERENCE_H_
#define SYMMAT_SCENE_COMPARE_WITH_REFERENCE_H_

#include <Eigen/Core>

#include "symmat/mesh/tet_mesh.h"
#include "symmat/scene/static_setup.h"
#include "symmat/symmetry/asymmetry_metrics.h"
#include "symmat/symmetry/point_locator.h"

namespace symmat {

struct ReferenceComparison {
  AsymmetryMetrics floor;      // on the boundary nodes of Omega_1 (the reported l2_rel's samples)
  AsymmetryMetrics floor_all;  // on every boundary node of the mesh (the *_all samples)
  double relative_error = 0;
  double best_scale = 1;
  double relative_error_scaled = 0;
  double largest_distance = 0;  // of a node outside the reference mesh, 0 when all are inside
};

// The nodal fields reference_fields (3 #V_ref by L, node-major columns) of the mesh behind
// reference_locator, interpolated at the nodes of mesh (each node located once for all columns).
// Returns 3 #V by L; *largest_distance (may be null) receives the largest distance of a node of
// mesh from the reference mesh.
Eigen::MatrixXd InterpolateAtNodes(const PointLocator& reference_locator,
                                   const Eigen::MatrixXd& reference_fields, const TetMesh& mesh,
                                   double* largest_distance = nullptr);

// u: the answer on setup's mesh (3 #V); reference: the reference answer interpolated at its
// nodes (InterpolateAtNodes). largest_distance is copied into the result.
ReferenceComparison CompareWithReference(const StaticSetup& setup, const Eigen::VectorXd& u,
                                         const Eigen::VectorXd& reference,
                                         double largest_distance = 0);

}  // namespace symmat

#endif  // SYMMAT_SCENE_COMPARE_WITH_REFERENCE_H_
