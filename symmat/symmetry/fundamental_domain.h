// The fundamental domain Omega_1 of a symmetry group, built from the group alone.
//
// Omega_1 is the Dirichlet domain of a seed point c: the points at least as close to c as to any
// image g_k(c). The images of Omega_1 under the group tile space, so every orbit has a member in
// it, and the construction works for any finite group a user defines (METHOD.md section 3: "a
// library builds them from the group"). For a reflection it is the half-space on the seed's
// side; for C_n a wedge of angle 2 pi / n; for D_n a wedge between adjacent mirrors. The seed lies
// in the group's DomainDirection() from the centre, so the built-in groups get the domains
// METHOD.md names (builtin_groups.h: n.(x - p) >= 0, 0 <= theta <= 2 pi / n); a group without
// one gets a fixed generic direction of the coordinate frame.
//
// Points on the domain's boundary (a mirror plane, a rotation axis, a seam between wedges) are
// shared with other domains. Multiplicity() counts how many orbit points are equally near: a
// sample there gets 1/multiplicity of its area, so the weights over all domains add up once.
//
// Either way the domain is tied to the coordinate frame (theta = 0 is along e_x), so a rotated
// copy of a part gets its Omega_1 on another piece of the mesh, and on an asymmetric mesh the
// measures sampled on Omega_1 depend on that piece: on cross_2k turned by 0.7 rad about
// (1, 2, 3), the l2_rel of five loads moved by 5-14%. The per-node deviation field and the *_all
// measures of the reports (every boundary node of the mesh as a sample,
// StaticSetup::all_boundary_operator()) do not.
#ifndef SYMMAT_SYMMETRY_FUNDAMENTAL_DOMAIN_H_
#define SYMMAT_SYMMETRY_FUNDAMENTAL_DOMAIN_H_

#include <vector>

#include <Eigen/Core>

#include "symmat/symmetry/symmetry_group.h"

namespace symmat {

class FundamentalDomain {
 public:
  // centre: a point fixed by the group (GroupCentre()); length_scale: the size of the mesh (its
  // bounding-box diagonal), which sets the seed's offset and the tolerance 1e-8 * length_scale.
  FundamentalDomain(const SymmetryGroup& group, const Eigen::Vector3d& centre, double length_scale);

  // 0 when x lies outside the closed domain; otherwise 1 + the number of other orbit points of
  // the seed that are as near to x as the seed itself (within the tolerance).
  int Multiplicity(const Eigen::Vector3d& x) const;
  bool Contains(const Eigen::Vector3d& x) const { return Multiplicity(x) > 0; }

  const Eigen::Vector3d& seed() const { return orbit_[0]; }

 private:
  std::vector<Eigen::Vector3d> orbit_;  // seed first, then g_k(seed)
  double tolerance_;
};

}  // namespace symmat

#endif  // SYMMAT_SYMMETRY_FUNDAMENTAL_DOMAIN_H_
