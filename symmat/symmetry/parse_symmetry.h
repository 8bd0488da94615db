// Parses the `--symmetry=` flag into a built-in group.
//
//   reflection:px,py,pz:nx,ny,nz          mirror about the plane through p with normal n
//   cyclic:px,py,pz:ax,ay,az:n            n-fold rotation about the axis through p along a
//   dihedral:px,py,pz:ax,ay,az:n:mx,my,mz n-fold rotation plus the mirrors through the axis
//
// Bad input (wrong field count, non-numeric value, zero or non-finite direction, order below 2,
// mirror normal not perpendicular to the axis) returns false with a message quoting the spec.
#ifndef SYMMAT_SYMMETRY_PARSE_SYMMETRY_H_
#define SYMMAT_SYMMETRY_PARSE_SYMMETRY_H_

#include <memory>
#include <string>

#include "symmat/symmetry/symmetry_group.h"

namespace symmat {

bool ParseSymmetry(const std::string& spec, std::unique_ptr<SymmetryGroup>* group,
                   std::string* error);

}  // namespace symmat

#endif  // SYMMAT_SYMMETRY_PARSE_SYMMETRY_H_
