#include "symmat/scene/static_setup.h"

#include <algorithm>
#include <sstream>

#include "symmat/fem/nodal_weights.h"
#include "symmat/fem/sparse_cholesky.h"

namespace symmat {
namespace {

double BoundingBoxDiagonal(const TetMesh& mesh) {
  return (mesh.V.colwise().maxCoeff() - mesh.V.colwise().minCoeff()).norm();
}

// Whether the set of fixed nodes comes from regions that the group maps onto themselves: every
// fixed node's images must lie in some region again.
bool CheckFixedRegionsSymmetric(const TetMesh& mesh, const SymmetryGroup& group,
                                const std::vector<FixedRegion>& regions,
                                const std::vector<bool>& node_is_fixed, std::string* error) {
  const std::vector<Isometry> elements = group.NonIdentityElements();
  for (int n = 0; n < mesh.num_nodes(); ++n) {
    if (!node_is_fixed[n]) continue;
    for (const Isometry& g : elements) {
      const Eigen::Vector3d y = g.Apply(mesh.V.row(n).transpose());
      const bool inside = std::any_of(regions.begin(), regions.end(),
                                      [&](const FixedRegion& r) { return r.Contains(y); });
      if (!inside) {
        std::ostringstream msg;
        msg << "the fixed regions '" << FixedRegionsToString(regions)
            << "' are not symmetric under " << group.Name() << ": fixed node " << n
            << " maps to (" << y.transpose() << "), outside every region";
        *error = msg.str();
        return false;
      }
    }
  }
  return true;
}

}  // namespace

std::unique_ptr<StaticSetup> StaticSetup::Create(const TetMesh& mesh, const SymmetryGroup& group,
                                                 const std::vector<FixedRegion>& fixed_regions,
                                                 const MaterialParameters& material,
                                                 std::vector<std::string>* warnings,
                                                 std::string* error) {
  const double diagonal = BoundingBoxDiagonal(mesh);
  if (!ValidateSymmetryGroup(group, diagonal, error)) return nullptr;
  if (!(material.youngs_modulus > 0) || !(material.poisson_ratio > -1 && material.poisson_ratio < 0.5) ||
      !(material.density > 0)) {
    std::ostringstream msg;
    msg << "material: need youngs_modulus > 0, -1 < poisson_ratio < 0.5 and density > 0; got E = "
        << material.youngs_modulus << ", nu = " << material.poisson_ratio << ", density = " << material.density;
    *error = msg.str();
    return nullptr;
  }
  std::unique_ptr<StaticSetup> setup(new StaticSetup(mesh, group));
  setup->material_ = material;
  setup->boundary_ = ExtractBoundarySurface(mesh);
  if (!SelectFixedNodes(mesh, fixed_regions, &setup->node_is_fixed_, error)) return nullptr;
  if (!CheckFixedRegionsSymmetric(mesh, group, fixed_regions, setup->node_is_fixed_, error)) return nullptr;
  setup->locator_ = std::make_unique<PointLocator>(mesh, setup->boundary_.F);

  // How far the boundary is from invariant: images of boundary nodes that leave the mesh.
  double defect = 0;
  for (int n : setup->boundary_.nodes) {
    for (const Isometry& g : group.NonIdentityElements()) {
      const PointLocation at = setup->locator_->Locate(g.Apply(mesh.V.row(n).transpose()));
      if (!at.inside) defect = std::max(defect, at.distance);
    }
  }
  setup->boundary_symmetry_defect_ = defect / diagonal;
  if (setup->boundary_symmetry_defect_ > 0.05) {
    std::ostringstream msg;
    msg << "the mesh is far from symmetric under " << group.Name() << ": a boundary node's image lies "
        << defect << " outside the mesh (" << 100 * setup->boundary_symmetry_defect_
        << "% of the bounding-box diagonal; the limit is 5%). Check the symmetry's point and axis";
    *error = msg.str();
    return nullptr;
  }
  if (setup->boundary_symmetry_defect_ > 0.005 && warnings != nullptr) {
    std::ostringstream msg;
    msg << "the mesh boundary is not quite symmetric under " << group.Name() << ": images of boundary nodes lie up to "
        << 100 * setup->boundary_symmetry_defect_ << "% of the bounding-box diagonal outside the mesh";
    warnings->push_back(msg.str());
  }

  const DofMap dofs = MakeDofMap(mesh.num_nodes(), setup->node_is_fixed_);
  setup->assembler_ = std::make_unique<StiffnessAssembler>(mesh, dofs, material.youngs_modulus,
                                                           material.poisson_ratio);
  setup->nodal_volumes_ = NodalVolumes(mesh);
  setup->tet_volumes_ = TetVolumes(mesh);
  AsymmetryOperatorOptions options;
  options.samples = SampleSet::kBoundaryNodes;
  setup->boundary_operator_ = BuildAsymmetryOperator(mesh, setup->boundary_.F, *setup->locator_, group, options);
  options.samples = SampleSet::kAllNodes;
  setup->volume_operator_ = BuildAsymmetryOperator(mesh, setup->boundary_.F, *setup->locator_, group, options);
  options.restrict_to_domain = false;
  setup->node_operator_ = BuildAsymmetryOperator(mesh, setup->boundary_.F, *setup->locator_, group, options);
  return setup;
}

int StaticSetup::num_fixed_nodes() const {
  return static_cast<int>(std::count(node_is_fixed_.begin(), node_is_fixed_.end(), true));
}

Eigen::VectorXd StaticSetup::FreeDofVolumes() const {
  const DofMap& d = dofs();
  Eigen::VectorXd v(d.num_free());
  for (int i = 0; i < d.num_free(); ++i) v[i] = nodal_volumes_[d.free_to_full[i] / 3];
  return v;
}

bool StaticSetup::Solve(const Eigen::VectorXd& s, const Eigen::MatrixXd& loads,
                        Eigen::MatrixXd* displacements, std::string* error) const {
  Eigen::SparseMatrix<double> K;
  assembler_->Assemble(s, &K);
  SparseCholesky cholesky;
  Eigen::MatrixXd u_free;
  if (!cholesky.Analyze(K, error) || !cholesky.Factorize(K, error) ||
      !cholesky.Solve(RestrictRows(dofs(), loads), &u_free, error)) {
    return false;
  }
  *displacements = ExpandRows(dofs(), u_free);
  return true;
}

}  // namespace symmat
