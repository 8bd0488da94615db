// The symmetry group interface: what the asymmetry operator S needs to know about a symmetry.
//
// A finite group G = {id, g_1, ..., g_m} of isometries. A group only has to list its non-identity
// elements; everything else (the group's centre, its fundamental domain, sample weights on mirror
// planes and rotation axes) is derived from that list, so a user-defined group is a few lines:
//
//   class TwoMirrors : public symmat::SymmetryGroup {
//    public:
//     std::vector<symmat::Isometry> NonIdentityElements() const override { ... 3 elements ... }
//     std::string Name() const override { return "two perpendicular mirrors"; }
//   };
//
// The built-ins are Reflection, CyclicRotation and Dihedral. Check a user group with
// ValidateSymmetryGroup() before use: every T orthogonal, the set closed under composition.
#ifndef SYMMAT_SYMMETRY_SYMMETRY_GROUP_H_
#define SYMMAT_SYMMETRY_SYMMETRY_GROUP_H_

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "symmat/symmetry/isometry.h"

namespace symmat {

class SymmetryGroup {
 public:
  virtual ~SymmetryGroup() = default;
  // The m non-identity elements g_1..g_m, each listed once.
  virtual std::vector<Isometry> NonIdentityElements() const = 0;
  // A short human-readable description, used in reports.
  virtual std::string Name() const = 0;
  // Where the fundamental domain Omega_1 lies: a direction from the group's centre into its
  // middle (FundamentalDomain puts its seed there). The built-ins follow METHOD.md section 3;
  // the default, no preference, lets FundamentalDomain pick a generic direction.
  virtual std::optional<Eigen::Vector3d> DomainDirection() const { return std::nullopt; }
};

// Checks that every T is orthogonal (|T^T T - I| <= tolerance), that no element is the identity
// and none is listed twice, and that the set with the identity is closed under composition
// (translations compared relative to `length_scale`, e.g. the mesh's bounding-box diagonal).
bool ValidateSymmetryGroup(const SymmetryGroup& group, double length_scale, std::string* error,
                           double tolerance = 1e-9);

// A point fixed by every element: the centroid of the orbit of `reference` (any point, for
// example the mesh centroid). The orbit is permuted by the group, so its centroid is invariant.
Eigen::Vector3d GroupCentre(const SymmetryGroup& group, const Eigen::Vector3d& reference);

}  // namespace symmat

#endif  // SYMMAT_SYMMETRY_SYMMETRY_GROUP_H_
