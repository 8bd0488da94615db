#include "symmat/symmetry/symmetry_group.h"

#include <sstream>

namespace symmat {
namespace {

bool SameIsometry(const Isometry& a, const Isometry& b, double length_scale, double tolerance) {
  return (a.T - b.T).norm() <= 10 * tolerance &&
         (a.t - b.t).norm() <= 10 * tolerance * length_scale;
}

}  // namespace

bool ValidateSymmetryGroup(const SymmetryGroup& group, double length_scale, std::string* error,
                           double tolerance) {
  const std::vector<Isometry> elements = group.NonIdentityElements();
  std::ostringstream msg;
  if (elements.empty()) {
    *error = "symmetry group '" + group.Name() + "' has no non-identity element";
    return false;
  }
  const Isometry identity;
  for (size_t k = 0; k < elements.size(); ++k) {
    const Eigen::Matrix3d& T = elements[k].T;
    if (!T.allFinite() || !elements[k].t.allFinite()) {
      msg << "symmetry group '" << group.Name() << "': element " << k + 1 << " is not finite";
      *error = msg.str();
      return false;
    }
    const double defect = (T.transpose() * T - Eigen::Matrix3d::Identity()).norm();
    if (defect > tolerance) {
      msg << "symmetry group '" << group.Name() << "': element " << k + 1
          << " is not an isometry (|T^T T - I| = " << defect << ", tolerance " << tolerance << ")";
      *error = msg.str();
      return false;
    }
    if (SameIsometry(elements[k], identity, length_scale, tolerance)) {
      msg << "symmetry group '" << group.Name() << "': element " << k + 1 << " is the identity";
      *error = msg.str();
      return false;
    }
    for (size_t j = 0; j < k; ++j) {
      if (SameIsometry(elements[k], elements[j], length_scale, tolerance)) {
        msg << "symmetry group '" << group.Name() << "': elements " << j + 1 << " and " << k + 1
            << " are the same";
        *error = msg.str();
        return false;
      }
    }
  }
  for (size_t a = 0; a < elements.size(); ++a) {
    for (size_t b = 0; b < elements.size(); ++b) {
      const Isometry product = elements[a].Compose(elements[b]);
      bool found = SameIsometry(product, identity, length_scale, tolerance);
      for (size_t c = 0; c < elements.size() && !found; ++c) {
        found = SameIsometry(product, elements[c], length_scale, tolerance);
      }
      if (!found) {
        msg << "symmetry group '" << group.Name() << "' is not closed: element " << a + 1
            << " composed with element " << b + 1 << " is not in the group";
        *error = msg.str();
        return false;
      }
    }
  }
  return true;
}

Eigen::Vector3d GroupCentre(const SymmetryGroup& group, const Eigen::Vector3d& reference) {
  const std::vector<Isometry> elements = group.NonIdentityElements();
  Eigen::Vector3d sum = reference;
  for (const Isometry& g : elements) sum += g.Apply(reference);
  return sum / static_cast<double>(elements.size() + 1);
}

}  // namespace symmat
