#include "symmat/mesh/validate_mesh.h"

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <new>

namespace symmat {

namespace {

constexpr double kDegenerateVolumeTolerance = 1e-12;
constexpr double kDuplicateTolerance = 1e-12;

std::string NodeName(int n) { return "node " + std::to_string(n); }
std::string ElementName(int e) { return "element " + std::to_string(e); }

bool CheckCoordinates(const std::string& source, const TetMesh& mesh, std::string* error) {
  for (int n = 0; n < mesh.num_nodes(); ++n) {
    if (!mesh.V.row(n).allFinite()) {
      *error = source + ": " + NodeName(n) + " has a non-finite coordinate";
      return false;
    }
  }
  return true;
}

// Checks element e and stores whether it is inverted.
bool CheckElement(const std::string& source, const TetMesh& mesh, int e, bool* inverted,
                  std::string* error) {
  for (int j = 0; j < 4; ++j) {
    const int n = mesh.T(e, j);
    if (n < 0 || n >= mesh.num_nodes()) {
      *error = source + ": " + ElementName(e) + " references node " + std::to_string(n) +
               ", but the mesh has " + std::to_string(mesh.num_nodes()) + " nodes";
      return false;
    }
    for (int k = 0; k < j; ++k) {
      if (mesh.T(e, k) == n) {
        *error = source + ": " + ElementName(e) + " uses " + NodeName(n) + " twice";
        return false;
      }
    }
  }
  const Eigen::RowVector3d x0 = mesh.V.row(mesh.T(e, 0));
  Eigen::Matrix3d D;
  for (int j = 0; j < 3; ++j) D.row(j) = mesh.V.row(mesh.T(e, j + 1)) - x0;
  double longest_edge = 0;
  for (int j = 0; j < 4; ++j) {
    for (int k = j + 1; k < 4; ++k) {
      longest_edge =
          std::max(longest_edge, (mesh.V.row(mesh.T(e, j)) - mesh.V.row(mesh.T(e, k))).norm());
    }
  }
  const double six_volume = D.determinant();
  if (!(std::abs(six_volume) > kDegenerateVolumeTolerance * std::pow(longest_edge, 3))) {
    *error = source + ": " + ElementName(e) + " is degenerate (zero volume)";
    return false;
  }
  *inverted = six_volume < 0;
  return true;
}

// Counts nodes lying within `tolerance` of a lower-numbered node, using a lattice of cells of
// size `tolerance`: coinciding nodes are in the same or neighbouring cells.
int CountDuplicateNodes(const Eigen::MatrixX3d& V, double tolerance, int* example,
                        int* example_of) {
  using Cell = std::array<int64_t, 3>;
  const Eigen::RowVector3d lo = V.colwise().minCoeff();
  std::vector<std::pair<Cell, int>> cells(V.rows());
  for (int n = 0; n < V.rows(); ++n) {
    for (int d = 0; d < 3; ++d) {
      cells[n].first[d] = static_cast<int64_t>(std::floor((V(n, d) - lo(d)) / tolerance));
    }
    cells[n].second = n;
  }
  std::sort(cells.begin(), cells.end());
  int count = 0;
  *example = -1;
  for (int n = 0; n < V.rows(); ++n) {
    Cell home;
    for (int d = 0; d < 3; ++d) {
      home[d] = static_cast<int64_t>(std::floor((V(n, d) - lo(d)) / tolerance));
    }
    int match = -1;
    for (int dx = -1; dx <= 1 && match < 0; ++dx) {
      for (int dy = -1; dy <= 1 && match < 0; ++dy) {
        for (int dz = -1; dz <= 1 && match < 0; ++dz) {
          const Cell cell = {home[0] + dx, home[1] + dy, home[2] + dz};
          auto it = std::lower_bound(cells.begin(), cells.end(), std::make_pair(cell, 0));
          for (; it != cells.end() && it->first == cell && it->second < n; ++it) {
            if ((V.row(it->second) - V.row(n)).norm() <= tolerance) {
              match = it->second;
              break;
            }
          }
        }
      }
    }
    if (match >= 0) {
      if (count == 0) {
        *example = n;
        *example_of = match;
      }
      ++count;
    }
  }
  return count;
}

bool Validate(const std::string& source, TetMesh* mesh, MeshValidationReport* report,
              std::string* error) {
  if (mesh->num_tets() == 0) {
    *error = source + ": the mesh has no tetrahedra";
    return false;
  }
  if (!CheckCoordinates(source, *mesh, error)) return false;
  std::vector<int> inverted;
  for (int e = 0; e < mesh->num_tets(); ++e) {
    bool is_inverted = false;
    if (!CheckElement(source, *mesh, e, &is_inverted, error)) return false;
    if (is_inverted) inverted.push_back(e);
  }

  for (int e : inverted) std::swap(mesh->T(e, 2), mesh->T(e, 3));
  report->num_reoriented = static_cast<int>(inverted.size());
  if (!inverted.empty()) {
    report->warnings.push_back(source + ": reoriented " + std::to_string(inverted.size()) +
                               " inverted elements (first: " + ElementName(inverted[0]) + ")");
  }

  const double diagonal = (mesh->V.colwise().maxCoeff() - mesh->V.colwise().minCoeff()).norm();
  const double tolerance = kDuplicateTolerance * diagonal;
  int duplicate = -1, duplicate_of = -1;
  // A bounding box too large (or small) for doubles has no usable tolerance; skip the check.
  if (tolerance > 0 && std::isfinite(tolerance)) {
    report->num_duplicate_nodes =
        CountDuplicateNodes(mesh->V, tolerance, &duplicate, &duplicate_of);
  }
  if (report->num_duplicate_nodes > 0) {
    report->warnings.push_back(source + ": " + std::to_string(report->num_duplicate_nodes) +
                               " duplicate nodes (first: " + NodeName(duplicate) +
                               " coincides with " + NodeName(duplicate_of) + ")");
  }

  std::vector<bool> used(mesh->num_nodes(), false);
  for (int e = 0; e < mesh->num_tets(); ++e) {
    for (int j = 0; j < 4; ++j) used[mesh->T(e, j)] = true;
  }
  const auto first_unused = std::find(used.begin(), used.end(), false);
  report->num_unreferenced_nodes = static_cast<int>(std::count(used.begin(), used.end(), false));
  if (report->num_unreferenced_nodes > 0) {
    report->warnings.push_back(source + ": " + std::to_string(report->num_unreferenced_nodes) +
                               " nodes are not used by any element (first: " +
                               NodeName(static_cast<int>(first_unused - used.begin())) + ")");
  }
  return true;
}

}  // namespace

bool ValidateMesh(const std::string& source_name, TetMesh* mesh, MeshValidationReport* report,
                  std::string* error) {
  *report = MeshValidationReport();
  try {
    return Validate(source_name, mesh, report, error);
  } catch (const std::bad_alloc&) {
    *error = source_name + ": out of memory while validating the mesh";
    return false;
  }
}

}  // namespace symmat
