// The resultant of a discrete load, its net force and net moment about a point the group fixes,
// and how far it is from symmetric.
//
// A symmetric density has a symmetric resultant (T F = F and det(T) T M = M for every element;
// the moment is a pseudovector), but its nodal forces on an asymmetric mesh need not: the two
// hands of a figure meshed at different sizes receive pulls that differ by several percent
// (BUILD_NOTES.md, "Scenes added untuned", session 11). That part of the load drives the whole
// part's motion on its supports asymmetrically, whatever the mesh. symmat_eval reports it per
// load, and the asymmetry of the answer once it is removed.
#ifndef SYMMAT_SYMMETRY_LOAD_RESULTANT_H_
#define SYMMAT_SYMMETRY_LOAD_RESULTANT_H_

#include <Eigen/Core>

#include "symmat/mesh/tet_mesh.h"
#include "symmat/symmetry/symmetry_group.h"

namespace symmat {

struct LoadResultant {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();  // about the centre it was taken about
};

// Net force and moment about `centre` of nodal forces f (3 #V).
LoadResultant ComputeResultant(const TetMesh& mesh, const Eigen::VectorXd& f,
                               const Eigen::Vector3d& centre);

// The group average about a point the group fixes, the identity included:
// F_s = mean_g T_g F, M_s = mean_g det(T_g) T_g M.
LoadResultant SymmetrizeResultant(const SymmetryGroup& group, const LoadResultant& r);

// The asymmetric part of f's resultant about the group centre, relative to the largest the load
// could have: |F - F_s| / sum_n |f_n| and |M - M_s| / sum_n |x_n - c| |f_n| (0 for f = 0).
struct ResultantAsymmetry {
  double force = 0;
  double moment = 0;
};
ResultantAsymmetry MeasureResultantAsymmetry(const TetMesh& mesh, const SymmetryGroup& group,
                                             const Eigen::VectorXd& f);

// Adds to each column f of `loads` (3 #V by L) the correction w_n (a + omega x (x_n - c)),
// w_n = |f_n| so that it stays where the load acts, whose six parameters make the resultant about
// the group centre c its symmetric part. A column whose support cannot carry all six (a load on
// one node or along one line) gets the least-squares correction of smallest norm.
void BalanceResultants(const TetMesh& mesh, const SymmetryGroup& group, Eigen::MatrixXd* loads);

}  // namespace symmat

#endif  // SYMMAT_SYMMETRY_LOAD_RESULTANT_H_
