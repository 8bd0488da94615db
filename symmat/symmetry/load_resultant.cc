#include "symmat/symmetry/load_resultant.h"

#include <vector>

#include <Eigen/Dense>

namespace symmat {
namespace {

// The point the group fixes that the resultants are taken about.
Eigen::Vector3d ResultantCentre(const TetMesh& mesh, const SymmetryGroup& group) {
  const Eigen::Vector3d lo = mesh.V.colwise().minCoeff(), hi = mesh.V.colwise().maxCoeff();
  return GroupCentre(group, 0.5 * (lo + hi));
}

}  // namespace

LoadResultant ComputeResultant(const TetMesh& mesh, const Eigen::VectorXd& f,
                               const Eigen::Vector3d& centre) {
  LoadResultant r;
  for (int n = 0; n < mesh.num_nodes(); ++n) {
    const Eigen::Vector3d fn = f.segment<3>(3 * n);
    r.force += fn;
    r.moment += (mesh.V.row(n).transpose() - centre).cross(fn);
  }
  return r;
}

LoadResultant SymmetrizeResultant(const SymmetryGroup& group, const LoadResultant& r) {
  const std::vector<Isometry> elements = group.NonIdentityElements();
  LoadResultant sum = r;
  for (const Isometry& g : elements) {
    sum.force += g.T * r.force;
    sum.moment += g.T.determinant() * g.T * r.moment;
  }
  const double count = static_cast<double>(elements.size() + 1);
  sum.force /= count;
  sum.moment /= count;
  return sum;
}

ResultantAsymmetry MeasureResultantAsymmetry(const TetMesh& mesh, const SymmetryGroup& group,
                                             const Eigen::VectorXd& f) {
  const Eigen::Vector3d centre = ResultantCentre(mesh, group);
  double force_scale = 0, moment_scale = 0;
  for (int n = 0; n < mesh.num_nodes(); ++n) {
    const double fn = f.segment<3>(3 * n).norm();
    force_scale += fn;
    moment_scale += (mesh.V.row(n).transpose() - centre).norm() * fn;
  }
  const LoadResultant r = ComputeResultant(mesh, f, centre);
  const LoadResultant symmetric = SymmetrizeResultant(group, r);
  ResultantAsymmetry a;
  if (force_scale > 0) a.force = (r.force - symmetric.force).norm() / force_scale;
  if (moment_scale > 0) a.moment = (r.moment - symmetric.moment).norm() / moment_scale;
  return a;
}

void BalanceResultants(const TetMesh& mesh, const SymmetryGroup& group, Eigen::MatrixXd* loads) {
  const Eigen::Vector3d centre = ResultantCentre(mesh, group);
  const int num_nodes = mesh.num_nodes();
  for (Eigen::Index j = 0; j < loads->cols(); ++j) {
    const Eigen::VectorXd f = loads->col(j);
    // Column k of `basis`: the weighted rigid field of parameter k (a_x, a_y, a_z, omega_x,
    // omega_y, omega_z); column k of A: the resultant it adds.
    Eigen::MatrixXd basis = Eigen::MatrixXd::Zero(3 * num_nodes, 6);
    for (int n = 0; n < num_nodes; ++n) {
      const double w = f.segment<3>(3 * n).norm();
      if (w == 0) continue;
      const Eigen::Vector3d x = mesh.V.row(n).transpose() - centre;
      for (int k = 0; k < 3; ++k) {
        basis.block<3, 1>(3 * n, k) = w * Eigen::Vector3d::Unit(k);
        basis.block<3, 1>(3 * n, 3 + k) = w * Eigen::Vector3d::Unit(k).cross(x);
      }
    }
    Eigen::Matrix<double, 6, 6> A;
    for (int k = 0; k < 6; ++k) {
      const LoadResultant rk = ComputeResultant(mesh, basis.col(k), centre);
      A.col(k) << rk.force, rk.moment;
    }
    const LoadResultant r = ComputeResultant(mesh, f, centre);
    const LoadResultant target = SymmetrizeResultant(group, r);
    Eigen::Matrix<double, 6, 1> change;
    change << target.force - r.force, target.moment - r.moment;
    loads->col(j) += basis * A.completeOrthogonalDecomposition().solve(change);
  }
}

}  // namespace symmat
