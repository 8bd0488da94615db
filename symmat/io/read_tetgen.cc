#include "symmat/io/read_tetgen.h"

#include <cmath>
#include <limits>
#include <new>
#include <string_view>

#include "symmat/io/read_file.h"
#include "symmat/io/text_scanner.h"

namespace symmat {

namespace {

using io_internal::ParseInt64;
using io_internal::Quote;

// The checked reads of a TetGen file: messages "name:line: ...".
class TetgenScanner : public io_internal::TokenReader {
 public:
  TetgenScanner(const std::string& bytes, const std::string& name, std::string* error)
      : TokenReader(bytes, '#', name, error) {}

  // An optional integer on the current line; *value is left unchanged if there is none.
  bool ReadOptionalInt(int64_t* value, const std::string& what) {
    std::string_view token;
    if (!NextTokenOnLine(&token)) return true;
    if (!ParseInt64(token, value)) return Fail("expected " + what + ", found " + Quote(token));
    return true;
  }

  // Checks that `count` items of at least `min_bytes` each fit in the rest of the file.
  bool CheckCount(int64_t count, int64_t min_bytes, const std::string& what) {
    if (count < 0 || count > std::numeric_limits<int>::max() ||
        static_cast<uint64_t>(count) > remaining() / min_bytes) {
      return Fail(what + " " + std::to_string(count) + " is out of range for this file");
    }
    return true;
  }

  bool CheckSmall(int64_t value, int64_t max, const std::string& what) {
    if (value < 0 || value > max) {
      return Fail(what + " " + std::to_string(value) + " is not between 0 and " +
                  std::to_string(max));
    }
    return true;
  }

