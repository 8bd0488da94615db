#include "symmat/fem/tet_geometry.h"

#include <glog/logging.h>

#include <Eigen/LU>

namespace symmat {
namespace {

// Edge matrix D = [x1 - x0, x2 - x0, x3 - x0] (edges as columns).
Eigen::Matrix3d EdgeMatrix(const Eigen::Matrix<double, 4, 3>& X) {
  Eigen::Matrix3d D;
  for (int j = 0; j < 3; ++j) D.col(j) = (X.row(j + 1) - X.row(0)).transpose();
  return D;
}

}  // namespace

double TetVolume(const Eigen::Matrix<double, 4, 3>& X) { return EdgeMatrix(X).determinant() / 6.0; }

Eigen::Matrix<double, 4, 3> TetShapeGradients(const Eigen::Matrix<double, 4, 3>& X) {
  // x = x0 + D (lambda_1, lambda_2, lambda_3)^T, so grad lambda_{j+1} is row j of D^{-1} and
  // grad lambda_0 = -(sum of the others).
  const Eigen::Matrix3d D = EdgeMatrix(X);
  const double det = D.determinant();
  CHECK_NE(det, 0.0) << "degenerate tet (zero volume)";
  const Eigen::Matrix3d D_inv = D.inverse();
  Eigen::Matrix<double, 4, 3> G;
  G.bottomRows<3>() = D_inv;
  G.row(0) = -D_inv.colwise().sum();
  return G;
}

Eigen::Matrix<double, 4, 3> TetCorners(const TetMesh& mesh, int t) {
  CHECK_GE(t, 0);
  CHECK_LT(t, mesh.num_tets());
  Eigen::Matrix<double, 4, 3> X;
  for (int i = 0; i < 4; ++i) X.row(i) = mesh.V.row(mesh.T(t, i));
  return X;
}

}  // namespace symmat
