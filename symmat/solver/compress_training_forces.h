// Compression of the training forces to the directions that carry the asymmetry energy.
//
// The energy is a Frobenius norm, F(s) = sum_i w_i |W^{1/2} S K(s)^{-1} f_i|^2
// = |W^{1/2} S K(s)^{-1} X|_F^2 with X = F diag(sqrt(w)), so for every orthogonal V it equals
// |W^{1/2} S K(s)^{-1} (X V)|_F^2 at every s: the forces X V with unit weights are the same
// energy. Taking V from the eigenvectors of Y^T Y, Y = W^{1/2} S K(1)^{-1} X (the weighted
// responses at s = 1), sorted by eigenvalue, the columns of X V split F(1) into decreasing
// shares; keeping the leading ones up to a share 1 - tolerance drops directions that carry
// almost none of it. On our scenes F(1) sits in a few directions (one holds 99.6% on fan_2k):
// at tolerance 1e-4, 90 forces become 3-41 (the shipped and benchmark scenes), and each
// iteration's two block solves and gather shrink accordingly. What is dropped at s = 1 can grow
// at other s, so the optimizer watches it (left_out_directions.h; BUILD_NOTES.md, "Compression
// at 1e-4, the directions left out watched").
#ifndef SYMMAT_SOLVER_COMPRESS_TRAINING_FORCES_H_
#define SYMMAT_SOLVER_COMPRESS_TRAINING_FORCES_H_

#include <Eigen/Core>

namespace symmat {

struct ForceCompression {
  int num_before = 0;
  int num_after = 0;
  double kept_share = 1;  // share of F(1) the kept directions carry
  // Filled by the optimization, which watches the directions left out (left_out_directions.h):
  // how many of them it moved back into the training set, and their asymmetry at its result
  // relative to the kept forces' (F = F_kept (1 + left_out_ratio) there).
  int num_promoted = 0;
  double left_out_ratio = 0;
};

// The eigenvectors of a Gram matrix Y^T Y (the right singular vectors of Y) as the columns of *V,
// in decreasing order of their eigenvalues, which *shares gets (clamped at 0): for forces X whose
// responses are Y, column k of X V carries shares[k] of their energy |Y|_F^2.
void DirectionsByShare(const Eigen::MatrixXd& gram, Eigen::MatrixXd* V, Eigen::VectorXd* shares);

// forces: num_free by N (free dofs), weights: N positive weights, responses: Y as above (rows of
// S by N, the weights already applied). tolerance in [0, 1): 0 keeps every direction (an exact
// rotation of the training set). Replaces *forces by X V_r and *weights by r ones; left_out (if
// not null) gets the other directions X V_{N-r}, unit weights, so that the two sets together are
// the whole energy at every s.
ForceCompression CompressTrainingForces(const Eigen::MatrixXd& responses, double tolerance,
                                        Eigen::MatrixXd* forces, Eigen::VectorXd* weights,
                                        Eigen::MatrixXd* left_out = nullptr);

}  // namespace symmat

#endif  // SYMMAT_SOLVER_COMPRESS_TRAINING_FORCES_H_
