// Symmetric loads: continuous body-force densities b(x) with b(g(x)) = T b(x) for every group
// element, discretized consistently as nodal forces f_n = b(x_n) V_n with the lumped nodal volume,
// and tractions t(x) on the boundary, discretized as t(x_n) A_n with the lumped boundary area
// (METHOD.md section 8: equal forces on unequal nodes would be a physically asymmetric load).
//
// Named loads (the paper's, section 5):
//   gravity    b = -e_z everywhere (symmetric when every T fixes e_z)
//   down_ends  -e_z on the ends or tips: the part of the shape farthest from the mirror plane or
//              rotation axis (a smooth ramp over the outer quarter of that distance)
//   outward    away from the plane or axis, on the ends
//   spin       about the rotation axis, on the ends (rotation groups only)
//   down_ends:P, outward:P, spin:P   the same over the outer P percent of the distance (P in
//              1..100; the plain names are P = 25)
//   random:S   (1/|G|) sum_g T_g phi(g^{-1} x) for a random quadratic polynomial phi, seed S
//   surface:S  the same density as random:S, as a traction (per unit area) on the boundary
//   field:S    a random smooth field: a Gaussian random field of correlation length 0.5 half
//              bounding-box diagonals (32 random Fourier features), seed S, symmetrized
//   bump:S     a Gaussian bump (width 0.2 of the half bounding-box diagonal) at a random node,
//              radial, axial or tangential by S modulo 3, symmetrized
//   tip:S      the same with width 0.1, centred in the outer quarter of the distance from the
//              plane or axis (a load on a tip)
//   band:K     K in 0..8: a Gaussian band of the distance d from the plane or axis, centred at
//              d / d_max = (1 + 2 floor(K / 3)) / 6 with width 1/6, radial, axial or tangential by
//              K modulo 3 (stretch, bending and shear of the inner, middle and outer parts)
// random, surface, field, bump, tip and band are symmetrized, (1/|G|) sum_g T_g phi(g^{-1} x),
// so symmetric under any closed group. gravity, down_ends, outward and spin are checked at every
// mesh node; one that is not symmetric under the group (gravity along a mirror normal, spin with
// a mirror) is an error naming the load.
#ifndef SYMMAT_SYMMETRY_SYMMETRIC_LOADS_H_
#define SYMMAT_SYMMETRY_SYMMETRIC_LOADS_H_

#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "symmat/mesh/tet_mesh.h"
#include "symmat/symmetry/symmetry_group.h"

namespace symmat {

using LoadDensity = std::function<Eigen::Vector3d(const Eigen::Vector3d&)>;

// What a load's density is per: unit volume (a body force) or unit boundary area (a traction).
enum class LoadMeasure { kVolume, kBoundaryArea };

struct SymmetricLoad {
  std::string name;
  LoadDensity density;  // force per unit volume, or per unit area for a traction
  LoadMeasure measure = LoadMeasure::kVolume;
};

// The named loads that are symmetric under `group` on `mesh` ("all" expands to these).
std::vector<std::string> SymmetricLoadNames(const TetMesh& mesh, const SymmetryGroup& group);

// The families whose loads are named FAMILY:SEED, each seed one load of the family: random,
// surface, field, bump and tip.
const std::vector<std::string>& SeededLoadFamilies();
// True when family is one of SeededLoadFamilies().
bool IsSeededLoadFamily(const std::string& family);

// The band loads band:0 ... band:8 that do not vanish under `group` on `mesh` (a group with a
// mirror through its axis, such as a dihedral one, has no symmetric tangential field).
std::vector<std::string> BandLoadNames(const TetMesh& mesh, const SymmetryGroup& group);

// Builds the load `name` (see above) for `group` on `mesh`; false with a message when the name
// is unknown or the load is not symmetric under the group.
bool MakeSymmetricLoad(const std::string& name, const TetMesh& mesh, const SymmetryGroup& group,
                       SymmetricLoad* load, std::string* error);

// How a body-force density b becomes nodal forces (a traction always takes the boundary areas).
enum class LoadIntegration {
  // The Galerkin load f_n = integral of N_n b over the mesh (IntegrateBodyForce): a symmetric
  // density gives a symmetric resultant on any mesh, up to the rule's error.
  kConsistent,
  // f_n = b(x_n) V_n with the nodal volumes: exact for a constant b only; on a graded mesh a load
  // that varies over a few elements gets an asymmetric resultant (2% on plate_d2_5k's
  // down_ends). What pairs with a lumped mass, so the mass step and the dynamics use it.
  kNodal,
};

// Nodal forces f_n = density(x_n) w_n (3 #V, node-major) for nodal weights w (#V): the nodal
// volumes (NodalVolumes) for a body force, the boundary areas (BoundaryNodeAreas) for a traction.
Eigen::VectorXd DiscretizeLoad(const TetMesh& mesh, const LoadDensity& density,
                               const Eigen::VectorXd& nodal_weights);

// f_n = sum over the tets of the integral of N_n density (3 #V, node-major), by the 4-point rule
// of degree 2 on each tet (exact for a density of degree 1).
Eigen::VectorXd IntegrateBodyForce(const TetMesh& mesh, const LoadDensity& density);

// The nodal forces of `load`: a body force by `integration`, a traction by the boundary areas.
Eigen::VectorXd DiscretizeLoad(const TetMesh& mesh, const SymmetricLoad& load,
                               const Eigen::VectorXd& nodal_volumes,
                               const Eigen::VectorXd& boundary_areas, LoadIntegration integration);

// The nodal forces of named loads, one column each (3 #V by names.size()): MakeSymmetricLoad then
// DiscretizeLoad. False with the message of the first name that fails.
bool DiscretizeNamedLoads(const std::vector<std::string>& names, const TetMesh& mesh,
                          const SymmetryGroup& group, const Eigen::VectorXd& nodal_volumes,
                          const Eigen::VectorXd& boundary_areas, LoadIntegration integration,
                          Eigen::MatrixXd* loads, std::string* error);

// "consistent" or "nodal"; false for anything else.
bool ParseLoadIntegration(const std::string& text, LoadIntegration* integration);

// Largest |b(g x) - T b(x)| over the mesh nodes relative to the largest |b|.
double LoadSymmetryDefect(const TetMesh& mesh, const SymmetryGroup& group,
                          const LoadDensity& density);

}  // namespace symmat

#endif  // SYMMAT_SYMMETRY_SYMMETRIC_LOADS_H_
