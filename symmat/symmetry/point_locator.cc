#include "symmat/symmetry/point_locator.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glog/logging.h>

namespace symmat {
namespace {

constexpr double kInsideTolerance = 1e-10;

// Barycentric weights of the point of triangle (a, b, c) closest to p (Ericson, "Real-Time
// Collision Detection", section 5.1.5: Voronoi regions of the vertices, edges and face).
Eigen::Vector3d ClosestPointWeights(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                    const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return {1, 0, 0};
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return {0, 1, 0};
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) {
    const double v = d1 / (d1 - d3);
    return {1 - v, v, 0};
  }
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return {0, 0, 1};
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) {
    const double w = d2 / (d2 - d6);
    return {1 - w, 0, w};
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return {0, 1 - w, w};
  }
  const double denom = 1.0 / (va + vb + vc);
  const double v = vb * denom, w = vc * denom;
  return {1 - v - w, v, w};
}

}  // namespace

Eigen::Vector3i PointLocator::Grid::CellOf(const Eigen::Vector3d& x) const {
  Eigen::Vector3i c;
  for (int i = 0; i < 3; ++i) {
    const double f = std::floor((x[i] - origin[i]) / cell);
    c[i] = static_cast<int>(std::clamp(f, 0.0, static_cast<double>(dims[i] - 1)));
  }
  return c;
}

PointLocator::PointLocator(const TetMesh& mesh, const Eigen::MatrixX3i& boundary_triangles)
    : mesh_(mesh), triangles_(boundary_triangles) {
  CHECK_GT(mesh.num_tets(), 0);
  const int num_tets = mesh.num_tets();
  inverse_edges_.resize(num_tets);
  std::vector<Eigen::AlignedBox3d> tet_boxes(num_tets);
  for (int t = 0; t < num_tets; ++t) {
    const Eigen::Vector3d x0 = mesh.V.row(mesh.T(t, 0));
    Eigen::Matrix3d D;
    for (int j = 0; j < 3; ++j) D.col(j) = mesh.V.row(mesh.T(t, j + 1)).transpose() - x0;
    inverse_edges_[t] = D.inverse();
    for (int j = 0; j < 4; ++j) tet_boxes[t].extend(mesh.V.row(mesh.T(t, j)).transpose());
    bounds_.extend(tet_boxes[t]);
  }
  std::vector<Eigen::AlignedBox3d> triangle_boxes(triangles_.rows());
  for (int f = 0; f < triangles_.rows(); ++f) {
    for (int j = 0; j < 3; ++j) triangle_boxes[f].extend(mesh.V.row(triangles_(f, j)).transpose());
  }
  // About two tets per cell, at most 512 cells along an axis.
  const Eigen::Vector3d extent = bounds_.sizes().cwiseMax(1e-12 * bounds_.sizes().maxCoeff());
  const double cell = std::max(std::cbrt(extent.prod() / num_tets * 2.0), extent.maxCoeff() / 512);
  tet_grid_.origin = triangle_grid_.origin = bounds_.min();
  tet_grid_.cell = triangle_grid_.cell = cell;
  for (int i = 0; i < 3; ++i) {
    tet_grid_.dims[i] = std::max(1, static_cast<int>(std::ceil(extent[i] / cell)));
  }
  triangle_grid_.dims = tet_grid_.dims;
  BuildGrid(tet_boxes, &tet_grid_);
  BuildGrid(triangle_boxes, &triangle_grid_);
}

void PointLocator::BuildGrid(const std::vector<Eigen::AlignedBox3d>& boxes, Grid* grid) const {
  const int num_cells = grid->dims.prod();
  std::vector<int> count(num_cells + 1, 0);
  auto for_each_cell = [&](const Eigen::AlignedBox3d& box, auto&& visit) {
    const Eigen::Vector3i lo = grid->CellOf(box.min()), hi = grid->CellOf(box.max());
    for (int z = lo.z(); z <= hi.z(); ++z)
      for (int y = lo.y(); y <= hi.y(); ++y)
        for (int x = lo.x(); x <= hi.x(); ++x) visit(grid->Index({x, y, z}));
  };
  for (const auto& box : boxes) for_each_cell(box, [&](int c) { ++count[c + 1]; });
  for (int c = 0; c < num_cells; ++c) count[c + 1] += count[c];
  grid->start = count;
  grid->items.resize(count[num_cells]);
  std::vector<int> fill(count.begin(), count.end() - 1);
  for (size_t i = 0; i < boxes.size(); ++i) {
    for_each_cell(boxes[i], [&](int c) { grid->items[fill[c]++] = static_cast<int>(i); });
  }
}

