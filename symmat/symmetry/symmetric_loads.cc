#include "symmat/symmetry/symmetric_loads.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <random>

#include <glog/logging.h>

#include <Eigen/Geometry>
#include <Eigen/SVD>

#include "symmat/fem/tet_geometry.h"

namespace symmat {
namespace {

// What the shape-dependent loads need: the group's fixed set (the mirror plane or the rotation
// axis) as centre + the projector onto its orthogonal complement, and the largest distance of a
// node from it.
struct FixedSet {
  Eigen::Vector3d centre;
  Eigen::Matrix3d normal_projector;  // onto the directions the group moves
  Eigen::Vector3d axis;              // the fixed set's direction when it is a line, else 0
  double max_distance = 0;
};

FixedSet ComputeFixedSet(const TetMesh& mesh, const SymmetryGroup& group) {
  FixedSet fs;
  const Eigen::Vector3d lo = mesh.V.colwise().minCoeff(), hi = mesh.V.colwise().maxCoeff();
  fs.centre = GroupCentre(group, 0.5 * (lo + hi));
  // Directions fixed by every T: the null space of the stacked (T_k - I).
  const std::vector<Isometry> elements = group.NonIdentityElements();
  Eigen::MatrixXd stacked(3 * elements.size(), 3);
  for (size_t k = 0; k < elements.size(); ++k) {
    stacked.middleRows<3>(3 * k) = elements[k].T - Eigen::Matrix3d::Identity();
  }
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(stacked, Eigen::ComputeFullV);
  Eigen::Matrix3d fixed_projector = Eigen::Matrix3d::Zero();
  int fixed_dim = 0;
  for (int j = 0; j < 3; ++j) {
    if (svd.singularValues()[j] < 1e-9) {
      fixed_projector += svd.matrixV().col(j) * svd.matrixV().col(j).transpose();
      ++fixed_dim;
    }
  }
  fs.normal_projector = Eigen::Matrix3d::Identity() - fixed_projector;
  fs.axis = Eigen::Vector3d::Zero();
  if (fixed_dim == 1) fs.axis = svd.matrixV().col(2);
  for (int n = 0; n < mesh.num_nodes(); ++n) {
    fs.max_distance = std::max(
        fs.max_distance, (fs.normal_projector * (mesh.V.row(n).transpose() - fs.centre)).norm());
  }
  return fs;
}

bool ParseSeed(const std::string& text, unsigned* seed) {
  if (text.empty() || text.size() > 9) return false;
  for (char c : text) {
    if (c < '0' || c > '9') return false;
  }
  *seed = static_cast<unsigned>(std::strtoul(text.c_str(), nullptr, 10));
  return true;
}

// True when name is FAMILY:... for a family of SeededLoadFamilies(), with *family = FAMILY.
bool SeededFamily(const std::string& name, std::string* family) {
  const size_t colon = name.find(':');
  if (colon == std::string::npos) return false;
  *family = name.substr(0, colon);
  return IsSeededLoadFamily(*family);
}

// 0 below 1 - extent of the largest distance from the fixed set, 1 at it, smooth in between.
double EndsRamp(const FixedSet& fs, double extent, const Eigen::Vector3d& x) {
  const double d = (fs.normal_projector * (x - fs.centre)).norm() / fs.max_distance;
  const double t = std::clamp((d - (1 - extent)) / extent, 0.0, 1.0);
  return t * t * (3 - 2 * t);
}

// Splits an end load's name "down_ends", "outward" or "spin", optionally with ":P" (P in 1..100:
// the outer P percent of the distance), into *base and *extent (0.25 without P). False for other
// names; true with *extent = -1 and *error set for a bad P.
bool ParseEndLoad(const std::string& name, std::string* base, double* extent, std::string* error) {
  const size_t colon = name.find(':');
  const std::string stem = name.substr(0, colon);
  if (stem != "down_ends" && stem != "outward" && stem != "spin") return false;
  *base = stem;
  *extent = 0.25;
  if (colon == std::string::npos) return true;
  unsigned percent = 0;
  if (!ParseSeed(name.substr(colon + 1), &percent) || percent < 1 || percent > 100) {
    *error = "load '" + name + "': expected " + stem + ":P with P in 1..100";
    *extent = -1;
  } else {
    *extent = percent / 100.0;
  }
  return true;
}

// The symmetrization (1/|G|) sum_g T_g phi(g^{-1} x) of any density phi: a symmetric density.
LoadDensity Symmetrize(const SymmetryGroup& group, LoadDensity phi) {
  std::vector<Isometry> group_elements = group.NonIdentityElements();
  group_elements.push_back(Isometry());
  return [phi, group_elements](const Eigen::Vector3d& x) {
    Eigen::Vector3d b = Eigen::Vector3d::Zero();
    for (const Isometry& g : group_elements) b += g.T * phi(g.ApplyInverse(x));
    return Eigen::Vector3d(b / static_cast<double>(group_elements.size()));
  };
}

// The 10 monomials of degree <= 2 in q: 1, q, the squares and the mixed products.
Eigen::Matrix<double, 10, 1> QuadraticMonomials(const Eigen::Vector3d& q) {
  Eigen::Matrix<double, 10, 1> m;
  m << 1.0, q.x(), q.y(), q.z(), q.x() * q.x(), q.y() * q.y(), q.z() * q.z(), q.x() * q.y(),
      q.y() * q.z(), q.z() * q.x();
  return m;
}

struct NormalizedFrame {
  Eigen::Vector3d centre;
  double scale;
};

NormalizedFrame FrameOf(const TetMesh& mesh, const SymmetryGroup& group) {
  const Eigen::Vector3d lo = mesh.V.colwise().minCoeff(), hi = mesh.V.colwise().maxCoeff();
  return {GroupCentre(group, 0.5 * (lo + hi)), 0.5 * (hi - lo).norm()};
}

LoadDensity RandomPolynomialLoad(const TetMesh& mesh, const SymmetryGroup& group, unsigned seed) {
  const NormalizedFrame frame = FrameOf(mesh, group);
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal;
  // phi(q) = C m(q), m = the 10 monomials of degree <= 2.
  Eigen::Matrix<double, 3, 10> C;
  for (int j = 0; j < 10; ++j)
    for (int i = 0; i < 3; ++i) C(i, j) = normal(rng);
  return Symmetrize(group, [C, frame](const Eigen::Vector3d& x) {
    return Eigen::Vector3d(C * QuadraticMonomials((x - frame.centre) / frame.scale));
  });
}

// A sample of a smooth Gaussian random field, by random Fourier features: phi(q) =
// sqrt(2 / J) sum_j a_j cos(k_j . q + theta_j), J = 32, a_j ~ N(0, I), k_j ~ N(0, I / l^2),
// theta_j ~ U[0, 2 pi), approximating a field of squared-exponential covariance with correlation
// length l = 0.5 half bounding-box diagonals (Rahimi and Recht 2007); symmetrized.
LoadDensity RandomFieldLoad(const TetMesh& mesh, const SymmetryGroup& group, unsigned seed) {
  constexpr int kFeatures = 32;
  constexpr double kCorrelationLength = 0.5;
  const NormalizedFrame frame = FrameOf(mesh, group);
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> phase(0.0, 2.0 * M_PI);
  Eigen::Matrix<double, 3, kFeatures> amplitudes, wave_vectors;
  Eigen::Matrix<double, kFeatures, 1> phases;
  for (int j = 0; j < kFeatures; ++j) {
    for (int i = 0; i < 3; ++i) amplitudes(i, j) = normal(rng);
    for (int i = 0; i < 3; ++i) wave_vectors(i, j) = normal(rng) / kCorrelationLength;
    phases[j] = phase(rng);
  }
  amplitudes *= std::sqrt(2.0 / kFeatures);
  return Symmetrize(group, [amplitudes, wave_vectors, phases, frame](const Eigen::Vector3d& x) {
    const Eigen::Vector3d q = (x - frame.centre) / frame.scale;
    const Eigen::Matrix<double, kFeatures, 1> arguments = wave_vectors.transpose() * q + phases;
    return Eigen::Vector3d(amplitudes * arguments.array().cos().matrix());
  });
}

// The unit direction along the fixed set that the bumps and bands call axial: -z projected on
// the fixed set, or, where -z is (nearly) normal to it, whichever of -y and -x projects longer
// (-x for an axis along x, whose fixed set is normal to both -z and -y).
Eigen::Vector3d AxialDirection(const FixedSet& fs) {
  const Eigen::Matrix3d along = Eigen::Matrix3d::Identity() - fs.normal_projector;
  Eigen::Vector3d axial = along * Eigen::Vector3d(0, 0, -1);
  if (axial.norm() < 1e-6) {
    const Eigen::Vector3d y = along * Eigen::Vector3d(0, -1, 0);
    const Eigen::Vector3d x = along * Eigen::Vector3d(-1, 0, 0);
    axial = y.norm() >= x.norm() ? y : x;
  }
  return axial.normalized();
}

// A Gaussian bump of width 0.2 (tip: 0.1; in half bounding-box diagonals) at a random node (tip:
// in the outer quarter of the distance from the fixed set). Its direction, in the frame of the
// group's fixed set at the bump's centre, is one of: radial (away from the plane or axis), axial
// (along the fixed set, e.g. -z) or tangential, by seed modulo 3.
LoadDensity RandomBumpLoad(const TetMesh& mesh, const SymmetryGroup& group, unsigned seed,
                           bool tip) {
  const NormalizedFrame frame = FrameOf(mesh, group);
  const FixedSet fs = ComputeFixedSet(mesh, group);
  std::mt19937_64 rng(seed);
  // Centres favour the parts far from the plane or axis, where loads act in practice:
  // probability proportional to the squared distance from the fixed set (tips: only the nodes
  // in the outer quarter of that distance).
  std::vector<double> chance(mesh.num_nodes());
  for (int n = 0; n < mesh.num_nodes(); ++n) {
    const double d = (fs.normal_projector * (mesh.V.row(n).transpose() - fs.centre)).norm();
    chance[n] = tip && d < 0.75 * fs.max_distance ? 0.0 : d * d;
  }
  std::discrete_distribution<int> node(chance.begin(), chance.end());
  const Eigen::Vector3d centre = mesh.V.row(node(rng)).transpose();
  const Eigen::Vector3d radial = (fs.normal_projector * (centre - fs.centre)).normalized();
  const Eigen::Vector3d axial = AxialDirection(fs);
  const Eigen::Vector3d tangential = axial.cross(radial);
  const Eigen::Vector3d direction = seed % 3 == 0 ? radial : seed % 3 == 1 ? axial : tangential;
  const double width = (tip ? 0.1 : 0.2) * frame.scale;
  return Symmetrize(group, [centre, direction, width](const Eigen::Vector3d& x) {
    return Eigen::Vector3d(direction * std::exp(-(x - centre).squaredNorm() / (2 * width * width)));
  });
}

// Band load K (0 <= K < 9): a Gaussian band of the distance from the fixed set, centred at
// (1 + 2 floor(K / 3)) / 6 of the largest distance (width 1/6), pushing radially (away from the
// plane or axis), axially (as the bumps) or tangentially, by K modulo 3; symmetrized.
LoadDensity BandLoad(const FixedSet& fs, const SymmetryGroup& group, unsigned k) {
  const double centre = (1.0 + 2.0 * (k / 3)) / 6.0, width = 1.0 / 6.0;
  const Eigen::Vector3d axial = AxialDirection(fs);
  const int direction = static_cast<int>(k % 3);
  Eigen::Index column = 0;
  fs.normal_projector.colwise().norm().maxCoeff(&column);
  const Eigen::Vector3d in_plane = axial.cross(fs.normal_projector.col(column)).normalized();
  return Symmetrize(group, [fs, axial, in_plane, centre, width,
                            direction](const Eigen::Vector3d& x) {
    const Eigen::Vector3d r = fs.normal_projector * (x - fs.centre);
    const double d = r.norm() / fs.max_distance;
    if (!(d > 0)) return Eigen::Vector3d(Eigen::Vector3d::Zero());
    const double window = std::exp(-0.5 * (d - centre) * (d - centre) / (width * width));
    // Tangential: around the axis, or along the plane across the axial direction.
    const Eigen::Vector3d across = fs.axis.isZero() ? in_plane : Eigen::Vector3d(fs.axis.cross(r));
    const Eigen::Vector3d dir = direction == 0   ? Eigen::Vector3d(r / r.norm())
                                : direction == 1 ? axial
                                                 : Eigen::Vector3d(across.normalized());
    return Eigen::Vector3d(window * dir);
  });
}

}  // namespace

bool DiscretizeNamedLoads(const std::vector<std::string>& names, const TetMesh& mesh,
                          const SymmetryGroup& group, const Eigen::VectorXd& nodal_volumes,
                          const Eigen::VectorXd& boundary_areas, LoadIntegration integration,
                          Eigen::MatrixXd* loads, std::string* error) {
  std::vector<SymmetricLoad> parsed(names.size());
  for (size_t j = 0; j < names.size(); ++j) {
    if (!MakeSymmetricLoad(names[j], mesh, group, &parsed[j], error)) return false;
  }
  // One load per thread: the densities are functions of the position alone (a random field's
  // cosines make it 5 ms a load at 3k nodes, and the safeguard discretizes 120).
  const int num_loads = static_cast<int>(names.size());
  loads->resize(3 * mesh.num_nodes(), num_loads);
#pragma omp parallel for schedule(dynamic)
  for (int j = 0; j < num_loads; ++j) {
    loads->col(j) = DiscretizeLoad(mesh, parsed[j], nodal_volumes, boundary_areas, integration);
  }
  return true;
}

Eigen::VectorXd DiscretizeLoad(const TetMesh& mesh, const LoadDensity& density,
                               const Eigen::VectorXd& nodal_weights) {
  CHECK_EQ(nodal_weights.size(), mesh.num_nodes());
  Eigen::VectorXd f(3 * mesh.num_nodes());
  for (int n = 0; n < mesh.num_nodes(); ++n) {
    f.segment<3>(3 * n) = density(mesh.V.row(n).transpose()) * nodal_weights[n];
  }
  return f;
}

Eigen::VectorXd IntegrateBodyForce(const TetMesh& mesh, const LoadDensity& density) {
  // The symmetric 4-point rule of degree 2: barycentric (a, b, b, b) and its permutations,
  // weight V / 4 each.
  constexpr double a = 0.5854101966249685, b = 0.1381966011250105;
  Eigen::VectorXd f = Eigen::VectorXd::Zero(3 * mesh.num_nodes());
  for (int t = 0; t < mesh.num_tets(); ++t) {
    const Eigen::Matrix<double, 3, 4> X = TetCorners(mesh, t).transpose();
    Eigen::Matrix3d edges;
    for (int k = 0; k < 3; ++k) edges.col(k) = X.col(k + 1) - X.col(0);
    // |det| / 24 = V / 4 in one rounding (the runs of BUILD_NOTES.md were made with it).
    const double quarter_volume = std::abs(edges.determinant()) / 24.0;
    for (int q = 0; q < 4; ++q) {
      Eigen::Vector4d lambda = Eigen::Vector4d::Constant(b);
      lambda[q] = a;
      const Eigen::Vector3d value = density(X * lambda) * quarter_volume;
      for (int k = 0; k < 4; ++k) f.segment<3>(3 * mesh.T(t, k)) += lambda[k] * value;
    }
  }
  return f;
}

Eigen::VectorXd DiscretizeLoad(const TetMesh& mesh, const SymmetricLoad& load,
                               const Eigen::VectorXd& nodal_volumes,
                               const Eigen::VectorXd& boundary_areas, LoadIntegration integration) {
  if (load.measure == LoadMeasure::kBoundaryArea)
    return DiscretizeLoad(mesh, load.density, boundary_areas);
  return integration == LoadIntegration::kConsistent
             ? IntegrateBodyForce(mesh, load.density)
             : DiscretizeLoad(mesh, load.density, nodal_volumes);
}

bool ParseLoadIntegration(const std::string& text, LoadIntegration* integration) {
  if (text == "consistent") {
    *integration = LoadIntegration::kConsistent;
  } else if (text == "nodal") {
    *integration = LoadIntegration::kNodal;
  } else {
    return false;
  }
  return true;
}

double LoadSymmetryDefect(const TetMesh& mesh, const SymmetryGroup& group,
                          const LoadDensity& density) {
  double defect = 0, largest = 0;
  const std::vector<Isometry> elements = group.NonIdentityElements();
  for (int n = 0; n < mesh.num_nodes(); ++n) {
    const Eigen::Vector3d x = mesh.V.row(n).transpose();
    const Eigen::Vector3d b = density(x);
    largest = std::max(largest, b.norm());
    for (const Isometry& g : elements)
      defect = std::max(defect, (density(g.Apply(x)) - g.T * b).norm());
  }
  return largest > 0 ? defect / largest : 0.0;
}

bool MakeSymmetricLoad(const std::string& name, const TetMesh& mesh, const SymmetryGroup& group,
                       SymmetricLoad* load, std::string* error) {
  const FixedSet fs = ComputeFixedSet(mesh, group);
  load->name = name;
  const Eigen::Vector3d down(0, 0, -1);
  std::string end_load;  // down_ends, outward or spin, over the outer `extent` of the distance
  double extent = 0;
  if (ParseEndLoad(name, &end_load, &extent, error) && extent < 0) return false;
  std::string family;  // of a seeded load, "random:SEED" and the like
  // gravity and the end loads are symmetric under some groups only, so they are checked below;
  // the other loads are symmetrized, symmetric by construction under a closed group
  // (ValidateSymmetryGroup), and checking them would cost |G|^2 evaluations per node.
  const bool symmetric_by_construction = name != "gravity" && end_load.empty();
  if (name == "gravity") {
    load->density = [down](const Eigen::Vector3d&) { return down; };
  } else if (end_load == "down_ends") {
    load->density = [fs, extent, down](const Eigen::Vector3d& x) {
      return Eigen::Vector3d(EndsRamp(fs, extent, x) * down);
    };
  } else if (end_load == "outward") {
    load->density = [fs, extent](const Eigen::Vector3d& x) {
      const Eigen::Vector3d r = fs.normal_projector * (x - fs.centre);
      const double ramp = EndsRamp(fs, extent, x);
      return ramp > 0 ? Eigen::Vector3d(ramp * r.normalized()) : Eigen::Vector3d::Zero();
    };
  } else if (end_load == "spin") {
    if (fs.axis.isZero()) {
      *error =
          "load '" + name + "' needs a group with a rotation axis; '" + group.Name() + "' has none";
      return false;
    }
    load->density = [fs, extent](const Eigen::Vector3d& x) {
      const Eigen::Vector3d radial = fs.normal_projector * (x - fs.centre);
      const Eigen::Vector3d tangent = fs.axis.cross(radial);
      const double ramp = EndsRamp(fs, extent, x);
      return ramp > 0 ? Eigen::Vector3d(ramp * tangent.normalized()) : Eigen::Vector3d::Zero();
    };
  } else if (SeededFamily(name, &family)) {
    unsigned seed = 0;
    if (!ParseSeed(name.substr(family.size() + 1), &seed)) {
      *error = "load '" + name + "': expected " + family + ":SEED with SEED a non-negative integer";
      return false;
    }
    if (family == "field") {
      load->density = RandomFieldLoad(mesh, group, seed);
    } else if (family == "bump" || family == "tip") {
      load->density = RandomBumpLoad(mesh, group, seed, /*tip=*/family == "tip");
    } else {  // random, and surface: the same polynomial, per boundary area
      CHECK(family == "random" || family == "surface")
          << "SeededLoadFamilies() names '" << family << "', which no branch here makes";
      load->density = RandomPolynomialLoad(mesh, group, seed);
      if (family == "surface") load->measure = LoadMeasure::kBoundaryArea;
    }
  } else if (name.rfind("band:", 0) == 0) {
    unsigned k = 0;
    if (!ParseSeed(name.substr(5), &k) || k >= 9) {
      *error = "load '" + name + "': expected band:K with K in 0..8";
      return false;
    }
    load->density = BandLoad(fs, group, k);
  } else {
    *error = "unknown load '" + name +
             "'; expected gravity, down_ends, outward, spin (each of the last three optionally "
             "with :P), random:SEED, surface:SEED, field:SEED, bump:SEED, tip:SEED, band:K or all";
    return false;
  }
  if (symmetric_by_construction) return true;
  const double defect = LoadSymmetryDefect(mesh, group, load->density);
  if (defect > 1e-6) {
    *error = "load '" + name + "' is not symmetric under " + group.Name() + " (relative defect " +
             std::to_string(defect) + ")";
    return false;
  }
  return true;
}

const std::vector<std::string>& SeededLoadFamilies() {
  static const std::vector<std::string> families = {"random", "surface", "field", "bump", "tip"};
  return families;
}

bool IsSeededLoadFamily(const std::string& family) {
  const std::vector<std::string>& families = SeededLoadFamilies();
  return std::find(families.begin(), families.end(), family) != families.end();
}

std::vector<std::string> BandLoadNames(const TetMesh& mesh, const SymmetryGroup& group) {
  const FixedSet fs = ComputeFixedSet(mesh, group);
  std::vector<std::string> names;
  for (unsigned k = 0; k < 9; ++k) {
    const LoadDensity density = BandLoad(fs, group, k);
    double largest = 0;
    for (int n = 0; n < mesh.num_nodes(); ++n)
      largest = std::max(largest, density(mesh.V.row(n).transpose()).norm());
    if (largest > 1e-6) names.push_back("band:" + std::to_string(k));
  }
  return names;
}

std::vector<std::string> SymmetricLoadNames(const TetMesh& mesh, const SymmetryGroup& group) {
  std::vector<std::string> names;
  for (const char* name : {"gravity", "down_ends", "outward", "spin"}) {
    SymmetricLoad load;
    std::string ignored;
    if (MakeSymmetricLoad(name, mesh, group, &load, &ignored)) names.push_back(name);
  }
  return names;
}

}  // namespace symmat
