#include "symmat/dynamics/corotational.h"

#include <algorithm>

#include <glog/logging.h>
#include <Eigen/LU>
#include <Eigen/SVD>

#include "symmat/fem/tet_geometry.h"

namespace symmat {
namespace {

Eigen::Matrix3d EdgeMatrix(const Eigen::Matrix<double, 12, 1>& x) {
  Eigen::Matrix3d D;
  for (int c = 0; c < 3; ++c) D.col(c) = x.segment<3>(3 * (c + 1)) - x.segment<3>(0);
  return D;
}

Eigen::Matrix<double, 12, 1> RestCorners(const TetMesh& mesh, int e) {
  Eigen::Matrix<double, 12, 1> X;
  for (int a = 0; a < 4; ++a) X.segment<3>(3 * a) = mesh.V.row(mesh.T(e, a)).transpose();
  return X;
}

}  // namespace

Eigen::Matrix3d PolarRotation(const Eigen::Matrix3d& F) {
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(F, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d U = svd.matrixU();
  const Eigen::Matrix3d V = svd.matrixV();
  if ((U * V.transpose()).determinant() < 0)
    U.col(2) = -U.col(2);  // singular values sorted: 2 is least
  return U * V.transpose();
}

CorotationalElasticity::CorotationalElasticity(const TetMesh& mesh,
                                               const StiffnessAssembler& assembler,
                                               const Eigen::VectorXd& s)
    : mesh_(mesh), assembler_(assembler), s_(s) {
  CHECK_EQ(s.size(), mesh.num_tets());
  CHECK_EQ(assembler.num_tets(), mesh.num_tets());
  rest_edges_inverse_.resize(mesh.num_tets());
  for (int e = 0; e < mesh.num_tets(); ++e)
    rest_edges_inverse_[e] = EdgeMatrix(RestCorners(mesh, e)).inverse();
  Eigen::SparseMatrix<double> K;
  assembler.Assemble(Eigen::VectorXd::Ones(mesh.num_tets()), &K);
  const DofMap& dofs = assembler.dofs();
  scatter_.resize(mesh.num_tets());
  for (int e = 0; e < mesh.num_tets(); ++e) {
    for (int p = 0; p < 12; ++p)
      for (int q = 0; q < 12; ++q) {
        const int i = dofs.full_to_free[3 * mesh.T(e, p / 3) + p % 3];
        const int j = dofs.full_to_free[3 * mesh.T(e, q / 3) + q % 3];
        int& index = scatter_[e][12 * p + q];
        index = -1;
        if (i < 0 || j < 0 || i < j) continue;  // fixed, or the upper triangle
        const int* begin = K.innerIndexPtr() + K.outerIndexPtr()[j];
        const int* end = K.innerIndexPtr() + K.outerIndexPtr()[j + 1];
        const int* found = std::lower_bound(begin, end, i);
        CHECK(found != end && *found == i) << "entry outside the stiffness pattern";
        index = static_cast<int>(found - K.innerIndexPtr());
      }
  }
}

Eigen::Matrix3d CorotationalElasticity::Rotation(int e, const Eigen::VectorXd& u,
                                                 Eigen::Matrix<double, 12, 1>* x) const {
  *x = RestCorners(mesh_, e);
  for (int a = 0; a < 4; ++a) x->segment<3>(3 * a) += u.segment<3>(3 * mesh_.T(e, a));
  return PolarRotation(EdgeMatrix(*x) * rest_edges_inverse_[e]);
}

void CorotationalElasticity::Evaluate(const Eigen::VectorXd& u, Eigen::VectorXd* forces,
                                      Eigen::SparseMatrix<double>* K) const {
  CHECK_EQ(u.size(), 3 * mesh_.num_nodes());
  forces->setZero(u.size());
  if (K != nullptr) {
    // The pattern, with the point-constraint springs if any and no element yet.
    assembler_.Assemble(Eigen::VectorXd::Zero(mesh_.num_tets()), K);
  }
  Eigen::Matrix<double, 12, 12> R12 = Eigen::Matrix<double, 12, 12>::Zero();
  for (int e = 0; e < mesh_.num_tets(); ++e) {
    Eigen::Matrix<double, 12, 1> x;
    const Eigen::Matrix3d R = Rotation(e, u, &x);
    for (int a = 0; a < 4; ++a) R12.block<3, 3>(3 * a, 3 * a) = R;
    const Eigen::Matrix<double, 12, 12>& Ke = assembler_.element_stiffness(e);
    const Eigen::Matrix<double, 12, 1> f =
        -s_[e] * (R12 * (Ke * (R12.transpose() * x - RestCorners(mesh_, e))));
    for (int a = 0; a < 4; ++a) forces->segment<3>(3 * mesh_.T(e, a)) += f.segment<3>(3 * a);
    if (K == nullptr) continue;
    const Eigen::Matrix<double, 12, 12> KR = s_[e] * (R12 * Ke * R12.transpose());
    double* values = K->valuePtr();
    for (int l = 0; l < 144; ++l) {
      if (scatter_[e][l] >= 0) values[scatter_[e][l]] += KR(l / 12, l % 12);
    }
  }
  // Point-constraint springs (linear, in K already through Assemble): f -= K_c u.
  if (assembler_.has_constant_term()) {
    Eigen::VectorXd spring = Eigen::VectorXd::Zero(u.size());
    assembler_.MultiplyConstantTerm(u, &spring);
    *forces -= spring;
  }
}

double CorotationalElasticity::Energy(const Eigen::VectorXd& u) const {
  CHECK_EQ(u.size(), 3 * mesh_.num_nodes());
  double energy = 0;
  Eigen::Matrix<double, 12, 12> R12 = Eigen::Matrix<double, 12, 12>::Zero();
  for (int e = 0; e < mesh_.num_tets(); ++e) {
    Eigen::Matrix<double, 12, 1> x;
    const Eigen::Matrix3d R = Rotation(e, u, &x);
    for (int a = 0; a < 4; ++a) R12.block<3, 3>(3 * a, 3 * a) = R;
    const Eigen::Matrix<double, 12, 1> d = R12.transpose() * x - RestCorners(mesh_, e);
    energy += 0.5 * s_[e] * d.dot(assembler_.element_stiffness(e) * d);
  }
  if (assembler_.has_constant_term()) {
    Eigen::VectorXd spring = Eigen::VectorXd::Zero(u.size());
    assembler_.MultiplyConstantTerm(u, &spring);
    energy += 0.5 * u.dot(spring);
  }
  return energy;
}

}  // namespace symmat
