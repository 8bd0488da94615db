#include "symmat/energy/adjoint_gather.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include <glog/logging.h>

#include "symmat/fem/element_stiffness.h"
#include "symmat/fem/tet_geometry.h"

namespace symmat {
namespace {

// The 10 node pairs (a, b), a <= b, of a tet's corners: the 4 diagonal blocks, then the 6 edges.
constexpr std::array<std::array<int, 2>, 10> kCornerPairs = {
    {{0, 0}, {1, 1}, {2, 2}, {3, 3}, {0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}}};

}  // namespace

AdjointGather::AdjointGather(const TetMesh& mesh, const StiffnessAssembler& assembler) {
  const Eigen::Vector2d lame =
      LameParameters(assembler.youngs_modulus(), assembler.poisson_ratio());
  lame_lambda_ = lame[0];
  lame_mu_ = lame[1];
  const std::vector<int>& full_to_free = assembler.dofs().full_to_free;
  elements_.resize(mesh.num_tets());
  std::vector<std::pair<int, int>> keys;  // every tet's free pairs (p, q), p <= q
  keys.reserve(10 * static_cast<size_t>(mesh.num_tets()));
  for (int e = 0; e < mesh.num_tets(); ++e) {
    const Eigen::Matrix<double, 4, 3> X = TetCorners(mesh, e);
    elements_[e].G = std::sqrt(std::abs(TetVolume(X))) * TetShapeGradients(X);
    std::array<int, 4> first_dof;
    for (int a = 0; a < 4; ++a) {
      const int node = mesh.T(e, a);
      first_dof[a] = full_to_free[3 * node];
      for (int c = 1; c < 3; ++c) {
        CHECK_EQ(full_to_free[3 * node + c], first_dof[a] < 0 ? -1 : first_dof[a] + c)
            << "node " << node << " has some dofs fixed and some free";
      }
    }
    for (int k = 0; k < 10; ++k) {
      std::array<int, 2> corners = kCornerPairs[k];
      if (first_dof[corners[0]] > first_dof[corners[1]]) std::swap(corners[0], corners[1]);
      elements_[e].pairs[k].corners = corners;
      elements_[e].pairs[k].pair = -1;
      if (first_dof[corners[0]] >= 0)
        keys.emplace_back(first_dof[corners[0]], first_dof[corners[1]]);
    }
  }
  std::sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
  pairs_.reserve(keys.size());
  for (const auto& [p, q] : keys) pairs_.push_back({p, q});
  for (int e = 0; e < mesh.num_tets(); ++e) {
    for (ElementPair& element_pair : elements_[e].pairs) {
      const std::pair<int, int> key(full_to_free[3 * mesh.T(e, element_pair.corners[0])],
                                    full_to_free[3 * mesh.T(e, element_pair.corners[1])]);
      if (key.first < 0) continue;
      element_pair.pair =
          static_cast<int>(std::lower_bound(keys.begin(), keys.end(), key) - keys.begin());
    }
  }
}

void AdjointGather::Gather(const Eigen::MatrixXd& Ut, const Eigen::MatrixXd& Lt,
                           Eigen::VectorXd* g) {
  CHECK_EQ(Ut.rows(), Lt.rows());
  CHECK_EQ(Ut.cols(), Lt.cols());
  const int num_pairs = static_cast<int>(pairs_.size());
  const int num_tets = static_cast<int>(elements_.size());
  g->resize(num_tets);
  Q_.resize(9, num_pairs);
#pragma omp parallel
  {
#pragma omp for schedule(static)
    for (int k = 0; k < num_pairs; ++k) {
      const auto Up = Ut.middleCols<3>(pairs_[k].p), Lp = Lt.middleCols<3>(pairs_[k].p);
      const auto Uq = Ut.middleCols<3>(pairs_[k].q), Lq = Lt.middleCols<3>(pairs_[k].q);
      Eigen::Map<Eigen::Matrix3d> Qk(Q_.col(k).data());
      Qk.noalias() = Lp.transpose().lazyProduct(Uq);
      Qk.noalias() += Up.transpose().lazyProduct(Lq);
    }
#pragma omp for schedule(static)
    for (int e = 0; e < num_tets; ++e) {
      const Element& element = elements_[e];
      double sum = 0;
      for (int k = 0; k < 10; ++k) {
        const ElementPair& element_pair = element.pairs[k];
        if (element_pair.pair < 0) continue;
        const Eigen::Map<const Eigen::Matrix3d> Qk(Q_.col(element_pair.pair).data());
        const Eigen::RowVector3d Ga = element.G.row(element_pair.corners[0]);
        const Eigen::RowVector3d Gb = element.G.row(element_pair.corners[1]);
        const double block = lame_lambda_ * Ga.dot(Gb * Qk.transpose()) +
                             lame_mu_ * (Gb.dot(Ga * Qk.transpose()) + Ga.dot(Gb) * Qk.trace());
        sum += k < 4 ? 0.5 * block : block;  // a diagonal block's Q counts it twice
      }
      (*g)[e] = sum;
    }
  }
}

}  // namespace symmat
