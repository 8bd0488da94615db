// The exact Dirichlet set of a scene (METHOD.md section 4): the mesh nodes inside one or more
// simple regions, given on the command line as the --fix flag and parsed here.
//
// Grammar: regions separated by ';', each one of
//   box:xmin,ymin,zmin,xmax,ymax,zmax        axis-aligned box, min corner <= max corner
//   cylinder:px,py,pz:ax,ay,az:r             within r of the infinite axis through p along a
//   sphere:cx,cy,cz:r                        within r of the centre c
//   slab:px,py,pz:nx,ny,nz:d                 within d of the plane through p with normal n
// Containment is inclusive with a tolerance of 1e-9 times the size of the problem (the largest
// magnitude among the point's coordinates and the region's defining numbers), so nodes lying
// exactly on a region's boundary are caught and the selection is invariant under scaling of
// lengths. Keep the region symmetric under the scene's symmetry group; the selected node set is
// symmetric only if the mesh is (METHOD.md section 4).
#ifndef SYMMAT_FEM_FIXED_REGIONS_H_
#define SYMMAT_FEM_FIXED_REGIONS_H_

#include <Eigen/Core>
#include <string>
#include <vector>

#include "symmat/mesh/tet_mesh.h"

namespace symmat {

struct FixedRegion {
  enum class Kind { kBox, kCylinder, kSphere, kSlab };

  Kind kind = Kind::kBox;
  // kBox: a = min corner, b = max corner. kCylinder: a = point on the axis, b = unit axis.
  // kSphere: a = centre, b unused (zero). kSlab: a = point on the plane, b = unit normal.
  Eigen::Vector3d a = Eigen::Vector3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  // kCylinder, kSphere: radius; kSlab: half thickness d; kBox: unused (zero). Length units.
  double r = 0.0;
  // The region's text as parsed (for messages).
  std::string spec;

  // Whether x (length units) lies in the closed region, with the tolerance described above.
  bool Contains(const Eigen::Vector3d& x) const;
};

// Parses a --fix value into *regions (replaced). Returns false with *error naming the offending
// region text and the expected form on: an empty spec or empty region, an unknown kind, a wrong
// count of numbers, a non-numeric or non-finite number, a zero axis or normal, a negative radius
// or thickness, min > max in a box.
bool ParseFixedRegions(const std::string& spec, std::vector<FixedRegion>* regions,
                       std::string* error);

// Marks the nodes of mesh inside any region: *node_is_fixed gets #V entries. Returns false with
// *error when there is no region (nothing fixed: K would be singular) or when a region catches
// no node (the error names the region and the mesh's bounding box).
bool SelectFixedNodes(const TetMesh& mesh, const std::vector<FixedRegion>& regions,
                      std::vector<bool>* node_is_fixed, std::string* error);

// The regions in the --fix grammar, ';'-separated, numbers printed to round-trip exactly
// (axes and normals as the unit vectors stored), for reports.
std::string FixedRegionsToString(const std::vector<FixedRegion>& regions);

}  // namespace symmat

#endif  // SYMMAT_FEM_FIXED_REGIONS_H_
