#include "symmat/scene/static_setup.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include <Eigen/Eigenvalues>

#include "symmat/fem/nodal_weights.h"
#include "symmat/scene/static_solver.h"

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
            << "' are not symmetric under " << group.Name() << ": fixed node " << n << " maps to ("
            << y.transpose() << "), outside every region";
        *error = msg.str();
        return false;
      }
    }
  }
  return true;
}

// Whether the fixed nodes hold every rigid motion of every connected piece of the mesh: each
// piece (tets connected through shared nodes) needs fixed nodes that do not all lie on one line,
// or a rotation about that line (or a translation, with none) is free and K is singular. A
// singular K may still "factorize" with rounding-sized pivots and give garbage displacements,
// so this is an input error (METHOD.md section 4), reported before any factorization.
bool CheckSupportsHoldRigidMotions(const TetMesh& mesh, const std::vector<bool>& node_is_fixed,
                                   double diagonal, std::string* error) {
  std::vector<int> parent(mesh.num_nodes());
  for (int n = 0; n < mesh.num_nodes(); ++n) parent[n] = n;
  auto find = [&parent](int n) {
    while (parent[n] != n) n = parent[n] = parent[parent[n]];
    return n;
  };
  for (int t = 0; t < mesh.num_tets(); ++t) {
    for (int a = 1; a < 4; ++a) {
      const int r0 = find(mesh.T(t, 0)), r1 = find(mesh.T(t, a));
      if (r0 != r1) parent[std::max(r0, r1)] = std::min(r0, r1);
    }
  }
  // Per piece (keyed by its root): the number of tets, and the fixed nodes' count, sum and
  // second moment, from which the spread of the fixed nodes across any line follows.
  struct Piece {
    int num_tets = 0, num_fixed = 0;
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    Eigen::Matrix3d moment = Eigen::Matrix3d::Zero();
  };
  std::vector<Piece> pieces(mesh.num_nodes());
  for (int t = 0; t < mesh.num_tets(); ++t) ++pieces[find(mesh.T(t, 0))].num_tets;
  for (int n = 0; n < mesh.num_nodes(); ++n) {
    if (!node_is_fixed[n]) continue;
    Piece& p = pieces[find(n)];
    const Eigen::Vector3d x = mesh.V.row(n).transpose();
    ++p.num_fixed;
    p.sum += x;
    p.moment += x * x.transpose();
  }
  int num_pieces = 0;
  for (int n = 0; n < mesh.num_nodes(); ++n) num_pieces += find(n) == n && pieces[n].num_tets > 0;
  for (int root = 0; root < mesh.num_nodes(); ++root) {
    const Piece& p = pieces[root];
    if (find(root) != root || p.num_tets == 0) continue;
    double spread = 0;  // the second largest standard deviation of the fixed nodes' positions
    if (p.num_fixed > 1) {
      const Eigen::Vector3d mean = p.sum / p.num_fixed;
      const Eigen::Matrix3d covariance = p.moment / p.num_fixed - mean * mean.transpose();
      const Eigen::Vector3d lambda =
          Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(covariance).eigenvalues();
      spread = std::sqrt(std::max(lambda[1], 0.0));
    }
    if (spread > 1e-9 * diagonal) continue;
    std::ostringstream msg;
    msg << "the fixed nodes leave the stiffness K singular: ";
    if (num_pieces > 1) {
      msg << "the piece of the mesh (" << num_pieces << " disconnected pieces) with node " << root
          << " and " << p.num_tets << " tets has ";
    }
    if (p.num_fixed == 0) {
      msg << (num_pieces > 1 ? "no fixed node, so it can move freely" : "no fixed node");
    } else {
      msg << p.num_fixed << " fixed node" << (p.num_fixed > 1 ? "s, all on one line," : ",")
          << " so it can rotate freely about " << (p.num_fixed > 1 ? "that line" : "that node");
    }
    msg << ". Fix a region that catches nodes not on one line";
    *error = msg.str();
    return false;
  }
  return true;
}

}  // namespace

