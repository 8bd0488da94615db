// The built-in symmetry groups: a mirror, an n-fold rotation, and the dihedral group of order 2n.
//
// All take their geometry in the mesh's own coordinates. Directions need not be unit length but
// must be non-zero (a CHECK: parse user input with ParseSymmetry(), which reports bad values as
// errors instead).
#ifndef SYMMAT_SYMMETRY_BUILTIN_GROUPS_H_
#define SYMMAT_SYMMETRY_BUILTIN_GROUPS_H_

#include <string>
#include <vector>

#include <Eigen/Core>

#include "symmat/symmetry/symmetry_group.h"

namespace symmat {

// Omega_1 (METHOD.md section 3; DomainDirection()): for a mirror the half-space n.(x - p) >= 0;
// for C_n the sector 0 <= theta <= 2 pi / n and for D_n the sector 0 <= theta <= pi / n between
// the mirror of normal m and the next one. theta is the angle about the axis a (right-handed)
// from the reference direction: a x m for D_n; for C_n the projection of e_x on the plane
// normal to a (of e_y when a is within about 25 degrees of e_x), so theta = atan2(y, x) about
// the z axis.

// The mirror about the plane through `point` with normal `normal`: {id, x -> x - 2 n n.(x - p)}.
class Reflection : public SymmetryGroup {
 public:
  Reflection(const Eigen::Vector3d& point, const Eigen::Vector3d& normal);
  std::vector<Isometry> NonIdentityElements() const override;
  std::string Name() const override;
  std::optional<Eigen::Vector3d> DomainDirection() const override { return normal_; }

 private:
  Eigen::Vector3d point_, normal_;
};

// C_n: rotations by 2 pi k / n, k = 1..n-1, about the axis through `point` along `axis`; n >= 2.
class CyclicRotation : public SymmetryGroup {
 public:
  CyclicRotation(const Eigen::Vector3d& point, const Eigen::Vector3d& axis, int n);
  std::vector<Isometry> NonIdentityElements() const override;
  std::string Name() const override;
  std::optional<Eigen::Vector3d> DomainDirection() const override;

 private:
  Eigen::Vector3d point_, axis_;
  int n_;
};

// D_n: C_n about `axis` together with the n mirrors through the axis, one of which has normal
// `mirror_normal` (perpendicular to the axis); 2n - 1 non-identity elements.
class Dihedral : public SymmetryGroup {
 public:
  Dihedral(const Eigen::Vector3d& point, const Eigen::Vector3d& axis, int n,
           const Eigen::Vector3d& mirror_normal);
  std::vector<Isometry> NonIdentityElements() const override;
  std::string Name() const override;
  std::optional<Eigen::Vector3d> DomainDirection() const override;

 private:
  Eigen::Vector3d point_, axis_, mirror_normal_;
  int n_;
};

// The isometry of a mirror about the plane through `point` with normal `normal`.
Isometry MirrorIsometry(const Eigen::Vector3d& point, const Eigen::Vector3d& normal);
// The rotation by `angle` (radians) about the axis through `point` along `axis`.
Isometry RotationIsometry(const Eigen::Vector3d& point, const Eigen::Vector3d& axis, double angle);
// The direction theta = 0 about the unit `axis` for C_n (see above).
Eigen::Vector3d AngleReference(const Eigen::Vector3d& axis);

}  // namespace symmat

#endif  // SYMMAT_SYMMETRY_BUILTIN_GROUPS_H_
