#include "symmat/solver/compress_training_forces.h"

#include <glog/logging.h>
#include <Eigen/Eigenvalues>

namespace symmat {

ForceCompression CompressTrainingForces(const Eigen::MatrixXd& responses, double tolerance,
                                        Eigen::MatrixXd* forces, Eigen::VectorXd* weights,
                                        Eigen::MatrixXd* left_out) {
  CHECK(tolerance >= 0 && tolerance < 1) << "tolerance " << tolerance;
  const Eigen::Index n = forces->cols();
  CHECK_EQ(responses.cols(), n);
  CHECK_EQ(weights->size(), n);
  ForceCompression info;
  info.num_before = static_cast<int>(n);
  // Y^T Y is N x N: its eigenvectors are the right singular vectors of Y.
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(responses.transpose() * responses);
  const Eigen::VectorXd share = eig.eigenvalues().reverse().cwiseMax(0.0);  // decreasing
  const double total = share.sum();
  Eigen::Index r = 0;
  double kept = 0;
  while (r < n && (tolerance == 0 || kept < (1 - tolerance) * total)) kept += share[r++];
  const Eigen::MatrixXd V = eig.eigenvectors().rowwise().reverse();
  const Eigen::MatrixXd X = (*forces) * weights->cwiseSqrt().asDiagonal();
  if (left_out != nullptr) *left_out = X * V.rightCols(n - r);
  *forces = X * V.leftCols(r);
  *weights = Eigen::VectorXd::Ones(r);
  info.num_after = static_cast<int>(r);
  info.kept_share = total > 0 ? kept / total : 1.0;
  return info;
}

}  // namespace symmat
