#include "symmat/symmetry/parse_symmetry.h"

#include <cmath>
#include <cstdlib>
#include <vector>

#include "symmat/symmetry/builtin_groups.h"

namespace symmat {
namespace {

std::vector<std::string> Split(const std::string& s, char sep) {
  std::vector<std::string> parts;
  size_t start = 0;
  while (true) {
    const size_t end = s.find(sep, start);
    parts.push_back(s.substr(start, end == std::string::npos ? std::string::npos : end - start));
    if (end == std::string::npos) return parts;
    start = end + 1;
  }
}

bool ParseNumber(const std::string& text, double* value) {
  if (text.empty()) return false;
  char* end = nullptr;
  *value = std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size() && std::isfinite(*value);
}

bool ParseVector(const std::string& text, Eigen::Vector3d* v) {
  const std::vector<std::string> parts = Split(text, ',');
  if (parts.size() != 3) return false;
  for (int i = 0; i < 3; ++i) {
    if (!ParseNumber(parts[i], &(*v)[i])) return false;
  }
  return true;
}

bool ParseOrder(const std::string& text, int* n) {
  double value;
  if (!ParseNumber(text, &value) || value != std::floor(value) || value > 1e6) return false;
  *n = static_cast<int>(value);
  return true;
}

}  // namespace

bool ParseSymmetry(const std::string& spec, std::unique_ptr<SymmetryGroup>* group,
                   std::string* error) {
  const std::vector<std::string> f = Split(spec, ':');
  const std::string kind = f[0];
  auto fail = [&](const std::string& what) {
    *error = "symmetry '" + spec + "': " + what;
    return false;
  };
  auto direction = [&](const std::string& text, const char* name, Eigen::Vector3d* v) {
    if (!ParseVector(text, v)) return fail(std::string(name) + " must be three numbers x,y,z");
    if (!(v->stableNorm() > 0)) return fail(std::string(name) + " must be non-zero");
    return true;
  };
  Eigen::Vector3d p, a, m;
  int n = 0;
  if (kind == "reflection") {
    if (f.size() != 3) return fail("expected reflection:px,py,pz:nx,ny,nz");
    if (!ParseVector(f[1], &p)) return fail("point must be three numbers x,y,z");
    if (!direction(f[2], "normal", &a)) return false;
    *group = std::make_unique<Reflection>(p, a);
    return true;
  }
  if (kind == "cyclic" || kind == "dihedral") {
    const bool dihedral = kind == "dihedral";
    if (f.size() != (dihedral ? 5u : 4u)) {
      return fail(dihedral ? "expected dihedral:px,py,pz:ax,ay,az:n:mx,my,mz"
                           : "expected cyclic:px,py,pz:ax,ay,az:n");
    }
    if (!ParseVector(f[1], &p)) return fail("point must be three numbers x,y,z");
    if (!direction(f[2], "axis", &a)) return false;
    if (!ParseOrder(f[3], &n)) return fail("order n must be an integer");
    if (n < 2) return fail("order n must be at least 2, got " + f[3]);
    if (!dihedral) {
      *group = std::make_unique<CyclicRotation>(p, a, n);
      return true;
    }
    if (!direction(f[4], "mirror normal", &m)) return false;
    if (std::abs((a / a.stableNorm()).dot(m / m.stableNorm())) > 1e-9) {
      return fail("mirror normal must be perpendicular to the axis");
    }
    *group = std::make_unique<Dihedral>(p, a, n, m);
    return true;
  }
  return fail("unknown kind '" + kind + "'; expected reflection, cyclic or dihedral");
}

}  // namespace symmat
