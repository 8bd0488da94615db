// Meshes that are symmetric by construction (a piece replicated by the group, seam nodes
// merged), random smooth symmetric fields on them, and small groups used by several test suites
// (symmetry, energy, solver, scene).
#ifndef SYMMAT_TESTS_SYMMETRY_SYMMETRIC_MESHES_H_
#define SYMMAT_TESTS_SYMMETRY_SYMMETRIC_MESHES_H_

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "symmat/io/read_mesh.h"
#include "symmat/mesh/tet_mesh.h"
#include "symmat/symmetry/builtin_groups.h"
#include "symmat/symmetry/symmetry_group.h"
#include "tests/support/test_meshes.h"

namespace symmat {
namespace testing {

// Moves the nodes for which `movable` is true by a seeded offset of at most `amplitude`.
template <typename Predicate>
void JitterSomeNodes(TetMesh* mesh, double amplitude, unsigned seed, Predicate movable) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-amplitude, amplitude);
  for (int n = 0; n < mesh->num_nodes(); ++n) {
    const Eigen::Vector3d offset(u(rng), u(rng), u(rng));
    if (movable(Eigen::Vector3d(mesh->V.row(n).transpose()))) mesh->V.row(n) += offset.transpose();
  }
}

// The box [-1,1] x [-0.25,0.25] x [-0.25,0.25], mirror-symmetric about x = 0: the half x >= 0
// (2 nx x ny x nz cubes in all), jittered off the mirror plane, and its mirror image.
inline TetMesh MirroredHalfBox(int nx = 4, int ny = 2, int nz = 2, double jitter = 0.02,
                               unsigned seed = 1) {
  TetMesh half = MakeBoxMesh({0, -0.25, -0.25}, {1, 0.25, 0.25}, nx, ny, nz);
  JitterSomeNodes(&half, jitter, seed, [](const Eigen::Vector3d& x) { return x.x() > 1e-12; });
  return ReplicateMesh(half, MirrorMaps({0, 0, 0}, {1, 0, 0}));
}

// The square [-1,1]^2 x [0,0.5] with 4-fold symmetry about the z axis: a jittered quadrant box
// [0,1]^2 x [0,0.5] (seam faces x = 0 and y = 0 kept) rotated by 0, 90, 180, 270 degrees. Its
// nodes on the z axis are fixed by the whole group.
inline TetMesh RotatedQuadrantBox(int n = 3, double jitter = 0.03, unsigned seed = 2) {
  TetMesh quadrant = MakeBoxMesh({0, 0, 0}, {1, 1, 0.5}, n, n, 2);
  JitterSomeNodes(&quadrant, jitter, seed,
                  [](const Eigen::Vector3d& x) { return x.x() > 1e-12 && x.y() > 1e-12; });
  return ReplicateMesh(quadrant, RotationMaps({0, 0, 0}, {0, 0, 1}, 4));
}

// An annulus 0.4 <= r <= 1, 0 <= z <= 0.3 with n-fold symmetry about the z axis: one jittered
// wedge of angle 2 pi / n (a box in (r, angle, z) bent around the axis) rotated n times.
inline TetMesh RotatedAnnularWedge(int n = 5, double jitter = 0.02, unsigned seed = 3) {
  TetMesh wedge = MakeBoxMesh({0.4, 0, 0}, {1, 1, 0.3}, 4, 3, 2);
  for (int v = 0; v < wedge.num_nodes(); ++v) {
    const double r = wedge.V(v, 0), angle = 2 * M_PI / n * wedge.V(v, 1);
    wedge.V(v, 0) = r * std::cos(angle);
    wedge.V(v, 1) = r * std::sin(angle);
  }
  const Eigen::Vector3d seam_normal(-std::sin(2 * M_PI / n), std::cos(2 * M_PI / n), 0);
  JitterSomeNodes(&wedge, jitter, seed, [&](const Eigen::Vector3d& x) {
    return x.y() > 1e-9 && std::abs(x.dot(seam_normal)) > 1e-9;
  });
  return ReplicateMesh(wedge, RotationMaps({0, 0, 0}, {0, 0, 1}, n), 1e-9);
}

