// JSON reports and result meshes of the example binaries.
#ifndef SYMMAT_EXAMPLES_CLI_REPORT_H_
#define SYMMAT_EXAMPLES_CLI_REPORT_H_

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "examples/cli/scene_flags.h"
#include "symmat/scene/evaluate_loads.h"

namespace symmat {
namespace cli {

// {"mean_rel", "l2_rel", "max_rel", "mean_rel_all", "l2_rel_all", "mean_rel_volume",
//  "l2_rel_volume", "max_displacement", "histogram": {"max", "counts"}}: mean_rel and l2_rel on
//  the paper's boundary samples (Omega_1), *_all on every boundary node of the mesh (the same
//  measure for every choice of Omega_1 at once), *_volume on every node of Omega_1.
nlohmann::json EvaluationToJson(const LoadEvaluation& evaluation);

// Mesh, symmetry and setup facts shared by every report.
nlohmann::json SceneToJson(const LoadedScene& scene);

// Writes JSON atomically (pretty-printed).
bool WriteJson(const std::string& path, const nlohmann::json& json, std::string* error);

// Point data displacement_<load> and deviation_<load> for every load, plus displacement and
// deviation of the first load; cell data stiffness_scale; point data mass_scale when given.
bool WriteResultVtu(const std::string& path, const LoadedScene& scene, const Eigen::VectorXd& s,
                    const Eigen::VectorXd* mass_scale, const std::vector<std::string>& load_names,
                    const std::vector<LoadEvaluation>& evaluations, std::string* error);

// One summary line per load: "name  mean_rel ...  l2_rel ...".
void PrintEvaluation(const std::string& name, const LoadEvaluation& evaluation);

}  // namespace cli
}  // namespace symmat

#endif  // SYMMAT_EXAMPLES_CLI_REPORT_H_
