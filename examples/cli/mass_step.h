// The opt-in mass step of symmat_optimize (--optimize_mass; METHOD.md section 7, issue 5): with
// the optimized stiffness fixed, optimizes the mass scales r (OptimizeMass), reports the rest-
// state acceleration asymmetry of every load before (r = 1) and after, with the largest |a|, the
// free-node mass and the lowest eigenfrequencies, and adds mass_scale and mass_time_step to the
// output .vtu.
#ifndef SYMMAT_EXAMPLES_CLI_MASS_STEP_H_
#define SYMMAT_EXAMPLES_CLI_MASS_STEP_H_

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "examples/cli/scene_flags.h"
#include "symmat/dynamics/optimize_mass.h"

namespace symmat {
namespace cli {

// s: the optimized #T stiffness scales. loads: 3 #V by names.size() report loads, the first
// num_named of them the scene's named loads (the rest held out). output_vtu: the .vtu written by
// the static step, or empty. Adds report["mass"]. Prints a table to stdout.
bool RunMassStep(const LoadedScene& scene, const Eigen::VectorXd& s,
                 const std::vector<std::string>& names, const Eigen::MatrixXd& loads,
                 size_t num_named, const MassOptimizationOptions& options,
                 const std::string& output_vtu, nlohmann::json* report, std::string* error);

}  // namespace cli
}  // namespace symmat

#endif  // SYMMAT_EXAMPLES_CLI_MASS_STEP_H_
