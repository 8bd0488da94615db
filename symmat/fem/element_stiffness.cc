#include "symmat/fem/element_stiffness.h"

#include <glog/logging.h>

#include <cmath>

#include "symmat/fem/tet_geometry.h"

namespace symmat {

Eigen::Vector2d LameParameters(double youngs_modulus, double poisson_ratio) {
  CHECK_GT(youngs_modulus, 0.0);
  CHECK_GT(poisson_ratio, -1.0);
  CHECK_LT(poisson_ratio, 0.5);
  const double E = youngs_modulus, nu = poisson_ratio;
  return Eigen::Vector2d(E * nu / ((1.0 + nu) * (1.0 - 2.0 * nu)), E / (2.0 * (1.0 + nu)));
}

Eigen::Matrix<double, 6, 6> IsotropicElasticity(double youngs_modulus, double poisson_ratio) {
  const Eigen::Vector2d lame = LameParameters(youngs_modulus, poisson_ratio);
  const double lambda = lame[0], mu = lame[1];
  Eigen::Matrix<double, 6, 6> C = Eigen::Matrix<double, 6, 6>::Zero();
  C.topLeftCorner<3, 3>().setConstant(lambda);
  C.topLeftCorner<3, 3>().diagonal().array() += 2.0 * mu;
  C.bottomRightCorner<3, 3>().diagonal().setConstant(mu);
  return C;
}

Eigen::Matrix<double, 6, 12> StrainDisplacement(const Eigen::Matrix<double, 4, 3>& X) {
  const Eigen::Matrix<double, 4, 3> G = TetShapeGradients(X);
  Eigen::Matrix<double, 6, 12> B = Eigen::Matrix<double, 6, 12>::Zero();
  for (int a = 0; a < 4; ++a) {
    const double gx = G(a, 0), gy = G(a, 1), gz = G(a, 2);
    const int c = 3 * a;
    B(0, c + 0) = gx;
    B(1, c + 1) = gy;
    B(2, c + 2) = gz;
    B(3, c + 1) = gz;  // gamma_yz = du_y/dz + du_z/dy
    B(3, c + 2) = gy;
    B(4, c + 0) = gz;  // gamma_xz
    B(4, c + 2) = gx;
    B(5, c + 0) = gy;  // gamma_xy
    B(5, c + 1) = gx;
  }
  return B;
}

Eigen::Matrix<double, 12, 12> ElementStiffness(const Eigen::Matrix<double, 4, 3>& X,
                                               double youngs_modulus, double poisson_ratio) {
  const Eigen::Vector2d lame = LameParameters(youngs_modulus, poisson_ratio);
  const double lambda = lame[0], mu = lame[1];
  const double volume = std::abs(TetVolume(X));
  const Eigen::Matrix<double, 4, 3> G = TetShapeGradients(X);
  Eigen::Matrix<double, 12, 12> K;
  for (int a = 0; a < 4; ++a) {
    for (int b = 0; b < 4; ++b) {
      const Eigen::Vector3d ga = G.row(a).transpose(), gb = G.row(b).transpose();
      K.block<3, 3>(3 * a, 3 * b) =
          volume * (lambda * ga * gb.transpose() + mu * gb * ga.transpose() +
                    mu * ga.dot(gb) * Eigen::Matrix3d::Identity());
    }
  }
  // The blocks are symmetric in exact arithmetic; make them so in floating point too.
  return 0.5 * (K + K.transpose());
}

}  // namespace symmat