bool PointLocator::TetWeights(int t, const Eigen::Vector3d& y, Eigen::Vector4d* weights) const {
  const Eigen::Vector3d l = inverse_edges_[t] * (y - mesh_.V.row(mesh_.T(t, 0)).transpose());
  *weights << 1.0 - l.sum(), l.x(), l.y(), l.z();
  return weights->minCoeff() >= -kInsideTolerance;
}

void PointLocator::NearestOnTriangle(int f, const Eigen::Vector3d& y, double* distance,
                                     Eigen::Vector3d* weights) const {
  const Eigen::Vector3d a = mesh_.V.row(triangles_(f, 0)), b = mesh_.V.row(triangles_(f, 1)),
                        c = mesh_.V.row(triangles_(f, 2));
  *weights = ClosestPointWeights(y, a, b, c);
  *distance = (y - ((*weights)[0] * a + (*weights)[1] * b + (*weights)[2] * c)).norm();
}

void PointLocator::KeepIfDeeper(int t, const Eigen::Vector3d& y, double* depth,
                                PointLocation* location) const {
  Eigen::Vector4d w;
  if (!TetWeights(t, y, &w) || !(w.minCoeff() > *depth)) return;
  *depth = w.minCoeff();
  location->inside = true;
  location->element = t;
  location->weights = w;
  for (int j = 0; j < 4; ++j) location->nodes[j] = mesh_.T(t, j);
}

void PointLocator::KeepIfNearer(int f, const Eigen::Vector3d& y, double* distance,
                                PointLocation* location) const {
  double d;
  Eigen::Vector3d w;
  NearestOnTriangle(f, y, &d, &w);
  if (!(d < *distance || (d == *distance && f < location->element))) return;
  *distance = d;
  location->element = f;
  location->weights << w, 0.0;
  for (int j = 0; j < 3; ++j) location->nodes[j] = triangles_(f, j);
  location->nodes[3] = location->nodes[2];
}

PointLocation PointLocator::Locate(const Eigen::Vector3d& y) const {
  PointLocation location;
  const double slack = 1e-9 * bounds_.sizes().norm();
  if (bounds_.exteriorDistance(y) <= slack) {
    // Among the tets that contain y, the one it is deepest in (a deterministic tie-break on
    // shared faces: the smallest index among equal depths).
    const int cell = tet_grid_.Index(tet_grid_.CellOf(y));
    double best_depth = -std::numeric_limits<double>::infinity();
    for (int i = tet_grid_.start[cell]; i < tet_grid_.start[cell + 1]; ++i)
      KeepIfDeeper(tet_grid_.items[i], y, &best_depth, &location);
    if (location.inside) return location;
  }
  CHECK_GT(triangles_.rows(), 0) << "point outside the mesh and no boundary triangles given";
  // Nearest boundary triangle: widen a cube of cells around y until the best distance found is
  // no larger than the cube's inner radius, so no unvisited triangle can be nearer.
  const Eigen::Vector3i centre = triangle_grid_.CellOf(y);
  double best = std::numeric_limits<double>::infinity();
  for (int ring = 0;; ++ring) {
    const Eigen::Vector3i lo = (centre.array() - ring).max(0);
    const Eigen::Vector3i hi = (centre.array() + ring).min(triangle_grid_.dims.array() - 1);
    for (int z = lo.z(); z <= hi.z(); ++z)
      for (int yy = lo.y(); yy <= hi.y(); ++yy)
        for (int x = lo.x(); x <= hi.x(); ++x) {
          const bool on_shell = ring == 0 || z == centre.z() - ring || z == centre.z() + ring ||
                                yy == centre.y() - ring || yy == centre.y() + ring ||
                                x == centre.x() - ring || x == centre.x() + ring;
          if (!on_shell) continue;
          const int cell = triangle_grid_.Index({x, yy, z});
          for (int i = triangle_grid_.start[cell]; i < triangle_grid_.start[cell + 1]; ++i)
            KeepIfNearer(triangle_grid_.items[i], y, &best, &location);
        }
    const bool covers_grid =
        (lo.array() == 0).all() && (hi.array() == triangle_grid_.dims.array() - 1).all();
    if (covers_grid || best <= ring * triangle_grid_.cell) break;
  }
  location.distance = best;
  return location;
}

PointLocation PointLocator::LocateBruteForce(const Eigen::Vector3d& y) const {
  PointLocation location;
  double best_depth = -std::numeric_limits<double>::infinity();
  for (int t = 0; t < mesh_.num_tets(); ++t) KeepIfDeeper(t, y, &best_depth, &location);
  if (location.inside) return location;
  double best = std::numeric_limits<double>::infinity();
  for (int f = 0; f < triangles_.rows(); ++f) KeepIfNearer(f, y, &best, &location);
  location.distance = best;
  return location;
}

}  // namespace symmat
