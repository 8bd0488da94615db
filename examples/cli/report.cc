#include "examples/cli/report.h"

#include <cstdio>

#include "symmat/io/atomic_file.h"
#include "symmat/io/write_vtu.h"

namespace symmat {
namespace cli {

nlohmann::json EvaluationToJson(const LoadEvaluation& e) {
  return {{"mean_rel", e.boundary.mean_rel},
          {"l2_rel", e.boundary.l2_rel},
          {"max_rel", e.boundary.max_rel},
          {"mean_rel_all", e.all_boundary.mean_rel},
          {"l2_rel_all", e.all_boundary.l2_rel},
          {"mean_rel_volume", e.volume.mean_rel},
          {"l2_rel_volume", e.volume.l2_rel},
          {"max_displacement", e.boundary.max_displacement},
          {"histogram", {{"max", e.boundary.histogram_max}, {"counts", e.boundary.histogram}}}};
}

nlohmann::json SceneToJson(const LoadedScene& scene) {
  const StaticSetup& setup = *scene.setup;
  return {{"name", scene.config.name},
          {"mesh", scene.config.mesh_path},
          {"nodes", scene.mesh.num_nodes()},
          {"tets", scene.mesh.num_tets()},
          {"symmetry", scene.group->Name()},
          {"fix", FixedRegionsToString(scene.fixed_regions)},
          {"constraints",
           setup.constraints() == ConstraintModel::kPointPairs ? "point_pairs" : "dirichlet"},
          {"constraint_points", setup.constraint_points().size()},
          {"fixed_nodes", setup.num_fixed_nodes()},
          {"free_dofs", setup.dofs().num_free()},
          {"youngs_modulus", scene.config.material.youngs_modulus},
          {"poisson_ratio", scene.config.material.poisson_ratio},
          {"boundary_samples", setup.boundary_operator().sample_nodes.size()},
          {"volume_samples", setup.volume_operator().sample_nodes.size()},
          {"rows_S_boundary", setup.boundary_operator().S.rows()},
          {"rows_S_volume", setup.volume_operator().S.rows()},
          {"images_outside_mesh", setup.volume_operator().num_outside_images},
          {"boundary_symmetry_defect", setup.boundary_symmetry_defect()},
          {"mesh_size_contrast_median", setup.mesh_size_contrast().median},
          {"mesh_size_contrast_p95", setup.mesh_size_contrast().percentile95},
          {"mesh_size_contrast_max", setup.mesh_size_contrast().max}};
}

bool WriteJson(const std::string& path, const nlohmann::json& json, std::string* error) {
  return WriteFileAtomically(path, json.dump(2) + "\n", error);
}

bool WriteResultVtu(const std::string& path, const LoadedScene& scene, const Eigen::VectorXd& s,
                    const Eigen::VectorXd* mass_scale, const std::vector<std::string>& load_names,
                    const std::vector<LoadEvaluation>& evaluations, std::string* error) {
  const int num_nodes = scene.mesh.num_nodes();
  std::vector<VtuField> point_data, cell_data;
  auto displacement_field = [num_nodes](const std::string& name, const Eigen::VectorXd& u) {
    Eigen::MatrixXd values(num_nodes, 3);
    for (int n = 0; n < num_nodes; ++n) values.row(n) = u.segment<3>(3 * n).transpose();
    return VtuField{name, values};
  };
  for (size_t j = 0; j < evaluations.size(); ++j) {
    if (j == 0) {
      point_data.push_back(displacement_field("displacement", evaluations[0].displacement));
      point_data.push_back(VtuField{"deviation", evaluations[0].deviation});
    }
    point_data.push_back(
        displacement_field("displacement_" + load_names[j], evaluations[j].displacement));
    point_data.push_back(VtuField{"deviation_" + load_names[j], evaluations[j].deviation});
  }
  Eigen::VectorXd fixed(num_nodes);
  for (int n = 0; n < num_nodes; ++n) fixed[n] = scene.setup->node_is_fixed()[n] ? 1.0 : 0.0;
  point_data.push_back(VtuField{"fixed", fixed});
  if (mass_scale != nullptr) point_data.push_back(VtuField{"mass_scale", *mass_scale});
  cell_data.push_back(VtuField{"stiffness_scale", s});
  VtuEncoding encoding;
  if (!ParseEncoding(FLAGS_vtu_encoding, &encoding, error)) return false;
  return WriteVtu(path, scene.mesh, point_data, cell_data, encoding, error);
}

void PrintEvaluation(const std::string& name, const LoadEvaluation& e) {
  std::printf(
      "  %-14s mean_rel %.4e  l2_rel %.4e  (all domains: l2_rel %.4e; volume: mean_rel %.4e  "
      "l2_rel %.4e)\n",
      name.c_str(), e.boundary.mean_rel, e.boundary.l2_rel, e.all_boundary.l2_rel,
      e.volume.mean_rel, e.volume.l2_rel);
}

}  // namespace cli
}  // namespace symmat
