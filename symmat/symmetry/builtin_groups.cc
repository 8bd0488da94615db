#include "symmat/symmetry/builtin_groups.h"

#include <cmath>
#include <sstream>

#include <glog/logging.h>
#include <Eigen/Geometry>

namespace symmat {
namespace {

std::string Vec(const Eigen::Vector3d& v) {
  std::ostringstream s;
  s << v.x() << "," << v.y() << "," << v.z();
  return s.str();
}

Eigen::Vector3d Unit(const Eigen::Vector3d& v) {
  // stableNorm: a direction like (1e200, 0, 0) must not overflow to infinity, nor (1e-200, 0, 0)
  // underflow to zero.
  CHECK(v.allFinite() && v.stableNorm() > 0) << "direction must be finite and non-zero";
  return v / v.stableNorm();
}

}  // namespace

Isometry MirrorIsometry(const Eigen::Vector3d& point, const Eigen::Vector3d& normal) {
  const Eigen::Vector3d n = Unit(normal);
  Isometry g;
  g.T = Eigen::Matrix3d::Identity() - 2.0 * n * n.transpose();
  g.t = point - g.T * point;
  return g;
}

Isometry RotationIsometry(const Eigen::Vector3d& point, const Eigen::Vector3d& axis, double angle) {
  Isometry g;
  g.T = Eigen::AngleAxisd(angle, Unit(axis)).toRotationMatrix();
  g.t = point - g.T * point;
  return g;
}

Eigen::Vector3d AngleReference(const Eigen::Vector3d& axis) {
  const Eigen::Vector3d e =
      std::abs(axis.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  return Unit(e - axis.dot(e) * axis);
}

Reflection::Reflection(const Eigen::Vector3d& point, const Eigen::Vector3d& normal)
    : point_(point), normal_(Unit(normal)) {}

std::vector<Isometry> Reflection::NonIdentityElements() const {
  return {MirrorIsometry(point_, normal_)};
}

std::string Reflection::Name() const { return "reflection:" + Vec(point_) + ":" + Vec(normal_); }

CyclicRotation::CyclicRotation(const Eigen::Vector3d& point, const Eigen::Vector3d& axis, int n)
    : point_(point), axis_(Unit(axis)), n_(n) {
  CHECK_GE(n, 2) << "a cyclic group needs order n >= 2";
}

std::vector<Isometry> CyclicRotation::NonIdentityElements() const {
  std::vector<Isometry> elements;
  for (int k = 1; k < n_; ++k)
    elements.push_back(RotationIsometry(point_, axis_, 2 * M_PI * k / n_));
  return elements;
}

std::optional<Eigen::Vector3d> CyclicRotation::DomainDirection() const {
  // The middle of the sector 0 <= theta <= 2 pi / n.
  return Eigen::AngleAxisd(M_PI / n_, axis_) * AngleReference(axis_);
}

std::string CyclicRotation::Name() const {
  return "cyclic:" + Vec(point_) + ":" + Vec(axis_) + ":" + std::to_string(n_);
}

Dihedral::Dihedral(const Eigen::Vector3d& point, const Eigen::Vector3d& axis, int n,
                   const Eigen::Vector3d& mirror_normal)
    : point_(point), axis_(Unit(axis)), mirror_normal_(Unit(mirror_normal)), n_(n) {
  CHECK_GE(n, 2) << "a dihedral group needs order n >= 2";
  CHECK_LT(std::abs(axis_.dot(mirror_normal_)), 1e-9)
      << "mirror normal must be perpendicular to the axis";
}

std::vector<Isometry> Dihedral::NonIdentityElements() const {
  std::vector<Isometry> elements = CyclicRotation(point_, axis_, n_).NonIdentityElements();
  const Isometry mirror = MirrorIsometry(point_, mirror_normal_);
  elements.push_back(mirror);
  for (int k = 1; k < n_; ++k) elements.push_back(elements[k - 1].Compose(mirror));
  return elements;
}

std::optional<Eigen::Vector3d> Dihedral::DomainDirection() const {
  // The middle of the sector between the mirror of normal m (theta = 0 along a x m) and the next
  // mirror at theta = pi / n.
  return Eigen::AngleAxisd(M_PI / (2 * n_), axis_) * Unit(axis_.cross(mirror_normal_));
}

std::string Dihedral::Name() const {
  return "dihedral:" + Vec(point_) + ":" + Vec(axis_) + ":" + std::to_string(n_) + ":" +
         Vec(mirror_normal_);
}

}  // namespace symmat
