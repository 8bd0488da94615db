#include "symmat/dynamics/mass_material_io.h"

#include <vector>

#include "symmat/io/read_vtu.h"
#include "symmat/io/write_vtu.h"

namespace symmat {
namespace {

void SetField(std::vector<VtuField>* fields, const std::string& name,
              const Eigen::MatrixXd& values) {
  for (VtuField& f : *fields) {
    if (f.name == name) {
      f.values = values;
      return;
    }
  }
  fields->push_back({name, values});
}

}  // namespace

bool WriteMassScale(const std::string& path, const Eigen::VectorXd& r, double time_step,
                    std::string* error) {
  TetMesh mesh;
  std::vector<VtuField> point_data, cell_data;
  if (!ReadVtu(path, &mesh, &point_data, &cell_data, error)) return false;
  if (r.size() != mesh.num_nodes()) {
    *error = path + ": the mass scale has " + std::to_string(r.size()) + " entries for " +
             std::to_string(mesh.num_nodes()) + " nodes";
    return false;
  }
  SetField(&point_data, "mass_scale", r);
  SetField(&point_data, "mass_time_step", Eigen::VectorXd::Constant(mesh.num_nodes(), time_step));
  return WriteVtu(path, mesh, point_data, cell_data, VtuEncoding::kBase64, error);
}

bool ReadMassTimeStep(const std::string& path, bool* found, double* time_step, std::string* error) {
  TetMesh mesh;
  std::vector<VtuField> point_data;
  *found = false;
  if (!ReadVtu(path, &mesh, &point_data, nullptr, error)) return false;
  for (const VtuField& f : point_data) {
    if (f.name == "mass_time_step" && f.values.rows() > 0) {
      *found = true;
      *time_step = f.values(0, 0);
    }
  }
  return true;
}

}  // namespace symmat
