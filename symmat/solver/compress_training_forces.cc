#include "symmat/solver/compress_training_forces.h"

#include <glog/logging.h>
#include <Eigen/Eigenvalues>

namespace symmat {

void DirectionsByShare(const Eigen::MatrixXd& gram, Eigen::MatrixXd* V, Eigen::VectorXd* shares) {
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(gram);
  *shares = eig.eigenvalues().reverse().cwiseMax(0.0);
  *V = eig.eigenvectors().rowwise().reverse();
}

ForceCompression CompressTrainingForces(const Eigen::MatrixXd& responses, double tolerance,
                                        Eigen::MatrixXd* forces, Eigen::VectorXd* weights,
                                        Eigen::MatrixXd* left_out) {
  CHECK(tolerance >= 0 && tolerance < 1) << "tolerance " << tolerance;
  const Eigen::Index n = forces->cols();
  CHECK_EQ(responses.cols(), n);
  CHECK_EQ(weights->size(), n);
  ForceCompression info;
  info.num_before = static_cast<int>(n);
  Eigen::MatrixXd V;
  Eigen::VectorXd share;
  DirectionsByShare(responses.transpose() * responses, &V, &share);
  const double total = share.sum();
  Eigen::Index r = 0;
  double kept = 0;
  while (r < n && (tolerance == 0 || kept < (1 - tolerance) * total)) kept += share[r++];
  const Eigen::MatrixXd X = (*forces) * weights->cwiseSqrt().asDiagonal();
  if (left_out != nullptr) *left_out = X * V.rightCols(n - r);
  *forces = X * V.leftCols(r);
  *weights = Eigen::VectorXd::Ones(r);
  info.num_after = static_cast<int>(r);
  info.kept_share = total > 0 ? kept / total : 1.0;
  return info;
}

}  // namespace symmat
