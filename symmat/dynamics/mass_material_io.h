// The mass scale in a material file: point data mass_scale (r per node) and mass_time_step (the
// h it was trained at, one value repeated per node, so that ParaView shows it and the file stays
// a plain .vtu) added to a .vtu written by symmat_optimize (METHOD.md section 7: r holds only at
// its trained time step, and a simulator must be able to tell).
#ifndef SYMMAT_DYNAMICS_MASS_MATERIAL_IO_H_
#define SYMMAT_DYNAMICS_MASS_MATERIAL_IO_H_

#include <string>

#include <Eigen/Core>

namespace symmat {

// Reads the .vtu at path, replaces or adds point data mass_scale (r, #V) and mass_time_step
// (time_step), and writes it back atomically with the same encoding choice (base64).
bool WriteMassScale(const std::string& path, const Eigen::VectorXd& r, double time_step,
                    std::string* error);

// The trained time step of the material at path; *found = false when it has no mass_time_step.
bool ReadMassTimeStep(const std::string& path, bool* found, double* time_step, std::string* error);

}  // namespace symmat

#endif  // SYMMAT_DYNAMICS_MASS_MATERIAL_IO_H_
