#include "symmat/energy/adjoint_gather.h"

#include <cmath>

#include <glog/logging.h>

#include "symmat/fem/element_stiffness.h"
#include "symmat/fem/tet_geometry.h"

namespace symmat {
namespace {

// H (N by 9, column 3 k + j = sqrt(vol) d x_j / d X_k for every force) of the nodal field X
// (N by num_free, transposed) on an element.
template <typename Element>
void ScaledGradient(const Element& element, const Eigen::MatrixXd& X, Eigen::MatrixXd* H) {
  H->setZero();
  for (int a = 0; a < 4; ++a) {
    if (element.first_dof[a] < 0) continue;
    const auto Xa = X.middleCols<3>(element.first_dof[a]);  // N by 3: the node's x, y, z
    for (int k = 0; k < 3; ++k) H->middleCols<3>(3 * k) += element.G(a, k) * Xa;
  }
}

}  // namespace

AdjointGather::AdjointGather(const TetMesh& mesh, const StiffnessAssembler& assembler) {
  const Eigen::Vector2d lame =
      LameParameters(assembler.youngs_modulus(), assembler.poisson_ratio());
  lame_lambda_ = lame[0];
  lame_mu_ = lame[1];
  const std::vector<int>& full_to_free = assembler.dofs().full_to_free;
  elements_.resize(mesh.num_tets());
  for (int e = 0; e < mesh.num_tets(); ++e) {
    const Eigen::Matrix<double, 4, 3> X = TetCorners(mesh, e);
    elements_[e].G = std::sqrt(std::abs(TetVolume(X))) * TetShapeGradients(X);
    for (int a = 0; a < 4; ++a) {
      const int node = mesh.T(e, a);
      const int first = full_to_free[3 * node];
      for (int c = 1; c < 3; ++c) {
        CHECK_EQ(full_to_free[3 * node + c], first < 0 ? -1 : first + c)
            << "node " << node << " has some dofs fixed and some free";
      }
      elements_[e].first_dof[a] = first;
    }
  }
}

void AdjointGather::Gather(const Eigen::MatrixXd& Ut, const Eigen::MatrixXd& Lt,
                           Eigen::VectorXd* g) const {
  CHECK_EQ(Ut.rows(), Lt.rows());
  CHECK_EQ(Ut.cols(), Lt.cols());
  g->resize(static_cast<Eigen::Index>(elements_.size()));
  const int num_tets = static_cast<int>(elements_.size());
#pragma omp parallel
  {
    Eigen::MatrixXd HU(Ut.rows(), 9), HL(Ut.rows(), 9);
#pragma omp for schedule(static)
    for (int e = 0; e < num_tets; ++e) {
      ScaledGradient(elements_[e], Ut, &HU);
      ScaledGradient(elements_[e], Lt, &HL);
      // tr H = columns 0, 4, 8; H : H' summed over forces; H : H'^T pairs column 3k+j with 3j+k.
      const double trace_product =
          (HL.col(0) + HL.col(4) + HL.col(8)).dot(HU.col(0) + HU.col(4) + HU.col(8));
      double double_dot = 0;
      for (int k = 0; k < 3; ++k)
        for (int j = 0; j < 3; ++j)
          double_dot += HL.col(3 * k + j).dot(HU.col(3 * k + j) + HU.col(3 * j + k));
      (*g)[e] = lame_lambda_ * trace_product + lame_mu_ * double_dot;
    }
  }
}

}  // namespace symmat