  bool ExpectEnd() {
    std::string_view token;
    if (NextToken(&token)) return Fail("unexpected " + Quote(token) + " after the data");
    return true;
  }
};

bool ParseNodeFile(TetgenScanner* in, std::vector<double>* coordinates, int* base) {
  int64_t num_points = 0, dimension = 0, num_attributes = 0, num_markers = 0;
  if (!in->ReadInt(&num_points, "number of points") ||
      !in->ReadOptionalInt(&dimension, "dimension") ||
      !in->ReadOptionalInt(&num_attributes, "number of attributes") ||
      !in->ReadOptionalInt(&num_markers, "number of boundary markers")) {
    return false;
  }
  if (dimension != 3) return in->Fail("dimension " + std::to_string(dimension) + " is not 3");
  if (!in->CheckSmall(num_attributes, 1000, "number of attributes") ||
      !in->CheckSmall(num_markers, 1, "number of boundary markers")) {
    return false;
  }
  const int64_t tokens_each = 4 + num_attributes + num_markers;
  if (!in->CheckCount(num_points, 2 * tokens_each, "number of points")) return false;
  if (num_points == 0) return in->Fail("the file has no points");
  coordinates->reserve(3 * num_points);
  for (int64_t i = 0; i < num_points; ++i) {
    int64_t number = 0;
    if (!in->ReadInt(&number, "point number")) return false;
    if (i == 0) {
      if (number != 0 && number != 1) {
        return in->Fail("the first point is numbered " + std::to_string(number) +
                        "; numbering must start at 0 or 1");
      }
      *base = static_cast<int>(number);
    } else if (number != *base + i) {
      return in->Fail("point number " + std::to_string(number) + ", expected " +
                      std::to_string(*base + i) + " (points must be numbered consecutively)");
    }
    for (int d = 0; d < 3; ++d) {
      double x = 0;
      if (!in->ReadDouble(&x, "a coordinate of point " + std::to_string(number))) return false;
      if (!std::isfinite(x)) {
        return in->Fail("point " + std::to_string(number) + " has a non-finite coordinate");
      }
      coordinates->push_back(x);
    }
    double ignored = 0;
    for (int64_t a = 0; a < num_attributes; ++a) {
      if (!in->ReadDouble(&ignored, "an attribute of point " + std::to_string(number))) {
        return false;
      }
    }
    int64_t marker = 0;
    if (num_markers == 1 &&
        !in->ReadInt(&marker, "the boundary marker of point " + std::to_string(number))) {
      return false;
    }
  }
  return in->ExpectEnd();
}

bool ParseEleFile(TetgenScanner* in, int64_t num_points, int base, const std::string& node_name,
                  std::vector<int>* tets) {
  int64_t num_tets = 0, nodes_per_tet = 0, num_attributes = 0;
  if (!in->ReadInt(&num_tets, "number of tetrahedra") ||
      !in->ReadOptionalInt(&nodes_per_tet, "nodes per tetrahedron") ||
      !in->ReadOptionalInt(&num_attributes, "number of attributes")) {
    return false;
  }
  if (nodes_per_tet != 4) {
    return in->Fail(std::to_string(nodes_per_tet) +
                    " nodes per tetrahedron; only linear (4-node) tetrahedra are supported");
  }
  if (!in->CheckSmall(num_attributes, 1000, "number of attributes") ||
      !in->CheckCount(num_tets, 2 * (5 + num_attributes), "number of tetrahedra")) {
    return false;
  }
  tets->reserve(4 * num_tets);
  for (int64_t i = 0; i < num_tets; ++i) {
    int64_t number = 0;
    if (!in->ReadInt(&number, "tetrahedron number")) return false;
    for (int j = 0; j < 4; ++j) {
      int64_t point = 0;
      if (!in->ReadInt(&point, "a point of tetrahedron " + std::to_string(number))) return false;
      if (point < base || point - base >= num_points) {
        return in->Fail("tetrahedron " + std::to_string(number) + " references point " +
                        std::to_string(point) + ", which is not in " + node_name);
      }
      tets->push_back(static_cast<int>(point - base));
    }
    double ignored = 0;
    for (int64_t a = 0; a < num_attributes; ++a) {
      if (!in->ReadDouble(&ignored, "an attribute of tetrahedron " + std::to_string(number))) {
        return false;
      }
    }
  }
  return in->ExpectEnd();
}

bool Parse(const std::string& node_bytes, const std::string& node_name,
           const std::string& ele_bytes, const std::string& ele_name, TetMesh* mesh, int* base,
           std::string* error) {
  std::vector<double> coordinates;
  TetgenScanner node_in(node_bytes, node_name, error);
  if (!ParseNodeFile(&node_in, &coordinates, base)) return false;
  const int64_t num_points = static_cast<int64_t>(coordinates.size() / 3);
  std::vector<int> tets;
  TetgenScanner ele_in(ele_bytes, ele_name, error);
  if (!ParseEleFile(&ele_in, num_points, *base, node_name, &tets)) return false;
  mesh->V = Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>>(
      coordinates.data(), num_points, 3);
  mesh->T = Eigen::Map<const Eigen::Matrix<int, Eigen::Dynamic, 4, Eigen::RowMajor>>(
      tets.data(), static_cast<Eigen::Index>(tets.size() / 4), 4);
  return true;
}

bool EndsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

bool ParseTetgen(const std::string& node_bytes, const std::string& node_name,
                 const std::string& ele_bytes, const std::string& ele_name, TetMesh* mesh,
                 std::vector<std::string>* notes, std::string* error) {
  int base = 0;
  try {
    if (!Parse(node_bytes, node_name, ele_bytes, ele_name, mesh, &base, error)) return false;
  } catch (const std::bad_alloc&) {
    *error = node_name + ": out of memory while reading the mesh";
    return false;
  }
  if (notes != nullptr) {
    notes->push_back(node_name + ": point numbering starts at " + std::to_string(base));
  }
  return true;
}

bool ReadTetgen(const std::string& path, TetMesh* mesh, std::vector<std::string>* notes,
                std::string* error) {
  std::string stem = path;
  for (const char* extension : {".node", ".ele"}) {
    if (EndsWith(stem, extension)) stem.resize(stem.size() - std::string(extension).size());
  }
  const std::string node_name = stem + ".node", ele_name = stem + ".ele";
  std::string node_bytes, ele_bytes;
  return ReadFileToString(node_name, &node_bytes, error) &&
         ReadFileToString(ele_name, &ele_bytes, error) &&
         ParseTetgen(node_bytes, node_name, ele_bytes, ele_name, mesh, notes, error);
}

}  // namespace symmat