std::unique_ptr<StaticSetup> StaticSetup::Create(const TetMesh& mesh, const SymmetryGroup& group,
                                                 const std::vector<FixedRegion>& fixed_regions,
                                                 const MaterialParameters& material,
                                                 std::vector<std::string>* warnings,
                                                 std::string* error, ConstraintModel constraints,
                                                 LoadIntegration load_integration) {
  const double diagonal = BoundingBoxDiagonal(mesh);
  if (!ValidateSymmetryGroup(group, diagonal, error)) return nullptr;
  if (!(material.youngs_modulus > 0) ||
      !(material.poisson_ratio > -1 && material.poisson_ratio < 0.5) || !(material.density > 0)) {
    std::ostringstream msg;
    msg << "material: need youngs_modulus > 0, -1 < poisson_ratio < 0.5 and density > 0; got E = "
        << material.youngs_modulus << ", nu = " << material.poisson_ratio
        << ", density = " << material.density;
    *error = msg.str();
    return nullptr;
  }
  std::unique_ptr<StaticSetup> setup(new StaticSetup(mesh, group));
  setup->material_ = material;
  setup->boundary_ = ExtractBoundarySurface(mesh);
  if (!SelectFixedNodes(mesh, fixed_regions, &setup->node_is_fixed_, error)) return nullptr;
  if (!CheckFixedRegionsSymmetric(mesh, group, fixed_regions, setup->node_is_fixed_, error))
    return nullptr;
  if (!CheckSupportsHoldRigidMotions(mesh, setup->node_is_fixed_, diagonal, error)) return nullptr;
  setup->locator_ = std::make_unique<PointLocator>(mesh, setup->boundary_.F);
  setup->constraints_ = constraints;
  setup->load_integration_ = load_integration;
  if (constraints == ConstraintModel::kPointPairs) {
    // The region's nodes (which hold every rigid motion, checked above) and their images.
    setup->constraint_points_ =
        SymmetricPointConstraints(mesh, group, setup->node_is_fixed_, *setup->locator_);
    setup->node_is_fixed_.assign(mesh.num_nodes(), false);
  }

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
    msg << "the mesh is far from symmetric under " << group.Name()
        << ": a boundary node's image lies " << defect << " outside the mesh ("
        << 100 * setup->boundary_symmetry_defect_
        << "% of the bounding-box diagonal; the limit is 5%). Check the symmetry's point and axis";
    *error = msg.str();
    return nullptr;
  }
  if (setup->boundary_symmetry_defect_ > 0.005 && warnings != nullptr) {
    std::ostringstream msg;
    msg << "the mesh boundary is not quite symmetric under " << group.Name()
        << ": images of boundary nodes lie up to " << 100 * setup->boundary_symmetry_defect_
        << "% of the bounding-box diagonal outside the mesh";
    warnings->push_back(msg.str());
  }

  setup->mesh_size_contrast_ = MeasureMeshSizeContrast(mesh, *setup->locator_, group);
  if (setup->mesh_size_contrast_.percentile95 > kLargeMeshSizeContrast && warnings != nullptr) {
    std::ostringstream msg;
    msg << std::fixed << std::setprecision(1) << "element sizes differ by up to "
        << setup->mesh_size_contrast_.percentile95
        << "x between places the symmetry maps onto each other (95th percentile; largest "
        << setup->mesh_size_contrast_.max << "x, at node " << setup->mesh_size_contrast_.max_node
        << "): the stiffness scales gain less the larger this is, and cannot make the answer "
           "symmetric where one side is about one element thick; refine the coarser side";
    warnings->push_back(msg.str());
  }

  // Nodes no tet references have no stiffness: they get no dofs (their displacement stays 0),
  // or K would be singular.
  std::vector<bool> no_dofs = setup->node_is_fixed_;
  std::vector<bool> referenced(mesh.num_nodes(), false);
  for (int t = 0; t < mesh.num_tets(); ++t)
    for (int j = 0; j < 4; ++j) referenced[mesh.T(t, j)] = true;
  int unreferenced = 0;
  for (int n = 0; n < mesh.num_nodes(); ++n) {
    if (!referenced[n]) {
      no_dofs[n] = true;
      ++unreferenced;
    }
  }
  if (unreferenced > 0 && warnings != nullptr) {
    warnings->push_back(std::to_string(unreferenced) +
                        " nodes belong to no tet; they are left out of the solve (displacement 0)");
  }
  const DofMap dofs = MakeDofMap(mesh.num_nodes(), no_dofs);
  setup->assembler_ = std::make_unique<StiffnessAssembler>(mesh, dofs, material.youngs_modulus,
                                                           material.poisson_ratio);
  if (constraints == ConstraintModel::kPointPairs) {
    Eigen::SparseMatrix<double> K1;
    setup->assembler_->Assemble(Eigen::VectorXd::Ones(mesh.num_tets()), &K1);
    const double kappa = kPenaltyFactor * K1.diagonal().mean();
    setup->assembler_->SetConstantTerm(PenaltyEntries(setup->constraint_points_, dofs, kappa));
  }
  setup->nodal_volumes_ = NodalVolumes(mesh);
  setup->boundary_areas_ = BoundaryNodeAreas(mesh, setup->boundary_.F);
  setup->tet_volumes_ = TetVolumes(mesh);
  auto build = [&](SampleSet samples, bool restrict_to_domain) {
    AsymmetryOperatorOptions options;
    options.samples = samples;
    options.restrict_to_domain = restrict_to_domain;
    return BuildAsymmetryOperator(mesh, setup->boundary_.F, *setup->locator_, group, options);
  };
  setup->boundary_operator_ = build(SampleSet::kBoundaryNodes, true);
  setup->all_boundary_operator_ = build(SampleSet::kBoundaryNodes, false);
  setup->volume_operator_ = build(SampleSet::kAllNodes, true);
  setup->node_operator_ = build(SampleSet::kAllNodes, false);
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
  StaticSolver solver(*this);
  return solver.Solve(s, loads, displacements, error);
}

}  // namespace symmat