// The box [-1,1] x [-0.5,0.5] x [-0.25,0.25] symmetric under the mirrors x = 0 and y = 0 (and
// so under the half turn about z): a jittered quarter mirrored twice.
inline TetMesh TwiceMirroredQuarterBox(double jitter = 0.02, unsigned seed = 4) {
  TetMesh quarter = MakeBoxMesh({0, 0, -0.25}, {1, 0.5, 0.25}, 4, 2, 2);
  JitterSomeNodes(&quarter, jitter, seed,
                  [](const Eigen::Vector3d& x) { return x.x() > 1e-12 && x.y() > 1e-12; });
  const TetMesh half = ReplicateMesh(quarter, MirrorMaps({0, 0, 0}, {1, 0, 0}));
  return ReplicateMesh(half, MirrorMaps({0, 0, 0}, {0, 1, 0}));
}

// A user-defined group: the mirrors x = 0 and y = 0 and their product, the half turn about z.
class TwoPerpendicularMirrors : public SymmetryGroup {
 public:
  std::vector<Isometry> NonIdentityElements() const override {
    const Isometry mx = MirrorIsometry({0, 0, 0}, {1, 0, 0});
    const Isometry my = MirrorIsometry({0, 0, 0}, {0, 1, 0});
    return {mx, my, mx.Compose(my)};
  }
  std::string Name() const override { return "two perpendicular mirrors"; }
};

// A group given by an explicit element list (for groups that are deliberately wrong).
class ListedGroup : public SymmetryGroup {
 public:
  explicit ListedGroup(std::vector<Isometry> elements) : elements_(std::move(elements)) {}
  std::vector<Isometry> NonIdentityElements() const override { return elements_; }
  std::string Name() const override { return "listed group"; }

 private:
  std::vector<Isometry> elements_;
};

// Every element of the group, the identity first.
inline std::vector<Isometry> AllElements(const SymmetryGroup& group) {
  std::vector<Isometry> all{Isometry()};
  for (const Isometry& g : group.NonIdentityElements()) all.push_back(g);
  return all;
}

// A random quadratic vector polynomial phi(x) = C m(x).
class RandomQuadratic {
 public:
  explicit RandomQuadratic(unsigned seed) {
    std::mt19937 rng(seed);
    std::normal_distribution<double> normal;
    for (int j = 0; j < 10; ++j)
      for (int i = 0; i < 3; ++i) C_(i, j) = normal(rng);
  }
  Eigen::Vector3d operator()(const Eigen::Vector3d& x) const {
    Eigen::Matrix<double, 10, 1> m;
    m << 1, x.x(), x.y(), x.z(), x.x() * x.x(), x.y() * x.y(), x.z() * x.z(), x.x() * x.y(),
        x.y() * x.z(), x.z() * x.x();
    return C_ * m;
  }

 private:
  Eigen::Matrix<double, 3, 10> C_;
};

// z(x) = (1/|G|) sum_g T_g phi(g^{-1} x): symmetric, T_h z(x) = z(h x) for every h.
inline Eigen::Vector3d Symmetrize(const SymmetryGroup& group, const RandomQuadratic& phi,
                                  const Eigen::Vector3d& x) {
  const std::vector<Isometry> all = AllElements(group);
  Eigen::Vector3d z = Eigen::Vector3d::Zero();
  for (const Isometry& g : all) z += g.T * phi(g.ApplyInverse(x));
  return z / static_cast<double>(all.size());
}

// Nodal samples (3 #V, node-major) of the symmetrized phi, or of phi minus it (a field with no
// symmetric part).
inline Eigen::VectorXd SymmetricNodalField(const TetMesh& mesh, const SymmetryGroup& group,
                                           unsigned seed, bool symmetric_part = true) {
  const RandomQuadratic phi(seed);
  Eigen::VectorXd z(3 * mesh.num_nodes());
  for (int n = 0; n < mesh.num_nodes(); ++n) {
    const Eigen::Vector3d x = mesh.V.row(n).transpose();
    const Eigen::Vector3d sym = Symmetrize(group, phi, x);
    z.segment<3>(3 * n) = symmetric_part ? sym : Eigen::Vector3d(phi(x) - sym);
  }
  return z;
}

inline std::string ScenePath(const std::string& file) {
  return std::string(SYMMAT_SCENES_DIR) + "/" + file;
}

inline TetMesh ReadSceneMesh(const std::string& file) {
  TetMesh mesh;
  std::string error;
  if (!ReadMesh(ScenePath(file), &mesh, nullptr, &error)) {
    ADD_FAILURE() << error;
  }
  return mesh;
}

}  // namespace testing
}  // namespace symmat

#endif  // SYMMAT_TESTS_SYMMETRY_SYMMETRIC_MESHES_H_
