#include "symmat/fem/fixed_regions.h"

#include <glog/logging.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace symmat {
namespace {

constexpr double kRelativeTolerance = 1e-9;

std::string Trim(const std::string& text) {
  const char* kSpace = " \t\n\r";
  const size_t begin = text.find_first_not_of(kSpace);
  if (begin == std::string::npos) return "";
  const size_t end = text.find_last_not_of(kSpace);
  return text.substr(begin, end - begin + 1);
}

std::vector<std::string> Split(const std::string& text, char separator) {
  std::vector<std::string> pieces;
  size_t begin = 0;
  while (true) {
    const size_t end = text.find(separator, begin);
    pieces.push_back(
        text.substr(begin, end == std::string::npos ? std::string::npos : end - begin));
    if (end == std::string::npos) return pieces;
    begin = end + 1;
  }
}

// The syntax of one kind: its name, the count of numbers in each ':'-separated group, and the
// form shown in messages.
struct KindSyntax {
  FixedRegion::Kind kind;
  const char* name;
  std::vector<int> group_sizes;
  const char* form;
};

const std::vector<KindSyntax>& Syntaxes() {
  static const std::vector<KindSyntax> syntaxes = {
      {FixedRegion::Kind::kBox, "box", {6}, "box:xmin,ymin,zmin,xmax,ymax,zmax"},
      {FixedRegion::Kind::kCylinder, "cylinder", {3, 3, 1}, "cylinder:px,py,pz:ax,ay,az:r"},
      {FixedRegion::Kind::kSphere, "sphere", {3, 1}, "sphere:cx,cy,cz:r"},
      {FixedRegion::Kind::kSlab, "slab", {3, 3, 1}, "slab:px,py,pz:nx,ny,nz:d"},
  };
  return syntaxes;
}

const KindSyntax& SyntaxOf(FixedRegion::Kind kind) {
  for (const KindSyntax& syntax : Syntaxes()) {
    if (syntax.kind == kind) return syntax;
  }
  LOG(FATAL) << "unknown FixedRegion::Kind";
}

bool ParseNumber(const std::string& token, double* value) {
  const std::string text = Trim(token);
  if (text.empty()) return false;
  char* end = nullptr;
  errno = 0;
  *value = std::strtod(text.c_str(), &end);
  return errno == 0 && end == text.c_str() + text.size() && std::isfinite(*value);
}

// Parses one region's text (already trimmed and non-empty).
bool ParseRegion(const std::string& text, FixedRegion* region, std::string* error) {
  const std::string where = "fixed region '" + text + "': ";
  const size_t colon = text.find(':');
  const std::string name = Trim(text.substr(0, colon));
  const KindSyntax* syntax = nullptr;
  for (const KindSyntax& candidate : Syntaxes()) {
    if (name == candidate.name) syntax = &candidate;
  }
  if (syntax == nullptr) {
    *error = where + "unknown kind '" + name + "'; expected one of box, cylinder, sphere, slab";
    return false;
  }
  const std::string expected = std::string("; expected ") + syntax->form;
  const std::vector<std::string> groups =
      colon == std::string::npos ? std::vector<std::string>() : Split(text.substr(colon + 1), ':');
  if (groups.size() != syntax->group_sizes.size()) {
    *error = where + "has " + std::to_string(groups.size()) + " ':'-separated group(s) of numbers" +
             expected;
    return false;
  }
  std::vector<double> numbers;
  for (size_t g = 0; g < groups.size(); ++g) {
    const std::vector<std::string> tokens = Split(groups[g], ',');
    if (static_cast<int>(tokens.size()) != syntax->group_sizes[g]) {
      *error = where + "group " + std::to_string(g + 1) + " has " + std::to_string(tokens.size()) +
               " number(s), not " + std::to_string(syntax->group_sizes[g]) + expected;
      return false;
    }
    for (const std::string& token : tokens) {
      double value;
      if (!ParseNumber(token, &value)) {
        *error = where + "'" + Trim(token) + "' is not a finite number" + expected;
        return false;
      }
      numbers.push_back(value);
    }
  }

  region->kind = syntax->kind;
  region->spec = text;
  region->a = Eigen::Vector3d(numbers[0], numbers[1], numbers[2]);
  region->b.setZero();
  region->r = 0.0;
  switch (syntax->kind) {
    case FixedRegion::Kind::kBox: {
      region->b = Eigen::Vector3d(numbers[3], numbers[4], numbers[5]);
      const char* kAxes[3] = {"x", "y", "z"};
      for (int i = 0; i < 3; ++i) {
        if (region->a[i] > region->b[i]) {
          *error = where + kAxes[i] + "min > " + kAxes[i] + "max" + expected + " with min <= max";
          return false;
        }
      }
      return true;
    }
    case FixedRegion::Kind::kCylinder:
    case FixedRegion::Kind::kSlab: {
      const char* direction = syntax->kind == FixedRegion::Kind::kSlab ? "normal" : "axis";
      const char* length = syntax->kind == FixedRegion::Kind::kSlab ? "distance d" : "radius r";
      region->b = Eigen::Vector3d(numbers[3], numbers[4], numbers[5]);
      region->r = numbers[6];
      if (region->b.norm() == 0.0) {
        *error =
            where + "the " + direction + " is zero" + expected + " with a nonzero " + direction;
        return false;
      }
      region->b.normalize();
      if (region->r < 0.0) {
        *error = where + "the " + length + " is negative" + expected + " with " + length + " >= 0";
        return false;
      }
      return true;
    }
    case FixedRegion::Kind::kSphere:
      region->r = numbers[3];
      if (region->r < 0.0) {
        *error = where + "the radius r is negative" + expected + " with r >= 0";
        return false;
      }
      return true;
  }
  return true;
}

// The shortest of %.15g .. %.17g that reads back as value.
std::string RoundTrip(double value) {
  char buffer[32];
  for (int digits = 15; digits <= 17; ++digits) {
    std::snprintf(buffer, sizeof(buffer), "%.*g", digits, value);
    if (std::strtod(buffer, nullptr) == value) break;
  }
  return buffer;
}

std::string Join(const std::vector<double>& numbers) {
  std::string text;
  for (size_t i = 0; i < numbers.size(); ++i) text += (i ? "," : "") + RoundTrip(numbers[i]);
  return text;
}

std::vector<double> Coordinates(const Eigen::Vector3d& x) { return {x.x(), x.y(), x.z()}; }

}  // namespace

