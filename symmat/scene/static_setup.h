// Everything a static solve and an asymmetry measurement need, built once per scene:
//
//   boundary surface -> fixed nodes (exact Dirichlet on the nodes in the --fix regions, or, for
//   ConstraintModel::kPointPairs, those nodes and their images held by springs) -> free-dof map
//   -> element stiffnesses and the scatter map of K(s) -> point locator -> asymmetry operators.
//
// Four operators serve four purposes: boundary_operator() samples the boundary nodes of
// Omega_1 (the paper's measurement, used for the reported mean_rel and l2_rel);
// all_boundary_operator() samples every boundary node of the mesh (the same measurement for
// every choice of Omega_1 at once, which does not depend on where the fundamental domain falls:
// the *_all metrics); volume_operator() samples every node of Omega_1 (the default training
// samples, and the *_volume metrics); node_operator() samples every node of the mesh (the
// per-node deviation written for ParaView).
//
// Create() rejects input a user can get wrong: a group that is not a group, a mesh whose boundary
// is far from invariant under it (an error above 5% of the bounding-box diagonal, a warning
// above 0.5%), fixed regions that catch no node or are not symmetric under the group, and fixed
// nodes that leave K singular (a connected piece of the mesh without fixed nodes, or with all of
// its fixed nodes on one line).
#ifndef SYMMAT_SCENE_STATIC_SETUP_H_
#define SYMMAT_SCENE_STATIC_SETUP_H_

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "symmat/fem/dof_map.h"
#include "symmat/fem/fixed_regions.h"
#include "symmat/fem/stiffness_assembler.h"
#include "symmat/mesh/boundary_surface.h"
#include "symmat/mesh/tet_mesh.h"
#include "symmat/scene/point_constraints.h"
#include "symmat/symmetry/asymmetry_operator.h"
#include "symmat/symmetry/mesh_size_contrast.h"
#include "symmat/symmetry/point_locator.h"
#include "symmat/symmetry/symmetric_loads.h"
#include "symmat/symmetry/symmetry_group.h"

namespace symmat {

// How the --fix regions hold the mesh (METHOD.md section 4).
enum class ConstraintModel {
  kDirichlet,   // exact Dirichlet on the mesh nodes inside the regions (what simulators do)
  kPointPairs,  // the paper's symmetric points: those nodes and their images, by stiff springs
};

struct MaterialParameters {
  double youngs_modulus = 1e4;
  double poisson_ratio = 0.3;
  double density = 1.0;
};

class StaticSetup {
 public:
  // mesh and group must outlive the setup. warnings (may be null) receives non-fatal findings.
  // constraints: kPointPairs leaves every node free and adds the penalty springs of
  // SymmetricPointConstraints (point_constraints.h) to K(s), with kappa = kPenaltyFactor times
  // the mean diagonal of K(1). load_integration: how the static step's body-force loads become
  // nodal forces (guard, validation and reported loads; the training probes have their own
  // StiffnessOptimizationOptions::probe_integration; symmetric_loads.h).
  static std::unique_ptr<StaticSetup> Create(
      const TetMesh& mesh, const SymmetryGroup& group,
      const std::vector<FixedRegion>& fixed_regions, const MaterialParameters& material,
      std::vector<std::string>* warnings, std::string* error,
      ConstraintModel constraints = ConstraintModel::kDirichlet,
      LoadIntegration load_integration = LoadIntegration::kNodal);
  static constexpr double kPenaltyFactor = 1e4;
  // Above this 95th-percentile mesh-size contrast Create warns (BUILD_NOTES.md, "The hard case").
  static constexpr double kLargeMeshSizeContrast = 4;

  // Static displacements for the loads (3 #V by L nodal forces) with stiffness scales s (#T):
  // K(s) u = f on the free dofs, u = 0 on the fixed nodes. Returns 3 #V by L.
  bool Solve(const Eigen::VectorXd& s, const Eigen::MatrixXd& loads, Eigen::MatrixXd* displacements,
             std::string* error) const;

  const TetMesh& mesh() const { return mesh_; }
  const SymmetryGroup& group() const { return group_; }
  const BoundarySurface& boundary() const { return boundary_; }
  const std::vector<bool>& node_is_fixed() const { return node_is_fixed_; }
  ConstraintModel constraints() const { return constraints_; }
  LoadIntegration load_integration() const { return load_integration_; }
  // kPointPairs: the constrained points (empty for kDirichlet).
  const std::vector<PointConstraint>& constraint_points() const { return constraint_points_; }
  int num_fixed_nodes() const;
  const DofMap& dofs() const { return assembler_->dofs(); }
  const StiffnessAssembler& assembler() const { return *assembler_; }
  const PointLocator& locator() const { return *locator_; }
  const AsymmetryOperator& boundary_operator() const { return boundary_operator_; }
  const AsymmetryOperator& all_boundary_operator() const { return all_boundary_operator_; }
  const AsymmetryOperator& volume_operator() const { return volume_operator_; }
  const AsymmetryOperator& node_operator() const { return node_operator_; }
  const Eigen::VectorXd& nodal_volumes() const { return nodal_volumes_; }
  // #V lumped boundary areas A_n (zero on interior nodes): the weights of a traction.
  const Eigen::VectorXd& boundary_areas() const { return boundary_areas_; }
  const Eigen::VectorXd& tet_volumes() const { return tet_volumes_; }
  const MaterialParameters& material() const { return material_; }
  // W_v on the free dofs: the nodal volume of each free dof's node.
  Eigen::VectorXd FreeDofVolumes() const;
  // The largest distance of an image of a boundary node outside the mesh, relative to the
  // bounding-box diagonal (0 for a mesh whose boundary is invariant).
  double boundary_symmetry_defect() const { return boundary_symmetry_defect_; }
  // How differently the mesh resolves symmetric places (mesh_size_contrast.h).
  const MeshSizeContrast& mesh_size_contrast() const { return mesh_size_contrast_; }

 private:
  StaticSetup(const TetMesh& mesh, const SymmetryGroup& group) : mesh_(mesh), group_(group) {}

  const TetMesh& mesh_;
  const SymmetryGroup& group_;
  MaterialParameters material_;
  BoundarySurface boundary_;
  std::vector<bool> node_is_fixed_;
  ConstraintModel constraints_ = ConstraintModel::kDirichlet;
  LoadIntegration load_integration_ = LoadIntegration::kNodal;
  std::vector<PointConstraint> constraint_points_;
  std::unique_ptr<StiffnessAssembler> assembler_;
  std::unique_ptr<PointLocator> locator_;
  AsymmetryOperator boundary_operator_, all_boundary_operator_, volume_operator_, node_operator_;
  Eigen::VectorXd nodal_volumes_, boundary_areas_, tet_volumes_;
  double boundary_symmetry_defect_ = 0;
  MeshSizeContrast mesh_size_contrast_;
};

}  // namespace symmat

#endif  // SYMMAT_SCENE_STATIC_SETUP_H_
