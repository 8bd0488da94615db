// Uses the installed headers and library: the image of a point under a mirror group.
#include <cstdio>

#include "symmat/symmetry/builtin_groups.h"

int main() {
  const symmat::Reflection mirror(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX());
  const Eigen::Vector3d image = mirror.NonIdentityElements().at(0).Apply(Eigen::Vector3d(1, 2, 3));
  if (!image.isApprox(Eigen::Vector3d(-1, 2, 3))) {
    std::fprintf(stderr, "consumer: wrong mirror image\n");
    return 1;
  }
  return 0;
}