bool FixedRegion::Contains(const Eigen::Vector3d& x) const {
  double size = std::max(x.lpNorm<Eigen::Infinity>(), a.lpNorm<Eigen::Infinity>());
  if (kind == Kind::kBox) size = std::max(size, b.lpNorm<Eigen::Infinity>());
  size = std::max(size, r);
  const double tolerance = kRelativeTolerance * size;
  switch (kind) {
    case Kind::kBox:
      return ((x - a).array() >= -tolerance).all() && ((b - x).array() >= -tolerance).all();
    case Kind::kCylinder: {
      const Eigen::Vector3d v = x - a;
      return (v - v.dot(b) * b).norm() <= r + tolerance;
    }
    case Kind::kSphere:
      return (x - a).norm() <= r + tolerance;
    case Kind::kSlab:
      return std::abs((x - a).dot(b)) <= r + tolerance;
  }
  return false;
}

bool ParseFixedRegions(const std::string& spec, std::vector<FixedRegion>* regions,
                       std::string* error) {
  CHECK(regions != nullptr);
  CHECK(error != nullptr);
  regions->clear();
  if (Trim(spec).empty()) {
    *error =
        "the fixed-region spec is empty; expected one or more regions separated by ';', "
        "each box:xmin,ymin,zmin,xmax,ymax,zmax, cylinder:px,py,pz:ax,ay,az:r, "
        "sphere:cx,cy,cz:r or slab:px,py,pz:nx,ny,nz:d";
    return false;
  }
  for (const std::string& piece : Split(spec, ';')) {
    const std::string text = Trim(piece);
    if (text.empty()) {
      *error = "fixed-region spec '" + spec +
               "' has an empty region (';' at an end or twice in a row); expected regions "
               "separated by single ';'";
      regions->clear();
      return false;
    }
    FixedRegion region;
    if (!ParseRegion(text, &region, error)) {
      regions->clear();
      return false;
    }
    regions->push_back(region);
  }
  return true;
}

bool SelectFixedNodes(const TetMesh& mesh, const std::vector<FixedRegion>& regions,
                      std::vector<bool>* node_is_fixed, std::string* error) {
  CHECK(node_is_fixed != nullptr);
  CHECK(error != nullptr);
  node_is_fixed->assign(mesh.num_nodes(), false);
  if (regions.empty()) {
    *error = "no fixed region: nothing is fixed, K would be singular (rigid motions are free)";
    return false;
  }
  for (const FixedRegion& region : regions) {
    int caught = 0;
    for (int n = 0; n < mesh.num_nodes(); ++n) {
      if (region.Contains(mesh.V.row(n).transpose())) {
        (*node_is_fixed)[n] = true;
        ++caught;
      }
    }
    if (caught == 0) {
      std::ostringstream message;
      message << "fixed region '"
              << (region.spec.empty() ? FixedRegionsToString({region}) : region.spec)
              << "' contains no mesh node";
      if (mesh.num_nodes() > 0) {
        message << " (the mesh spans [" << mesh.V.colwise().minCoeff() << "] to ["
                << mesh.V.colwise().maxCoeff() << "])";
      }
      *error = message.str();
      return false;
    }
  }
  return true;
}

std::string FixedRegionsToString(const std::vector<FixedRegion>& regions) {
  std::string text;
  for (size_t k = 0; k < regions.size(); ++k) {
    const FixedRegion& region = regions[k];
    if (k) text += ";";
    text += std::string(SyntaxOf(region.kind).name) + ":" + Join(Coordinates(region.a));
    switch (region.kind) {
      case FixedRegion::Kind::kBox:
        text += "," + Join(Coordinates(region.b));
        break;
      case FixedRegion::Kind::kCylinder:
      case FixedRegion::Kind::kSlab:
        text += ":" + Join(Coordinates(region.b)) + ":" + RoundTrip(region.r);
        break;
      case FixedRegion::Kind::kSphere:
        text += ":" + RoundTrip(region.r);
        break;
    }
  }
  return text;
}

}  // namespace symmat
