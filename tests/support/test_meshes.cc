#include "tests/support/test_meshes.h"

#include <cmath>
#include <map>
#include <random>
#include <tuple>

#include <Eigen/Geometry>

namespace symmat {
namespace testing {

double SignedTetVolume(const TetMesh& mesh, int t) {
  const Eigen::Vector3d x0 = mesh.V.row(mesh.T(t, 0));
  Eigen::Matrix3d D;
  for (int j = 0; j < 3; ++j) D.col(j) = mesh.V.row(mesh.T(t, j + 1)).transpose() - x0;
  return D.determinant() / 6.0;
}

namespace {

void OrientPositively(TetMesh* mesh) {
  for (int t = 0; t < mesh->num_tets(); ++t) {
    if (SignedTetVolume(*mesh, t) < 0) std::swap(mesh->T(t, 2), mesh->T(t, 3));
  }
}

}  // namespace

TetMesh MakeBoxMesh(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, int nx, int ny, int nz) {
  TetMesh mesh;
  const int px = nx + 1, py = ny + 1, pz = nz + 1;
  mesh.V.resize(px * py * pz, 3);
  auto id = [&](int i, int j, int k) { return i + px * (j + py * k); };
  for (int k = 0; k < pz; ++k)
    for (int j = 0; j < py; ++j)
      for (int i = 0; i < px; ++i) {
        mesh.V.row(id(i, j, k)) << lo.x() + (hi.x() - lo.x()) * i / nx,
            lo.y() + (hi.y() - lo.y()) * j / ny, lo.z() + (hi.z() - lo.z()) * k / nz;
      }
  // Kuhn split: one tet per permutation of the axes, walking corner 0 -> corner 7.
  static const int kPermutations[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2},
                                          {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  mesh.T.resize(6 * nx * ny * nz, 4);
  int t = 0;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        for (const auto& perm : kPermutations) {
          int c[3] = {0, 0, 0};
          mesh.T(t, 0) = id(i, j, k);
          for (int s = 0; s < 3; ++s) {
            c[perm[s]] = 1;
            mesh.T(t, s + 1) = id(i + c[0], j + c[1], k + c[2]);
          }
          ++t;
        }
  OrientPositively(&mesh);
  return mesh;
}

TetMesh TwoStructuredHalves(int n_left, int n_right) {
  const TetMesh left = MakeBoxMesh({-1, -0.5, -0.5}, {0, 0.5, 0.5}, n_left, n_left, n_left);
  const TetMesh right = MakeBoxMesh({0, -0.5, -0.5}, {1, 0.5, 0.5}, n_right, n_right, n_right);
  TetMesh mesh;
  mesh.V.resize(left.num_nodes() + right.num_nodes(), 3);
  mesh.V << left.V, right.V;
  mesh.T.resize(left.num_tets() + right.num_tets(), 4);
  mesh.T << left.T, (right.T.array() + left.num_nodes()).matrix();
  return mesh;
}

TetMesh ReplicateMesh(const TetMesh& piece, const std::vector<AffineMap>& maps,
                      double merge_tolerance) {
  TetMesh mesh;
  std::map<std::tuple<long, long, long>, int> index_of_cell;
  std::vector<Eigen::Vector3d> nodes;
  std::vector<Eigen::Vector4i> tets;
  for (const AffineMap& map : maps) {
    std::vector<int> new_index(piece.num_nodes());
    for (int n = 0; n < piece.num_nodes(); ++n) {
      const Eigen::Vector3d y = map.A * piece.V.row(n).transpose() + map.b;
      // Merge by a lattice key; check the neighbouring cells so that nodes straddling a cell
      // boundary still merge.
      const Eigen::Vector3d q = y / merge_tolerance / 4.0;
      const long kx = std::lround(q.x()), ky = std::lround(q.y()), kz = std::lround(q.z());
      int found = -1;
      for (long dx = -1; dx <= 1 && found < 0; ++dx)
        for (long dy = -1; dy <= 1 && found < 0; ++dy)
          for (long dz = -1; dz <= 1 && found < 0; ++dz) {
            auto it = index_of_cell.find({kx + dx, ky + dy, kz + dz});
            if (it != index_of_cell.end() && (nodes[it->second] - y).norm() < merge_tolerance)
              found = it->second;
          }
      if (found < 0) {
        found = static_cast<int>(nodes.size());
        nodes.push_back(y);
        index_of_cell[{kx, ky, kz}] = found;
      }
      new_index[n] = found;
    }
    for (int t = 0; t < piece.num_tets(); ++t) {
      tets.emplace_back(new_index[piece.T(t, 0)], new_index[piece.T(t, 1)],
                        new_index[piece.T(t, 2)], new_index[piece.T(t, 3)]);
    }
  }
  mesh.V.resize(nodes.size(), 3);
  for (size_t n = 0; n < nodes.size(); ++n) mesh.V.row(n) = nodes[n].transpose();
  mesh.T.resize(tets.size(), 4);
  for (size_t t = 0; t < tets.size(); ++t) mesh.T.row(t) = tets[t].transpose();
  OrientPositively(&mesh);
  return mesh;
}

std::vector<AffineMap> MirrorMaps(const Eigen::Vector3d& point, const Eigen::Vector3d& normal) {
  const Eigen::Vector3d n = normal.normalized();
  AffineMap mirror;
  mirror.A = Eigen::Matrix3d::Identity() - 2.0 * n * n.transpose();
  mirror.b = point - mirror.A * point;
  return {AffineMap(), mirror};
}

std::vector<AffineMap> RotationMaps(const Eigen::Vector3d& point, const Eigen::Vector3d& axis,
                                    int n) {
  std::vector<AffineMap> maps;
  for (int k = 0; k < n; ++k) {
    AffineMap map;
    map.A = Eigen::AngleAxisd(2.0 * M_PI * k / n, axis.normalized()).toRotationMatrix();
    map.b = point - map.A * point;
    maps.push_back(map);
  }
  return maps;
}

void JitterNodes(TetMesh* mesh, double amplitude, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-amplitude, amplitude);
  for (int n = 0; n < mesh->num_nodes(); ++n)
    for (int c = 0; c < 3; ++c) mesh->V(n, c) += u(rng);
}

}  // namespace testing
}  // namespace symmat
