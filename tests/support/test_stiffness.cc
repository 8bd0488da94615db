#include "tests/support/test_stiffness.h"

#include <cstdlib>
#include <vector>

#include <glog/logging.h>

#include "symmat/fem/dof_map.h"
#include "symmat/fem/fixed_regions.h"
#include "symmat/fem/stiffness_assembler.h"

namespace symmat {
namespace testing {

Eigen::SparseMatrix<double> RandomlyScaledStiffness(const TetMesh& mesh, const std::string& fixed,
                                                    unsigned seed) {
  std::vector<FixedRegion> regions;
  std::vector<bool> is_fixed;
  std::string error;
  CHECK(ParseFixedRegions(fixed, &regions, &error)) << error;
  CHECK(SelectFixedNodes(mesh, regions, &is_fixed, &error)) << error;
  const StiffnessAssembler assembler(mesh, MakeDofMap(mesh.num_nodes(), is_fixed), 1e4, 0.3);
  std::srand(seed);
  const Eigen::VectorXd s =
      (Eigen::VectorXd::Random(mesh.num_tets()).array() * 0.495 + 0.505).matrix();
  Eigen::SparseMatrix<double> K;
  assembler.Assemble(s, &K);
  return K;
}

}  // namespace testing
}  // namespace symmat
