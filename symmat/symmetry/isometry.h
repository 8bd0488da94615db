// An isometry g(x) = T x + t of R^3 with T orthogonal: one element of a symmetry group.
//
// A vector field z is symmetric under g when T z(x) = z(g(x)) (METHOD.md section 2); displacements,
// accelerations and forces all transform this way, so T alone acts on vectors and (T, t) on points.
#ifndef SYMMAT_SYMMETRY_ISOMETRY_H_
#define SYMMAT_SYMMETRY_ISOMETRY_H_

#include <Eigen/Core>

namespace symmat {

struct Isometry {
  Eigen::Matrix3d T = Eigen::Matrix3d::Identity();
  Eigen::Vector3d t = Eigen::Vector3d::Zero();

  // g(x) for a point.
  Eigen::Vector3d Apply(const Eigen::Vector3d& x) const { return T * x + t; }
  // g^{-1}(y) = T^T (y - t), exact for orthogonal T.
  Eigen::Vector3d ApplyInverse(const Eigen::Vector3d& y) const { return T.transpose() * (y - t); }
  // The composition (this o other)(x) = this(other(x)).
  Isometry Compose(const Isometry& other) const { return {T * other.T, T * other.t + t}; }
  Isometry Inverse() const { return {T.transpose(), -T.transpose() * t}; }
};

}  // namespace symmat

#endif  // SYMMAT_SYMMETRY_ISOMETRY_H_
